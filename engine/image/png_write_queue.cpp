#include "engine/image/png_write_queue.hpp"

#include <algorithm>

#include "engine/image/png_encode.hpp"
#include "engine/image/png_io.hpp"

namespace skinview::image {

PngWriteQueue::PngWriteQueue(unsigned workers, size_t capacity, TextChunks text, StageTimes* times)
    : capacity_(std::max<size_t>(capacity, std::max(1u, workers))), text_(std::move(text)), times_(times) {
  for (unsigned i = 0; i < std::max(1u, workers); ++i) workers_.emplace_back([this] { workerLoop(); });
}

PngWriteQueue::~PngWriteQueue() {
  {
    std::unique_lock lock(mutex_);
    slotFree_.wait(lock, [&] { return inFlight_ == 0; });
    stopping_ = true;
  }
  jobReady_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void PngWriteQueue::workerLoop() {
  PngEncoder encoder;
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      jobReady_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    StageTimer writeTime(job.index == 0 ? times_ : nullptr, "PNG encode and write");
    Result<void> written = writePng(job.path, job.picture, text_, encoder);
    writeTime.stop();
    {
      std::lock_guard lock(mutex_);
      if (!written && !firstError_) firstError_ = written.failure();
      done_[job.index] = true;
      while (writtenPrefix_ < done_.size() && done_[writtenPrefix_]) ++writtenPrefix_;
      spare_.push_back(std::move(job.picture));
      --inFlight_;
    }
    slotFree_.notify_all();
  }
}

Result<Rgba8Image> PngWriteQueue::submit(Rgba8Image picture, std::filesystem::path path) {
  std::unique_lock lock(mutex_);
  slotFree_.wait(lock, [&] { return inFlight_ < capacity_ || firstError_; });
  if (firstError_) return *firstError_;
  done_.push_back(false);
  jobs_.push_back(Job{submitted_++, std::move(picture), std::move(path)});
  ++inFlight_;
  Rgba8Image reuse;
  if (!spare_.empty()) {
    reuse = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  jobReady_.notify_one();
  return reuse;
}

size_t PngWriteQueue::written() const {
  std::lock_guard lock(mutex_);
  return writtenPrefix_;
}

Result<void> PngWriteQueue::finish() {
  std::unique_lock lock(mutex_);
  slotFree_.wait(lock, [&] { return inFlight_ == 0; });
  if (firstError_) return *firstError_;
  return {};
}

}  // namespace skinview::image
