#include "app/pipe_feed.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <memory>
#include <span>
#include <vector>

#include "engine/image/yuv420.hpp"

namespace skinview::app {
namespace {

// All of `bytes` to `fd`, or strerror's reason.
Result<void> writeAll(int fd, std::span<const uint8_t> bytes) {
  const uint8_t* at = bytes.data();
  size_t left = bytes.size();
  while (left > 0) {
    const ssize_t n = ::write(fd, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return makeError(std::strerror(n < 0 ? errno : EPIPE));
    at += n;
    left -= static_cast<size_t>(n);
  }
  return {};
}

}  // namespace

PipeFeed::PipeFeed(int fd, size_t capacity, PipeLayout layout)
    : queue_(1, capacity, [fd, layout, converted = std::make_shared<std::vector<uint8_t>>()](
                              const image::PictureQueue::Item& item) -> Result<void> {
        if (layout == PipeLayout::Rgba) return writeAll(fd, item.picture.pixels);
        // One worker: the conversion buffer is this thread's alone.
        converted->resize(image::yuv420Bytes(item.picture.width, item.picture.height));
        if (Result<void> done = image::rgbaToYuv420(item.picture, *converted); !done) return done;
        return writeAll(fd, *converted);
      }) {}

}  // namespace skinview::app
