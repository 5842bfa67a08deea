#pragma once
// Feeds the frames of a video to the encoder's pipe from a thread of its own
// (an image::PictureQueue with one worker: frames go in order), so that
// skinview renders the next frame while ffmpeg takes in this one (a 1280x720
// frame is 3.7 MB, far more than a pipe holds). At most `capacity` frames
// wait; their buffers are reused. Frames go as their RGBA bytes or, for the
// encoders that store 4:2:0, converted on that thread (image/yuv420.hpp):
// 1.4 MB a frame, and no conversion left for ffmpeg to make.
#include <cstddef>

#include "engine/image/image.hpp"
#include "engine/image/picture_queue.hpp"
#include "engine/util/result.hpp"

namespace skinview::app {

enum class PipeLayout {
  Rgba,    // the frame's bytes (ffmpeg's -pix_fmt rgba)
  Yuv420,  // image::rgbaToYuv420 of it (-pix_fmt yuv420p); even sizes only
};

class PipeFeed {
 public:
  // Writes to `fd`, which the caller owns and closes after the feed is gone.
  PipeFeed(int fd, size_t capacity, PipeLayout layout);

  // Queues `frame`; PictureQueue::submit otherwise. Fails, with strerror's
  // text, once a write to the pipe has failed (the reader is gone: EPIPE),
  // or with the reason a frame could not be converted.
  Result<image::Rgba8Image> push(image::Rgba8Image frame) { return queue_.submit(std::move(frame)); }
  // Waits until every queued frame is written; the first failure, if any.
  Result<void> drain() { return queue_.finish(); }

 private:
  image::PictureQueue queue_;
};

}  // namespace skinview::app
