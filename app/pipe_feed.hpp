#pragma once
// Feeds the frames of a video to the encoder's pipe from a thread of its own,
// so that skinview renders the next frame while ffmpeg takes in this one (a
// 1280x720 frame is 3.7 MB, far more than a pipe holds). At most `capacity`
// frames wait; their buffers are reused, so a long video costs no more memory
// than a short one.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/image/image.hpp"
#include "engine/util/result.hpp"

namespace skinview::app {

class PipeFeed {
 public:
  // Writes to `fd`, which the caller owns and closes after the feed is gone.
  PipeFeed(int fd, size_t capacity);
  // Stops after the frame being written (call drain() first to send all).
  ~PipeFeed();
  PipeFeed(const PipeFeed&) = delete;
  PipeFeed& operator=(const PipeFeed&) = delete;

  // Queues `frame`; blocks while `capacity` frames wait. Returns the buffer
  // of a frame already written, for the caller's next one (empty when none
  // is free yet). Fails, with strerror's text, once a write to the pipe has
  // failed (the reader is gone: EPIPE).
  Result<image::Rgba8Image> push(image::Rgba8Image frame);
  // Waits until every queued frame is written; the first failure, if any.
  Result<void> drain();

 private:
  void run();

  const int fd_;
  const size_t capacity_;
  std::mutex mutex_;
  std::condition_variable ready_;
  std::condition_variable room_;
  std::deque<image::Rgba8Image> frames_;
  std::vector<image::Rgba8Image> spare_;
  bool writing_ = false;  // a frame is out of frames_ and being written
  bool stopping_ = false;
  std::optional<std::string> error_;
  std::thread thread_;  // last: started once the rest is set
};

}  // namespace skinview::app
