#include "engine/image/mip_chain.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace skinview::image {
namespace {

// sRGB <-> linear, once per process: 256 decoded values, and an encoder
// indexed by linear light in 1/65535 steps (its rounding is that of the
// exact curve but where a rounding threshold falls inside a step).
struct SrgbTables {
  std::array<float, 256> toLinear{};
  std::vector<uint8_t> fromLinear;  // 65536 entries
  SrgbTables() : fromLinear(65536) {
    for (int i = 0; i < 256; ++i) {
      const double c = i / 255.0;
      toLinear[static_cast<size_t>(i)] =
          static_cast<float>(c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4));
    }
    // Code k covers linear values below the decoded value of k + 0.5.
    std::array<double, 255> threshold{};
    for (size_t k = 0; k < threshold.size(); ++k) {
      const double mid = (static_cast<double>(k) + 0.5) / 255.0;
      threshold[k] = mid <= 0.04045 ? mid / 12.92 : std::pow((mid + 0.055) / 1.055, 2.4);
    }
    size_t code = 0;
    for (size_t i = 0; i < fromLinear.size(); ++i) {
      const double linear = static_cast<double>(i) / 65535.0;
      while (code < threshold.size() && linear >= threshold[code]) ++code;
      fromLinear[i] = static_cast<uint8_t>(code);
    }
  }
  uint8_t encode(float linear) const {
    const float clamped = std::clamp(linear, 0.0f, 1.0f);
    return fromLinear[static_cast<size_t>(clamped * 65535.0f + 0.5f)];
  }
};

const SrgbTables& tables() {
  static const SrgbTables t;
  return t;
}

// The two source texels and the weight of the second for destination
// coordinate i of n over a source side of s.
struct Tap {
  uint32_t first;
  uint32_t second;
  float weight;
};

std::vector<Tap> taps(uint32_t s, uint32_t n) {
  std::vector<Tap> result(n);
  for (uint32_t i = 0; i < n; ++i) {
    const double u = (i + 0.5) * static_cast<double>(s) / static_cast<double>(n) - 0.5;
    const double base = std::floor(u);
    const double w = u - base;
    const int64_t a = static_cast<int64_t>(base);
    const auto clampTo = [s](int64_t v) { return static_cast<uint32_t>(std::clamp<int64_t>(v, 0, s - 1)); };
    result[i] = Tap{clampTo(a), clampTo(a + 1), static_cast<float>(w)};
  }
  return result;
}

}  // namespace

std::vector<MipLevel> mipLevels(uint32_t width, uint32_t height, bool mipmapped) {
  std::vector<MipLevel> levels;
  size_t offset = 0;
  uint32_t w = std::max(width, 1u), h = std::max(height, 1u);
  for (;;) {
    levels.push_back({w, h, offset});
    offset += levels.back().bytes();
    if (!mipmapped || (w == 1 && h == 1)) break;
    w = std::max(w / 2, 1u);
    h = std::max(h / 2, 1u);
  }
  return levels;
}

size_t mipChainBytes(std::span<const MipLevel> levels) {
  return levels.empty() ? 0 : levels.back().offset + levels.back().bytes();
}

void downsampleSrgb(const uint8_t* src, uint32_t sw, uint32_t sh, uint8_t* dst, uint32_t dw, uint32_t dh) {
  const SrgbTables& t = tables();
  const std::vector<Tap> across = taps(sw, dw);
  const std::vector<Tap> down = taps(sh, dh);
  const size_t stride = size_t{sw} * 4;
  for (uint32_t y = 0; y < dh; ++y) {
    const Tap& v = down[y];
    const uint8_t* row0 = src + v.first * stride;
    const uint8_t* row1 = src + v.second * stride;
    uint8_t* out = dst + size_t{y} * dw * 4;
    for (uint32_t x = 0; x < dw; ++x) {
      const Tap& u = across[x];
      const uint8_t* p00 = row0 + size_t{u.first} * 4;
      const uint8_t* p01 = row0 + size_t{u.second} * 4;
      const uint8_t* p10 = row1 + size_t{u.first} * 4;
      const uint8_t* p11 = row1 + size_t{u.second} * 4;
      const float w00 = (1.0f - u.weight) * (1.0f - v.weight), w01 = u.weight * (1.0f - v.weight);
      const float w10 = (1.0f - u.weight) * v.weight, w11 = u.weight * v.weight;
      for (int c = 0; c < 3; ++c) {
        const float linear = w00 * t.toLinear[p00[c]] + w01 * t.toLinear[p01[c]] + w10 * t.toLinear[p10[c]] +
                             w11 * t.toLinear[p11[c]];
        out[c] = t.encode(linear);
      }
      const float alpha = w00 * p00[3] + w01 * p01[3] + w10 * p10[3] + w11 * p11[3];
      out[3] = static_cast<uint8_t>(std::clamp(alpha + 0.5f, 0.0f, 255.0f));
      out += 4;
    }
  }
}

void buildSrgbMipChain(std::span<const uint8_t> level0, std::span<uint8_t> rest, std::span<const MipLevel> levels) {
  if (levels.size() < 2) return;
  const size_t base = levels[1].offset;
  for (size_t i = 1; i < levels.size(); ++i) {
    const MipLevel& above = levels[i - 1];
    const MipLevel& level = levels[i];
    const uint8_t* from = i == 1 ? level0.data() : rest.data() + (above.offset - base);
    downsampleSrgb(from, above.width, above.height, rest.data() + (level.offset - base), level.width, level.height);
  }
}

}  // namespace skinview::image
