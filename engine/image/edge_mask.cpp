#include "engine/image/edge_mask.hpp"

#include <algorithm>
#include <cmath>

namespace skinview::image {
namespace {

// Liang-Barsky: clips the segment a-b to [x0, x1] x [y0, y1]; false when
// nothing is left.
bool clipSegment(glm::dvec2& a, glm::dvec2& b, double x0, double y0, double x1, double y1) {
  const glm::dvec2 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - x0, x1 - a.x, a.y - y0, y1 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return false;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) {
      t0 = std::max(t0, t);
    } else {
      t1 = std::min(t1, t);
    }
    if (t0 > t1) return false;
  }
  const glm::dvec2 start = a + t0 * d;
  b = a + t1 * d;
  a = start;
  return true;
}

// Marks the pixels along a-b, sampled four times per pixel of length; the
// growth by the radius afterwards covers the corners a sample steps over.
// Clipping keeps every sample in [0, width) x [0, height), so truncation is
// the floor and no sample needs a clamp.
void markSegment(glm::dvec2 a, glm::dvec2 b, uint32_t width, uint32_t height, std::vector<uint8_t>& bits) {
  if (!clipSegment(a, b, 0.0, 0.0, static_cast<double>(width) - 1e-9, static_cast<double>(height) - 1e-9)) return;
  const double length = std::max(std::abs(b.x - a.x), std::abs(b.y - a.y));
  const auto steps = static_cast<uint64_t>(std::ceil(length * 4.0)) + 1;
  const glm::dvec2 step = (b - a) / static_cast<double>(steps);
  for (uint64_t i = 0; i <= steps; ++i) {
    const glm::dvec2 p = i == steps ? b : a + step * static_cast<double>(i);
    const uint32_t x = std::min(static_cast<uint32_t>(p.x), width - 1);
    const uint32_t y = std::min(static_cast<uint32_t>(p.y), height - 1);
    bits[size_t{y} * width + x] = 1;
  }
}

// Grows the mask by `radius` in x, then in y (a square neighbourhood).
void grow(PixelMask& m, uint32_t radius) {
  if (radius == 0 || m.bits.empty()) return;
  std::vector<uint8_t> row(m.bits.size(), 0);
  for (uint32_t y = 0; y < m.height; ++y) {
    for (uint32_t x = 0; x < m.width; ++x) {
      if (!m.at(x, y)) continue;
      const uint32_t x0 = x > radius ? x - radius : 0;
      const uint32_t x1 = std::min(m.width - 1, x + radius);
      std::fill(row.begin() + static_cast<std::ptrdiff_t>(size_t{y} * m.width + x0),
                row.begin() + static_cast<std::ptrdiff_t>(size_t{y} * m.width + x1 + 1), uint8_t{1});
    }
  }
  std::fill(m.bits.begin(), m.bits.end(), uint8_t{0});
  for (uint32_t y = 0; y < m.height; ++y) {
    const uint32_t y0 = y > radius ? y - radius : 0;
    const uint32_t y1 = std::min(m.height - 1, y + radius);
    for (uint32_t x = 0; x < m.width; ++x) {
      if (!row[size_t{y} * m.width + x]) continue;
      for (uint32_t ny = y0; ny <= y1; ++ny) m.bits[size_t{ny} * m.width + x] = 1;
    }
  }
}

}  // namespace

size_t PixelMask::count() const { return static_cast<size_t>(std::count(bits.begin(), bits.end(), uint8_t{1})); }

PixelMask triangleEdgeMask(uint32_t width, uint32_t height, std::span<const glm::dvec3> screen,
                           std::span<const uint8_t> usable, std::span<const uint32_t> indices, uint32_t radius) {
  PixelMask m;
  m.width = width;
  m.height = height;
  m.bits.assign(size_t{width} * height, 0);
  if (width == 0 || height == 0) return m;
  auto ok = [&](uint32_t v) {
    if (v >= screen.size()) return false;
    if (!usable.empty() && (v >= usable.size() || usable[v] == 0)) return false;
    return std::isfinite(screen[v].x) && std::isfinite(screen[v].y);
  };
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const uint32_t v[3] = {indices[t], indices[t + 1], indices[t + 2]};
    if (!ok(v[0]) || !ok(v[1]) || !ok(v[2])) continue;
    for (int e = 0; e < 3; ++e) {
      markSegment(glm::dvec2(screen[v[e]]), glm::dvec2(screen[v[(e + 1) % 3]]), width, height, m.bits);
    }
  }
  grow(m, radius);
  return m;
}

}  // namespace skinview::image
