#include "engine/image/picture_queue.hpp"

#include <algorithm>

namespace skinview::image {

template <class Picture>
BasicPictureQueue<Picture>::BasicPictureQueue(unsigned workers, size_t capacity, Consumer consume)
    : capacity_(std::max<size_t>(capacity, std::max(1u, workers))), consume_(std::move(consume)) {
  for (unsigned i = 0; i < std::max(1u, workers); ++i) workers_.emplace_back([this, i] { workerLoop(i); });
}

template <class Picture>
BasicPictureQueue<Picture>::~BasicPictureQueue() {
  {
    std::unique_lock lock(mutex_);
    slotFree_.wait(lock, [&] { return inFlight_ == 0; });
    stopping_ = true;
  }
  jobReady_.notify_all();
  for (std::thread& t : workers_) t.join();
}

template <class Picture>
void BasicPictureQueue<Picture>::workerLoop(unsigned worker) {
  for (;;) {
    Job job;
    {
      std::unique_lock lock(mutex_);
      jobReady_.wait(lock, [&] { return stopping_ || !jobs_.empty(); });
      if (jobs_.empty()) return;
      job = std::move(jobs_.front());
      jobs_.pop_front();
    }
    Result<void> consumed = consume_(Item{job.picture, job.index, job.tag, worker});
    {
      std::lock_guard lock(mutex_);
      if (!consumed && !firstError_) {
        firstError_ = consumed.failure();
        // What waits would only be thrown away: the queue has failed.
        inFlight_ -= jobs_.size();
        jobs_.clear();
      }
      if (consumed) done_[job.index] = true;  // a failed picture is never done
      while (consumedPrefix_ < done_.size() && done_[consumedPrefix_]) ++consumedPrefix_;
      spare_.push_back(std::move(job.picture));
      --inFlight_;
    }
    slotFree_.notify_all();
  }
}

template <class Picture>
Result<Picture> BasicPictureQueue<Picture>::submit(Picture picture, std::string tag) {
  std::unique_lock lock(mutex_);
  slotFree_.wait(lock, [&] { return inFlight_ < capacity_ || firstError_; });
  if (firstError_) return *firstError_;
  done_.push_back(false);
  jobs_.push_back(Job{submitted_++, std::move(picture), std::move(tag)});
  ++inFlight_;
  Picture reuse;
  if (!spare_.empty()) {
    reuse = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  jobReady_.notify_one();
  return reuse;
}

template <class Picture>
size_t BasicPictureQueue<Picture>::consumed() const {
  std::lock_guard lock(mutex_);
  return consumedPrefix_;
}

template <class Picture>
Result<void> BasicPictureQueue<Picture>::finish() {
  std::unique_lock lock(mutex_);
  slotFree_.wait(lock, [&] { return inFlight_ == 0; });
  if (firstError_) return *firstError_;
  return {};
}

template class BasicPictureQueue<Rgba8Image>;
template class BasicPictureQueue<std::vector<uint8_t>>;

}  // namespace skinview::image
