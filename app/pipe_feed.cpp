#include "app/pipe_feed.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace skinview::app {

PipeFeed::PipeFeed(int fd, size_t capacity) : fd_(fd), capacity_(capacity == 0 ? 1 : capacity) {
  thread_ = std::thread([this] { run(); });
}

PipeFeed::~PipeFeed() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  ready_.notify_all();
  thread_.join();
}

void PipeFeed::run() {
  for (;;) {
    image::Rgba8Image frame;
    {
      std::unique_lock lock(mutex_);
      ready_.wait(lock, [&] { return stopping_ || !frames_.empty(); });
      if (stopping_) return;
      frame = std::move(frames_.front());
      frames_.pop_front();
      writing_ = true;
    }
    const uint8_t* at = frame.pixels.data();
    size_t left = frame.pixels.size();
    int failed = 0;
    while (left > 0) {
      const ssize_t n = ::write(fd_, at, left);
      if (n < 0 && errno == EINTR) continue;
      if (n <= 0) {
        failed = n < 0 ? errno : EPIPE;
        break;
      }
      at += n;
      left -= static_cast<size_t>(n);
    }
    {
      std::lock_guard lock(mutex_);
      writing_ = false;
      if (failed != 0 && !error_) error_ = std::strerror(failed);
      spare_.push_back(std::move(frame));
      if (failed != 0) frames_.clear();
    }
    room_.notify_all();
  }
}

Result<image::Rgba8Image> PipeFeed::push(image::Rgba8Image frame) {
  std::unique_lock lock(mutex_);
  room_.wait(lock, [&] { return error_ || frames_.size() < capacity_; });
  if (error_) return makeError(*error_);
  frames_.push_back(std::move(frame));
  image::Rgba8Image spare;
  if (!spare_.empty()) {
    spare = std::move(spare_.back());
    spare_.pop_back();
  }
  lock.unlock();
  ready_.notify_one();
  return spare;
}

Result<void> PipeFeed::drain() {
  std::unique_lock lock(mutex_);
  room_.wait(lock, [&] { return error_ || (frames_.empty() && !writing_); });
  if (error_) return makeError(*error_);
  return {};
}

}  // namespace skinview::app
