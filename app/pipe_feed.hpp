#pragma once
// Feeds the frames of a video to the encoder's pipe from a thread of its own
// (an image::FrameBytesQueue with one worker: frames go in order), so that
// skinview renders the next frame while ffmpeg takes in this one (a 1280x720
// frame is 1.4 MB in 4:2:0, far more than a pipe holds). A frame is put in
// the pipe's layout on the caller's thread, straight from the pixels it is
// given (a mapped readback, which the next frame overwrites): as 4:2:0 for
// the encoders that store it (image/yuv420.hpp: no conversion left for
// ffmpeg to make), or as its RGBA bytes. At most `capacity` frames wait;
// their buffers are reused.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "engine/image/image.hpp"
#include "engine/image/picture_queue.hpp"
#include "engine/util/result.hpp"

namespace skinview::app {

enum class PipeLayout {
  Rgba,    // the frame's bytes (ffmpeg's -pix_fmt rgba)
  Yuv420,  // image::rgbaToYuv420 of it (-pix_fmt yuv420p); even sizes only
};

// The bytes of one width x height frame on the pipe.
size_t pipeFrameBytes(PipeLayout layout, uint32_t width, uint32_t height);

class PipeFeed {
 public:
  // Writes to `fd`, which the caller owns and closes after the feed is gone.
  PipeFeed(int fd, size_t capacity, PipeLayout layout);

  // Puts `frame` in the pipe's layout (the caller may overwrite its pixels
  // once this returns) and queues it; blocks while `capacity` frames wait.
  // Fails with the reason a frame could not be converted, or, with
  // strerror's text, once a write to the pipe has failed (the reader is
  // gone: EPIPE).
  Result<void> push(const image::Rgba8View& frame);
  // Waits until every queued frame is written; the first failure, if any.
  Result<void> drain() { return queue_.finish(); }

 private:
  PipeLayout layout_;
  std::vector<uint8_t> spare_;  // a written frame's buffer, for the next one
  image::FrameBytesQueue queue_;
};

}  // namespace skinview::app
