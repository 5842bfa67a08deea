#include "engine/image/yuv420.hpp"

#include <cstdint>
#include <string>

namespace skinview::image {
namespace {

constexpr int kShift = 16;
constexpr int32_t kHalf = 1 << (kShift - 1);

// BT.709 luma weights.
constexpr double kR = 0.2126, kG = 0.7152, kB = 0.0722;

constexpr int32_t fixed(double v) { return static_cast<int32_t>(v * (1 << kShift) + (v < 0 ? -0.5 : 0.5)); }

// Y from bytes: 16 + 219 / 255 * (kR R + kG G + kB B).
constexpr double kLumaScale = 219.0 / 255.0;
constexpr int32_t kYr = fixed(kLumaScale * kR), kYg = fixed(kLumaScale * kG), kYb = fixed(kLumaScale * kB);
constexpr int32_t kYOffset = (16 << kShift) + kHalf;

// Cb and Cr from the sum of eight weighted bytes (two rows of [1 2 1]).
constexpr double kChromaScale = 224.0 / 255.0 / 8.0;
constexpr double kCbDen = 2.0 * (1.0 - kB), kCrDen = 2.0 * (1.0 - kR);  // 1.8556, 1.5748
constexpr int32_t kCbr = fixed(kChromaScale * -kR / kCbDen), kCbg = fixed(kChromaScale * -kG / kCbDen),
                  kCbb = fixed(kChromaScale * (1.0 - kB) / kCbDen);
constexpr int32_t kCrr = fixed(kChromaScale * (1.0 - kR) / kCrDen), kCrg = fixed(kChromaScale * -kG / kCrDen),
                  kCrb = fixed(kChromaScale * -kB / kCrDen);
constexpr int32_t kCOffset = (128 << kShift) + kHalf;

// The largest sums stay far inside int32: 219 * 2^16 for Y, 128 * 2^16 +
// 1/2 * 224 * 2^16 for chroma.
static_assert(int64_t{kYr + kYg + kYb} * 255 + kYOffset < INT32_MAX);

// One row pair: Y of both rows, Cb and Cr of the pair.
void convertRows(const uint8_t* top, const uint8_t* bottom, uint32_t width, uint8_t* yTop, uint8_t* yBottom,
                 uint8_t* cb, uint8_t* cr) {
  for (uint32_t x = 0; x < width; ++x) {
    const uint8_t* t = top + size_t{x} * 4;
    const uint8_t* b = bottom + size_t{x} * 4;
    yTop[x] = static_cast<uint8_t>((kYr * t[0] + kYg * t[1] + kYb * t[2] + kYOffset) >> kShift);
    yBottom[x] = static_cast<uint8_t>((kYr * b[0] + kYg * b[1] + kYb * b[2] + kYOffset) >> kShift);
  }
  for (uint32_t x = 0; x < width; x += 2) {
    const uint32_t left = x == 0 ? 0 : x - 1;  // the edge repeated
    int32_t sum[3];
    for (size_t c = 0; c < 3; ++c) {
      sum[c] = top[size_t{left} * 4 + c] + 2 * top[size_t{x} * 4 + c] + top[size_t{x + 1} * 4 + c] +
               bottom[size_t{left} * 4 + c] + 2 * bottom[size_t{x} * 4 + c] + bottom[size_t{x + 1} * 4 + c];
    }
    cb[x / 2] = static_cast<uint8_t>((kCbr * sum[0] + kCbg * sum[1] + kCbb * sum[2] + kCOffset) >> kShift);
    cr[x / 2] = static_cast<uint8_t>((kCrr * sum[0] + kCrg * sum[1] + kCrb * sum[2] + kCOffset) >> kShift);
  }
}

}  // namespace

size_t yuv420Bytes(uint32_t width, uint32_t height) {
  return size_t{width} * height + 2 * (size_t{(width + 1) / 2} * ((height + 1) / 2));
}

Result<void> rgbaToYuv420(const Rgba8Image& rgba, std::span<uint8_t> out) {
  const uint32_t w = rgba.width, h = rgba.height;
  if (w % 2 != 0 || h % 2 != 0) {
    return makeError("4:2:0 needs an even width and height, not " + std::to_string(w) + "x" + std::to_string(h));
  }
  if (rgba.pixels.size() != size_t{w} * h * 4) {
    return makeError("the picture holds " + std::to_string(rgba.pixels.size()) + " bytes, not " +
                     std::to_string(w) + "x" + std::to_string(h) + "x4");
  }
  if (out.size() != yuv420Bytes(w, h)) {
    return makeError("the 4:2:0 buffer holds " + std::to_string(out.size()) + " bytes, not " +
                     std::to_string(yuv420Bytes(w, h)));
  }
  uint8_t* const y = out.data();
  uint8_t* const cb = y + size_t{w} * h;
  uint8_t* const cr = cb + size_t{w / 2} * (h / 2);
  const size_t rowBytes = size_t{w} * 4;
  for (uint32_t row = 0; row < h; row += 2) {
    const uint8_t* top = rgba.pixels.data() + row * rowBytes;
    convertRows(top, top + rowBytes, w, y + size_t{row} * w, y + size_t{row + 1} * w, cb + size_t{row / 2} * (w / 2),
                cr + size_t{row / 2} * (w / 2));
  }
  return {};
}

}  // namespace skinview::image
