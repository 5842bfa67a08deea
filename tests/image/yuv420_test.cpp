// image::rgbaToYuv420 against its formula (engine/image/yuv420.hpp) worked
// in double precision here: exact for the primaries, black, white and grey,
// within 1 everywhere on a random picture, chroma sited on the even columns
// with the edge repeated; bad sizes refused. The video it feeds is checked
// against ffmpeg's decoding in tests/app/video_cli_test.cpp.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <iostream>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "engine/image/yuv420.hpp"
#include "engine/image/yuv420_rows.hpp"

namespace skinview::image {
namespace {

struct Yuv {
  double y, cb, cr;
};

// The header's formula for one R'G'B' (bytes), unrounded.
Yuv formula(double r, double g, double b) {
  r /= 255.0, g /= 255.0, b /= 255.0;
  const double luma = 0.2126 * r + 0.7152 * g + 0.0722 * b;
  return {16.0 + 219.0 * luma, 128.0 + 224.0 * (b - luma) / 1.8556, 128.0 + 224.0 * (r - luma) / 1.5748};
}

Rgba8Image flat(uint32_t w, uint32_t h, uint8_t r, uint8_t g, uint8_t b) {
  Rgba8Image image(w, h);
  for (size_t i = 0; i < image.pixels.size(); i += 4) {
    image.pixels[i] = r, image.pixels[i + 1] = g, image.pixels[i + 2] = b, image.pixels[i + 3] = 255;
  }
  return image;
}

std::vector<uint8_t> convert(const Rgba8Image& image) {
  std::vector<uint8_t> out(yuv420Bytes(image.width, image.height));
  Result<void> done = rgbaToYuv420(image, out);
  EXPECT_TRUE(done) << done.error();
  return out;
}

TEST(Yuv420, PrimariesBlackWhiteAndGreyAreTheFormulaRounded) {
  const uint8_t colours[][3] = {{0, 0, 0},   {255, 255, 255}, {128, 128, 128}, {255, 0, 0},
                                {0, 255, 0}, {0, 0, 255},     {255, 255, 0},   {0, 255, 255}};
  for (const auto& c : colours) {
    const std::vector<uint8_t> out = convert(flat(4, 2, c[0], c[1], c[2]));
    const Yuv want = formula(c[0], c[1], c[2]);
    SCOPED_TRACE(::testing::Message() << int(c[0]) << "," << int(c[1]) << "," << int(c[2]));
    for (size_t i = 0; i < 8; ++i) EXPECT_EQ(out[i], std::lround(want.y));
    for (size_t i = 8; i < 10; ++i) EXPECT_EQ(out[i], std::lround(want.cb));
    for (size_t i = 10; i < 12; ++i) EXPECT_EQ(out[i], std::lround(want.cr));
  }
  // The range's ends: black 16, white 235, neutral chroma 128; pure blue
  // and red reach the chroma ends, 240.
  const std::vector<uint8_t> white = convert(flat(2, 2, 255, 255, 255));
  EXPECT_EQ(white[0], 235);
  EXPECT_EQ(white[4], 128);
  EXPECT_EQ(convert(flat(2, 2, 0, 0, 0))[0], 16);
  EXPECT_EQ(convert(flat(2, 2, 0, 0, 255))[4], 240);
  EXPECT_EQ(convert(flat(2, 2, 255, 0, 0))[5], 240);
}

TEST(Yuv420, ARandomPictureIsWithinOneOfTheFormulaWithLeftSitedChroma) {
  constexpr uint32_t w = 38, h = 14;
  Rgba8Image image(w, h);
  std::mt19937 random(7);
  for (uint8_t& v : image.pixels) v = static_cast<uint8_t>(random() & 0xff);
  const std::vector<uint8_t> out = convert(image);
  auto px = [&](uint32_t x, uint32_t y, size_t c) { return double(image.pixels[(size_t{y} * w + x) * 4 + c]); };
  int worst = 0;
  size_t exact = 0, total = 0;
  auto expectNear = [&](uint8_t got, double want) {
    const int d = std::abs(int(got) - int(std::lround(want)));
    worst = std::max(worst, d);
    exact += d == 0;
    ++total;
  };
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) expectNear(out[size_t{y} * w + x], formula(px(x, y, 0), px(x, y, 1), px(x, y, 2)).y);
  }
  for (uint32_t cy = 0; cy < h / 2; ++cy) {
    for (uint32_t cx = 0; cx < w / 2; ++cx) {
      // Columns 2cx-1, 2cx, 2cx+1 weighted 1, 2, 1 (column -1 is column 0),
      // rows 2cy and 2cy+1 alike.
      const uint32_t x = 2 * cx, left = x == 0 ? 0 : x - 1;
      double rgb[3] = {0, 0, 0};
      for (size_t c = 0; c < 3; ++c) {
        for (uint32_t y : {2 * cy, 2 * cy + 1}) rgb[c] += (px(left, y, c) + 2 * px(x, y, c) + px(x + 1, y, c)) / 8.0;
      }
      const Yuv want = formula(rgb[0], rgb[1], rgb[2]);
      expectNear(out[size_t{w} * h + cy * (w / 2) + cx], want.cb);
      expectNear(out[size_t{w} * h + (w / 2) * (h / 2) + cy * (w / 2) + cx], want.cr);
    }
  }
  EXPECT_LE(worst, 1);
  EXPECT_GT(exact, total * 99 / 100) << exact << " of " << total << " exact";
}

