#pragma once
// ASCII text drawn into an Rgba8Image with stb_easy_font's segment font
// (Debian's libstb-dev), for labels on contact sheets and frames. Integer
// scales only, no anti-aliasing: the output is the same on every machine.
//
// The font, in font units (one unit = `scale` pixels): glyphs are built of
// 1-unit-thick strokes, capitals and digits are 7 units tall, letters with
// descenders reach 9 units below the top of the line, lines are 12 units apart.
// Characters outside printable ASCII (32..126) are drawn as '?'.
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

#include "engine/image/image.hpp"

namespace skinview::image {

using Rgba8 = std::array<uint8_t, 4>;  // straight (not premultiplied) R, G, B, A

struct TextStyle {
  uint32_t scale = 1;                 // pixels per font unit, >= 1 (0 is treated as 1)
  Rgba8 color = {255, 255, 255, 255};  // alpha < 255 blends the ink over the image
  // A box behind the text (alpha-blended), `padding` font units wider on every
  // side than the ink; empty: no box.
  std::optional<Rgba8> backing;
  uint32_t padding = 1;  // font units
};

// A pixel rectangle; x and y may be negative (partly outside the image).
struct TextBox {
  int32_t x = 0;
  int32_t y = 0;
  uint32_t width = 0;
  uint32_t height = 0;
  bool operator==(const TextBox&) const = default;
};

// The rectangle drawText would cover with its top-left corner at (0, 0): the
// ink's bounding box, plus the padding when there is a backing box. Empty
// text (or only spaces) without a backing box is 0x0.
TextBox measureText(std::string_view text, const TextStyle& style);

// Draws `text` with the top-left of its box (see measureText) at pixel
// (x, y), clipped to the image: first the backing box, then the ink, each
// pixel blended once ("over": out = src * a + dst * (1 - a), alpha likewise),
// so overlapping strokes never darken. Returns the box in image coordinates,
// before clipping.
TextBox drawText(Rgba8Image& image, int32_t x, int32_t y, std::string_view text, const TextStyle& style);

// Blends `color` over every pixel of `box` that lies inside the image.
void fillBox(Rgba8Image& image, const TextBox& box, const Rgba8& color);

}  // namespace skinview::image
