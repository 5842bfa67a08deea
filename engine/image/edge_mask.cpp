#include "engine/image/edge_mask.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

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

// Marks every pixel the segment a-b passes through, walking the pixel grid
// from a to b one boundary crossing at a time (Amanatides and Woo): the cost
// is the number of pixels marked. Clipping keeps a and b in
// [0, width) x [0, height); the clamps only guard the last ulp.
void markSegment(glm::dvec2 a, glm::dvec2 b, uint32_t width, uint32_t height, std::vector<uint8_t>& bits) {
  const double x1 = static_cast<double>(width) - 1e-9, y1 = static_cast<double>(height) - 1e-9;
  const auto inside = [x1, y1](const glm::dvec2& p) { return p.x >= 0.0 && p.x <= x1 && p.y >= 0.0 && p.y <= y1; };
  if (!(inside(a) && inside(b)) && !clipSegment(a, b, 0.0, 0.0, x1, y1)) return;
  const auto cell = [](double c, uint32_t size) {
    return static_cast<int64_t>(std::min(static_cast<double>(size - 1), std::max(0.0, std::floor(c))));
  };
  int64_t x = cell(a.x, width), y = cell(a.y, height);
  const int64_t endX = cell(b.x, width), endY = cell(b.y, height);
  const glm::dvec2 d = b - a;
  const int64_t stepX = d.x > 0.0 ? 1 : -1, stepY = d.y > 0.0 ? 1 : -1;
  constexpr double kNever = std::numeric_limits<double>::infinity();
  // Parameter t along a-b (0 at a, 1 at b) of the next vertical and of the
  // next horizontal pixel boundary, and the step between two of each.
  const double deltaX = d.x != 0.0 ? 1.0 / std::abs(d.x) : kNever;
  const double deltaY = d.y != 0.0 ? 1.0 / std::abs(d.y) : kNever;
  double nextX = d.x != 0.0 ? (d.x > 0.0 ? static_cast<double>(x + 1) - a.x : a.x - static_cast<double>(x)) * deltaX : kNever;
  double nextY = d.y != 0.0 ? (d.y > 0.0 ? static_cast<double>(y + 1) - a.y : a.y - static_cast<double>(y)) * deltaY : kNever;
  bits[static_cast<size_t>(y) * width + static_cast<size_t>(x)] = 1;
  for (int64_t left = std::abs(endX - x) + std::abs(endY - y); left > 0; --left) {
    // Branch-free: which boundary comes next is as good as random.
    const bool alongX = nextX < nextY;
    x += alongX ? stepX : 0;
    y += alongX ? 0 : stepY;
    nextX += alongX ? deltaX : 0.0;
    nextY += alongX ? 0.0 : deltaY;
    x = std::clamp<int64_t>(x, 0, int64_t{width} - 1);
    y = std::clamp<int64_t>(y, 0, int64_t{height} - 1);
    bits[static_cast<size_t>(y) * width + static_cast<size_t>(x)] = 1;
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

TriangleEdges collectTriangleEdges(std::span<const uint32_t> indices) {
  struct Entry {
    uint32_t lo, hi, third;
  };
  std::vector<Entry> entries;
  entries.reserve(indices.size());
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    for (size_t e = 0; e < 3; ++e) {
      const uint32_t a = indices[t + e], b = indices[t + (e + 1) % 3], third = indices[t + (e + 2) % 3];
      entries.push_back({std::min(a, b), std::max(a, b), third});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& x, const Entry& y) {
    return x.lo != y.lo ? x.lo < y.lo : x.hi != y.hi ? x.hi < y.hi : x.third < y.third;
  });
  TriangleEdges edges;
  edges.opposite.reserve(entries.size());
  for (size_t i = 0; i < entries.size(); ++i) {
    if (i == 0 || entries[i].lo != entries[i - 1].lo || entries[i].hi != entries[i - 1].hi) {
      edges.ends.push_back({entries[i].lo, entries[i].hi});
      edges.firstOpposite.push_back(static_cast<uint32_t>(edges.opposite.size()));
    }
    edges.opposite.push_back(entries[i].third);
  }
  edges.firstOpposite.push_back(static_cast<uint32_t>(edges.opposite.size()));
  return edges;
}

void triangleEdgeMaskInto(PixelMask& m, uint32_t width, uint32_t height, std::span<const glm::dvec3> screen,
                          std::span<const uint8_t> usable, const TriangleEdges& edges, uint32_t radius) {
  m.width = width;
  m.height = height;
  m.bits.assign(size_t{width} * height, 0);
  if (width == 0 || height == 0) return;
  auto ok = [&](uint32_t v) {
    if (v >= screen.size()) return false;
    if (!usable.empty() && (v >= usable.size() || usable[v] == 0)) return false;
    return std::isfinite(screen[v].x) && std::isfinite(screen[v].y);
  };
  for (size_t e = 0; e < edges.ends.size(); ++e) {
    const auto [a, b] = edges.ends[e];
    if (!ok(a) || !ok(b)) continue;
    // Drawn when one of its triangles is wholly usable, as that triangle's
    // own three edges would be.
    bool anyTriangle = false;
    for (uint32_t i = edges.firstOpposite[e]; i < edges.firstOpposite[e + 1] && !anyTriangle; ++i) {
      anyTriangle = ok(edges.opposite[i]);
    }
    if (anyTriangle) markSegment(glm::dvec2(screen[a]), glm::dvec2(screen[b]), width, height, m.bits);
  }
  grow(m, radius);
}

PixelMask triangleEdgeMask(uint32_t width, uint32_t height, std::span<const glm::dvec3> screen,
                           std::span<const uint8_t> usable, std::span<const uint32_t> indices, uint32_t radius) {
  PixelMask m;
  triangleEdgeMaskInto(m, width, height, screen, usable, collectTriangleEdges(indices), radius);
  return m;
}

}  // namespace skinview::image
