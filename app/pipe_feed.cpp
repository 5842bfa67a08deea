#include "app/pipe_feed.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace skinview::app {
namespace {

// All of `frame`'s bytes to `fd`, or strerror's reason.
Result<void> writeAll(int fd, const image::Rgba8Image& frame) {
  const uint8_t* at = frame.pixels.data();
  size_t left = frame.pixels.size();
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

PipeFeed::PipeFeed(int fd, size_t capacity)
    : queue_(1, capacity, [fd](const image::PictureQueue::Item& item) { return writeAll(fd, item.picture); }) {}

}  // namespace skinview::app
