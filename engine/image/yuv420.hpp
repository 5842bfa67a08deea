#pragma once
// RGBA pictures as the 4:2:0 YUV that H.264 and VP9 store, so that a video's
// colours are the picture's wherever it is played: BT.709 matrix, limited
// ("TV") range, which is what a player assumes of an HD video and what
// app/video_output.cpp tags the stream with (primaries BT.709, matrix BT.709,
// transfer sRGB, range TV).
//
// The picture's bytes are sRGB-encoded R'G'B' (not linear); as every video
// encoder does, the matrix is applied to them as they are:
//   Y' = 0.2126 R' + 0.7152 G' + 0.0722 B'
//   Y  = 16 + 219 Y'   Cb = 128 + 224 (B' - Y') / 1.8556   Cr = 128 + 224 (R' - Y') / 1.5748
// with R', G', B' = byte / 255. Alpha is ignored (the picture is opaque).
//
// Chroma is sited as H.264's default ("left", MPEG-2's): horizontally on
// each even column, filtered [1 2 1] / 4 over columns x-1..x+1 (the edge
// repeated), vertically between the two rows (their mean). Fixed-point
// arithmetic with 16 fractional bits, rounded: every value is within 1 of
// the formula in double precision, and exact for the primaries, black, white
// and grey (tests/image/yuv420_test.cpp).
#include <cstddef>
#include <cstdint>
#include <span>

#include "engine/image/image.hpp"
#include "engine/util/result.hpp"

namespace skinview::image {

// Bytes of a width x height frame in I420 (planar: Y, then Cb, then Cr, each
// plane's rows packed): width * height * 3 / 2 for even sizes.
size_t yuv420Bytes(uint32_t width, uint32_t height);

// Converts `rgba` into `out` (yuv420Bytes of its size). Fails, saying which,
// on an odd width or height (4:2:0 needs both even), a picture whose pixels
// are not width * height * 4 bytes, or an `out` of the wrong size.
Result<void> rgbaToYuv420(const Rgba8Image& rgba, std::span<uint8_t> out);
// The same from pixels with padded rows (a mapped readback); a view whose
// rowBytes is below width * 4 is refused.
Result<void> rgbaToYuv420(const Rgba8View& rgba, std::span<uint8_t> out);

}  // namespace skinview::image