TEST(Yuv420, ChromaIsSitedOnTheEvenColumns) {
  // A red column on black, at an even column and at an odd one: even, it is
  // the centre tap of its chroma sample (half of red's Cr offset); odd, a
  // side tap of the two samples beside it (a quarter each).
  for (uint32_t column : {2u, 3u}) {
    Rgba8Image image = flat(8, 2, 0, 0, 0);
    for (uint32_t y = 0; y < 2; ++y) image.pixels[(size_t{y} * 8 + column) * 4] = 255;
    const std::vector<uint8_t> out = convert(image);
    const uint8_t* cr = out.data() + 16 + 4;
    const double full = formula(255, 0, 0).cr - 128.0;  // red's whole Cr offset
    if (column == 2) {
      EXPECT_EQ(cr[0], 128);
      EXPECT_EQ(cr[1], std::lround(128.0 + full * 2.0 / 4.0));  // centre tap: half
      EXPECT_EQ(cr[2], 128);
    } else {
      EXPECT_EQ(cr[1], std::lround(128.0 + full / 4.0));  // side tap of samples 1 and 2
      EXPECT_EQ(cr[2], std::lround(128.0 + full / 4.0));
      EXPECT_EQ(cr[0], 128);
      EXPECT_EQ(cr[3], 128);
    }
  }
}

// Every row loop (SSE2 and, where the CPU has it, AVX2 on x86; the one
// rgbaToYuv420 uses) writes the scalar loop's bytes, at every width from 2 to
// 100 (groups of 32 and 16 columns and every tail after them) and at 1280,
// on random pixels and on the extremes (all 0, all 255).
TEST(Yuv420, EveryRowLoopWritesTheScalarLoopsBytes) {
  using Loop = std::function<void(const uint8_t*, const uint8_t*, uint32_t, uint8_t*, uint8_t*, uint8_t*, uint8_t*)>;
  std::vector<std::pair<std::string, Loop>> loops = {{"in use", detail::yuv420Rows}};
#if defined(SKINVIEW_YUV420_SSE2)
  loops.emplace_back("SSE2", [](const uint8_t* t, const uint8_t* b, uint32_t w, uint8_t* y0, uint8_t* y1, uint8_t* cb,
                                uint8_t* cr) { detail::yuv420RowsSse2(t, b, 0, w, y0, y1, cb, cr); });
  if (detail::cpuHasAvx2()) {
    loops.emplace_back("AVX2", detail::yuv420RowsAvx2);
  } else {
    std::cout << "this CPU has no AVX2: its loop is not compared here\n";
  }
#endif
  std::mt19937 random(11);
  std::vector<uint32_t> widths;
  for (uint32_t w = 2; w <= 100; w += 2) widths.push_back(w);
  widths.push_back(1280);
  size_t compared = 0;
  for (const auto& [name, loop] : loops) {
    for (uint32_t w : widths) {
      for (int fill : {-1, 0, 255}) {
        std::vector<uint8_t> top(size_t{w} * 4), bottom(size_t{w} * 4);
        for (uint8_t& v : top) v = fill < 0 ? static_cast<uint8_t>(random() & 0xff) : static_cast<uint8_t>(fill);
        for (uint8_t& v : bottom) v = fill < 0 ? static_cast<uint8_t>(random() & 0xff) : static_cast<uint8_t>(fill);
        // Each output with a guard byte after it: nothing is written past the row.
        std::vector<uint8_t> want(3 * size_t{w} + 4, 0xa5), got(3 * size_t{w} + 4, 0xa5);
        auto rows = [w](std::vector<uint8_t>& out) {
          uint8_t* yTop = out.data();
          return std::array<uint8_t*, 4>{yTop, yTop + w + 1, yTop + 2 * w + 2, yTop + 2 * w + 2 + w / 2 + 1};
        };
        const std::array<uint8_t*, 4> s = rows(want), v = rows(got);
        detail::yuv420RowsScalar(top.data(), bottom.data(), 0, w, s[0], s[1], s[2], s[3]);
        loop(top.data(), bottom.data(), w, v[0], v[1], v[2], v[3]);
        ASSERT_EQ(got, want) << name << ", width " << w << ", fill " << fill;
        ++compared;
      }
    }
  }
  EXPECT_EQ(compared, loops.size() * widths.size() * 3);
}

