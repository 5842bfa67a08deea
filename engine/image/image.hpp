#pragma once
// Rgba8Image: an 8-bit RGBA picture in host memory, the common currency of
// readback, PNG files and image comparison.
#include <cstddef>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace skinview::image {

// Row-major, top row first, 4 bytes per pixel in R, G, B, A order, no padding.
struct Rgba8Image {
  uint32_t width = 0;
  uint32_t height = 0;
  std::vector<uint8_t> pixels;  // width * height * 4 bytes

  Rgba8Image() = default;
  Rgba8Image(uint32_t w, uint32_t h) : width(w), height(h), pixels(size_t{w} * h * 4, 0) {}

  size_t pixelCount() const { return size_t{width} * height; }
  uint8_t* at(uint32_t x, uint32_t y) { return pixels.data() + (size_t{y} * width + x) * 4; }
  const uint8_t* at(uint32_t x, uint32_t y) const { return pixels.data() + (size_t{y} * width + x) * 4; }
  bool operator==(const Rgba8Image&) const = default;
};

// RGBA8 pixels, not owned by the view, in Rgba8Image's order, whose rows may
// be padded: row y starts `rowBytes` (>= width * 4) after row y - 1. What a
// mapped readback gives until its next frame (gpu::OffscreenTarget).
struct Rgba8View {
  const uint8_t* pixels = nullptr;
  uint32_t width = 0;
  uint32_t height = 0;
  size_t rowBytes = 0;

  const uint8_t* row(uint32_t y) const { return pixels + size_t{y} * rowBytes; }
};

inline Rgba8View viewOf(const Rgba8Image& image) {
  return {image.pixels.data(), image.width, image.height, size_t{image.width} * 4};
}

// PNG tEXt key/value pairs, in file order (for instance "Renderer" -> "llvmpipe ...").
using TextChunks = std::vector<std::pair<std::string, std::string>>;

}  // namespace skinview::image
