#include "engine/image/text_label.hpp"

#include <algorithm>
#include <cstring>
#include <string>
#include <vector>

#include <stb/stb_easy_font.h>

namespace skinview::image {
namespace {

constexpr int32_t kLineAdvance = 12;  // font units between lines (stb_easy_font's)
constexpr int32_t kLineExtent = 9;    // font units from a line's top to the lowest descender

struct Quad {  // font units, half-open: [x0, x1) x [y0, y1)
  int32_t x0, y0, x1, y1;
};

// stb_easy_font's strokes for `text` with the pen at (0, 0). Its vertices are
// whole numbers (the font is made of unit segments), so the rounding is exact.
std::vector<Quad> strokes(std::string_view text) {
  std::string printable(text);
  for (char& c : printable) {
    if (c != '\n' && (c < 32 || c > 126)) c = '?';  // the font covers 32..126 only
  }
  // At most 12 strokes per glyph, 4 vertices of 16 bytes each.
  std::vector<char> vertices(64 * 12 * (printable.size() + 1));
  const int quads = stb_easy_font_print(0.0f, 0.0f, printable.data(), nullptr, vertices.data(),
                                        static_cast<int>(vertices.size()));
  std::vector<Quad> out;
  out.reserve(static_cast<size_t>(quads));
  for (int q = 0; q < quads; ++q) {
    float corner[2][2];  // vertex 0 (top-left) and vertex 2 (bottom-right): x, y
    std::memcpy(corner[0], vertices.data() + q * 64, sizeof corner[0]);
    std::memcpy(corner[1], vertices.data() + q * 64 + 32, sizeof corner[1]);
    out.push_back({static_cast<int32_t>(corner[0][0]), static_cast<int32_t>(corner[0][1]),
                   static_cast<int32_t>(corner[1][0]), static_cast<int32_t>(corner[1][1])});
  }
  return out;
}

uint8_t blendChannel(uint32_t src, uint32_t dst, uint32_t alpha) {
  return static_cast<uint8_t>((src * alpha + dst * (255 - alpha) + 127) / 255);
}

void blendPixel(uint8_t* p, const Rgba8& c) {
  const uint32_t a = c[3];
  for (int i = 0; i < 3; ++i) p[i] = blendChannel(c[static_cast<size_t>(i)], p[i], a);
  p[3] = blendChannel(255, p[3], a);  // coverage: a + dst * (1 - a)
}

// The part of `box` inside the image, as [x0, x1) x [y0, y1).
struct Clip {
  uint32_t x0 = 0, y0 = 0, x1 = 0, y1 = 0;
};

Clip clip(const Rgba8Image& image, int64_t x, int64_t y, int64_t w, int64_t h) {
  const auto limit = [](int64_t v, uint32_t hi) { return static_cast<uint32_t>(std::clamp<int64_t>(v, 0, hi)); };
  return {limit(x, image.width), limit(y, image.height), limit(x + w, image.width), limit(y + h, image.height)};
}

struct Layout {
  std::vector<Quad> quads;
  int32_t inkWidth = 0;  // font units from the pen start to the rightmost ink
  int32_t lines = 0;
};

Layout layout(std::string_view text) {
  Layout l;
  l.quads = strokes(text);
  for (const Quad& q : l.quads) l.inkWidth = std::max(l.inkWidth, q.x1);
  l.lines = text.empty() ? 0 : 1 + static_cast<int32_t>(std::count(text.begin(), text.end(), '\n'));
  return l;
}

TextBox boxOf(const Layout& l, const TextStyle& style) {
  const int64_t scale = std::max<uint32_t>(style.scale, 1);
  const int64_t pad = style.backing ? style.padding : 0;
  if (l.quads.empty() && !style.backing) return {};
  const int64_t height = l.lines == 0 ? 0 : kLineAdvance * (l.lines - 1) + kLineExtent;
  return {0, 0, static_cast<uint32_t>((l.inkWidth + 2 * pad) * scale), static_cast<uint32_t>((height + 2 * pad) * scale)};
}

}  // namespace

TextBox measureText(std::string_view text, const TextStyle& style) { return boxOf(layout(text), style); }

void fillBox(Rgba8Image& image, const TextBox& box, const Rgba8& color) {
  const Clip c = clip(image, box.x, box.y, box.width, box.height);
  for (uint32_t y = c.y0; y < c.y1; ++y) {
    for (uint32_t x = c.x0; x < c.x1; ++x) blendPixel(image.at(x, y), color);
  }
}

TextBox drawText(Rgba8Image& image, int32_t x, int32_t y, std::string_view text, const TextStyle& style) {
  const Layout l = layout(text);
  TextBox box = boxOf(l, style);
  box.x = x;
  box.y = y;
  if (style.backing) fillBox(image, box, *style.backing);

  // Ink coverage over the box first, so that pixels where strokes meet are
  // blended once.
  const Clip c = clip(image, box.x, box.y, box.width, box.height);
  if (c.x1 <= c.x0 || c.y1 <= c.y0) return box;
  const uint32_t cw = c.x1 - c.x0;
  std::vector<uint8_t> ink(size_t{cw} * (c.y1 - c.y0), 0);
  const int64_t scale = std::max<uint32_t>(style.scale, 1);
  const int64_t originX = int64_t{x} + (style.backing ? style.padding * scale : 0);
  const int64_t originY = int64_t{y} + (style.backing ? style.padding * scale : 0);
  for (const Quad& q : l.quads) {
    const Clip s = clip(image, originX + q.x0 * scale, originY + q.y0 * scale, (q.x1 - q.x0) * scale,
                        (q.y1 - q.y0) * scale);
    for (uint32_t py = s.y0; py < s.y1; ++py) {
      for (uint32_t px = s.x0; px < s.x1; ++px) ink[size_t{py - c.y0} * cw + (px - c.x0)] = 1;
    }
  }
  for (uint32_t py = c.y0; py < c.y1; ++py) {
    for (uint32_t px = c.x0; px < c.x1; ++px) {
      if (ink[size_t{py - c.y0} * cw + (px - c.x0)]) blendPixel(image.at(px, py), style.color);
    }
  }
  return box;
}

}  // namespace skinview::image