TEST(Yuv420, OddSizesAndWrongBuffersAreRefused) {
  std::vector<uint8_t> out(yuv420Bytes(3, 2));
  Result<void> odd = rgbaToYuv420(flat(3, 2, 0, 0, 0), out);
  ASSERT_FALSE(odd);
  EXPECT_NE(odd.error().find("even width and height, not 3x2"), std::string::npos) << odd.error();
  std::vector<uint8_t> small(5);
  Result<void> wrong = rgbaToYuv420(flat(2, 2, 0, 0, 0), small);
  ASSERT_FALSE(wrong);
  EXPECT_NE(wrong.error().find("holds 5 bytes, not 6"), std::string::npos) << wrong.error();
  Rgba8Image torn = flat(2, 2, 0, 0, 0);
  torn.pixels.pop_back();
  std::vector<uint8_t> six(6);
  EXPECT_FALSE(rgbaToYuv420(torn, six));
  EXPECT_EQ(yuv420Bytes(1280, 720), 1280u * 720u * 3u / 2u);
  // A view whose rows overlap (less than width * 4 bytes apart).
  const Rgba8Image four = flat(4, 2, 0, 0, 0);
  std::vector<uint8_t> twelve(yuv420Bytes(4, 2));
  Result<void> overlapping = rgbaToYuv420(Rgba8View{four.pixels.data(), 4, 2, 12}, twelve);
  ASSERT_FALSE(overlapping);
  EXPECT_NE(overlapping.error().find("rows are 12 bytes apart, less than 4x4"), std::string::npos)
      << overlapping.error();
}

// Padded rows (a mapped readback's) convert to the bytes of the same picture
// without padding.
TEST(Yuv420, PaddedRowsGiveTheTightPicturesBytes) {
  std::mt19937 random(7);
  for (uint32_t width : {2u, 18u, 1280u}) {
    const uint32_t height = 6;
    const size_t rowBytes = size_t{width} * 4 + 64;
    std::vector<uint8_t> padded(rowBytes * height);
    for (uint8_t& b : padded) b = static_cast<uint8_t>(random());
    Rgba8Image tight(width, height);
    for (uint32_t y = 0; y < height; ++y) std::memcpy(tight.at(0, y), padded.data() + y * rowBytes, size_t{width} * 4);
    std::vector<uint8_t> fromTight(yuv420Bytes(width, height)), fromPadded(yuv420Bytes(width, height));
    ASSERT_TRUE(rgbaToYuv420(tight, fromTight));
    ASSERT_TRUE(rgbaToYuv420(Rgba8View{padded.data(), width, height, rowBytes}, fromPadded));
    EXPECT_TRUE(fromTight == fromPadded) << width;
  }
}

}  // namespace
}  // namespace skinview::image
