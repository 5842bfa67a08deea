#include "app/pipe_feed.hpp"

#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <span>
#include <utility>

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

size_t pipeFrameBytes(PipeLayout layout, uint32_t width, uint32_t height) {
  return layout == PipeLayout::Yuv420 ? image::yuv420Bytes(width, height) : size_t{width} * height * 4;
}

PipeFeed::PipeFeed(int fd, size_t capacity, PipeLayout layout)
    : layout_(layout),
      queue_(1, capacity, [fd](const image::FrameBytesQueue::Item& item) { return writeAll(fd, item.picture); }) {}

Result<void> PipeFeed::push(const image::Rgba8View& frame) {
  std::vector<uint8_t> bytes = std::move(spare_);
  bytes.resize(pipeFrameBytes(layout_, frame.width, frame.height));
  if (layout_ == PipeLayout::Yuv420) {
    if (Result<void> converted = image::rgbaToYuv420(frame, bytes); !converted) return converted;
  } else {
    const size_t rowBytes = size_t{frame.width} * 4;
    for (uint32_t y = 0; y < frame.height; ++y) std::memcpy(bytes.data() + y * rowBytes, frame.row(y), rowBytes);
  }
  Result<std::vector<uint8_t>> spare = queue_.submit(std::move(bytes));
  if (!spare) return spare.failure();
  spare_ = std::move(spare).value();
  return {};
}

}  // namespace skinview::app
