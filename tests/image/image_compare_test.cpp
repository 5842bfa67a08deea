#include "engine/image/image_compare.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tests/image/test_support.hpp"

namespace skinview::image {
namespace {

constexpr uint32_t kWidth = 64;
constexpr uint32_t kHeight = 48;

// Background gradient: r = 3x, g = 4y, b = 100. Neighbours differ by 3 or 4,
// inside the default tolerance, like the smooth shading of a render; every
// channel stays below 236 so that a +20 shift never clamps.
Rgba8Image background(uint32_t width = kWidth, uint32_t height = kHeight) {
  Rgba8Image image(width, height);
  for (uint32_t y = 0; y < height; ++y) {
    for (uint32_t x = 0; x < width; ++x) {
      uint8_t* p = image.at(x, y);
      p[0] = static_cast<uint8_t>((3 * x) % 190);
      p[1] = static_cast<uint8_t>((4 * y) % 190);
      p[2] = 100;
      p[3] = 255;
    }
  }
  return image;
}

// Shape colour: blue is 40 away from the background everywhere.
constexpr uint8_t kShape[4] = {230, 30, 60, 255};

void paint(Rgba8Image& image, uint32_t x, uint32_t y, const uint8_t* colour) {
  std::copy(colour, colour + 4, image.at(x, y));
}

// Rectangle [20, 44) x [14, 34), moved right by dx.
constexpr uint32_t kRectX0 = 20, kRectX1 = 44, kRectY0 = 14, kRectY1 = 34;
constexpr uint32_t kRectHeight = kRectY1 - kRectY0;
bool insideRect(uint32_t x, uint32_t y, uint32_t dx) {
  return x >= kRectX0 + dx && x < kRectX1 + dx && y >= kRectY0 && y < kRectY1;
}

// Disc of radius 11 around (30.5, 23.5), moved right by dx: a silhouette
// with edges in every direction.
bool insideDisc(uint32_t x, uint32_t y, uint32_t dx) {
  const double fx = static_cast<double>(x) - 30.5 - static_cast<double>(dx);
  const double fy = static_cast<double>(y) - 23.5;
  return fx * fx + fy * fy <= 121.0;
}

template <typename Inside>
Rgba8Image scene(Inside inside, uint32_t dx) {
  Rgba8Image image = background();
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      if (inside(x, y, dx)) paint(image, x, y, kShape);
    }
  }
  return image;
}

Rgba8Image rectScene(uint32_t dx = 0) { return scene(insideRect, dx); }
Rgba8Image discScene(uint32_t dx = 0) { return scene(insideDisc, dx); }

// Positions where the shape covers one image but not the other.
template <typename Inside>
uint64_t countEdgePixels(Inside inside, uint32_t dx) {
  uint64_t n = 0;
  for (uint32_t y = 0; y < kHeight; ++y) {
    for (uint32_t x = 0; x < kWidth; ++x) {
      if (inside(x, y, 0) != inside(x, y, dx)) ++n;
    }
  }
  return n;
}

Rgba8Image shifted(const Rgba8Image& image, int delta) {
  Rgba8Image out = image;
  for (size_t i = 0; i < out.pixels.size(); ++i) {
    if (i % 4 != 3) out.pixels[i] = static_cast<uint8_t>(out.pixels[i] + delta);  // alpha stays 255
  }
  return out;
}

bool isColour(const uint8_t* p, uint8_t r, uint8_t g, uint8_t b) {
  return p[0] == r && p[1] == g && p[2] == b && p[3] == 255;
}

// A deliberately naive rule A / rule B: every pixel of both images searches
// its neighbourhood, no fast paths. The production code must agree with it.
struct Reference {
  uint64_t differing = 0;
  uint64_t unmatched = 0;
  int maxDifference = 0;
  int firstX = -1;
  int firstY = -1;
};

Reference reference(const Rgba8Image& a, const Rgba8Image& e, int tolerance, int radius) {
  const auto close = [&](const uint8_t* p, const uint8_t* q) {
    for (int c = 0; c < 4; ++c) {
      if (std::abs(p[c] - q[c]) > tolerance) return false;
    }
    return true;
  };
  const auto matched = [&](const uint8_t* p, const Rgba8Image& other, int x, int y) {
    for (int ny = y - radius; ny <= y + radius; ++ny) {
      for (int nx = x - radius; nx <= x + radius; ++nx) {
        if (nx < 0 || ny < 0 || nx >= static_cast<int>(other.width) || ny >= static_cast<int>(other.height)) continue;
        if (close(p, other.at(static_cast<uint32_t>(nx), static_cast<uint32_t>(ny)))) return true;
      }
    }
    return false;
  };
  Reference r;
  for (uint32_t y = 0; y < a.height; ++y) {
    for (uint32_t x = 0; x < a.width; ++x) {
      int d = 0;
      for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(a.at(x, y)[c] - e.at(x, y)[c]));
      r.maxDifference = std::max(r.maxDifference, d);
      if (d > tolerance) {
        if (r.differing++ == 0) {
          r.firstX = static_cast<int>(x);
          r.firstY = static_cast<int>(y);
        }
      }
      const int ix = static_cast<int>(x);
      const int iy = static_cast<int>(y);
      if (!matched(a.at(x, y), e, ix, iy) || !matched(e.at(x, y), a, ix, iy)) ++r.unmatched;
    }
  }
  return r;
}

TEST(ImageCompare, IdenticalImagesPassExactly) {
  const Rgba8Image a = discScene();
  const Rgba8Image b = discScene();  // equal content, separate buffer
  const CompareResult r = compareImages(a, b);
  EXPECT_TRUE(r.exact);
  EXPECT_TRUE(r.pass);
  EXPECT_FALSE(r.sizeMismatch);
  EXPECT_EQ(r.differingPixels, 0u);
  EXPECT_EQ(r.unmatchedPixels, 0u);
  EXPECT_EQ(r.maxChannelDifference, 0);
  EXPECT_EQ(r.firstDifferenceX, -1);
  EXPECT_EQ(r.width, kWidth);
  EXPECT_EQ(r.expectedHeight, kHeight);
  EXPECT_NE(r.summary().find("PASS"), std::string::npos) << r.summary();
}

TEST(ImageCompare, SinglePixelBeyondToleranceFailsRuleA) {
  const Rgba8Image expected = discScene();
  Rgba8Image actual = expected;
  actual.at(12, 7)[0] = static_cast<uint8_t>(actual.at(12, 7)[0] + 200);  // 36 -> 236
  const CompareResult r = compareImages(actual, expected);
  EXPECT_FALSE(r.pass);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.unmatchedPixels, 1u);
  EXPECT_EQ(r.differingPixels, 1u);
  EXPECT_LE(r.differingFraction, CompareThresholds{}.maxDifferingFraction);  // rule B alone would pass
  EXPECT_EQ(r.maxChannelDifference, 200);
  EXPECT_EQ(r.firstDifferenceX, 12);
  EXPECT_EQ(r.firstDifferenceY, 7);
  EXPECT_DOUBLE_EQ(r.meanAbsoluteDifference, 200.0 / (kWidth * kHeight * 4.0));
  EXPECT_DOUBLE_EQ(r.differingFraction, 1.0 / (kWidth * kHeight));
}

TEST(ImageCompare, SinglePixelWithinTolerancePassesInexactly) {
  const Rgba8Image expected = discScene();
  Rgba8Image actual = expected;
  const int tolerance = CompareThresholds{}.channelTolerance;
  actual.at(40, 30)[0] = static_cast<uint8_t>(actual.at(40, 30)[0] + tolerance);
  actual.at(40, 30)[2] = static_cast<uint8_t>(actual.at(40, 30)[2] - tolerance);
  const CompareResult r = compareImages(actual, expected);
  EXPECT_TRUE(r.pass) << r.summary();
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.differingPixels, 0u);
  EXPECT_EQ(r.unmatchedPixels, 0u);
  EXPECT_EQ(r.maxChannelDifference, tolerance);
  EXPECT_EQ(r.firstDifferenceX, -1);
}

TEST(ImageCompare, ShapeShiftedByOnePixelFailsOnlyRuleB) {
  const CompareResult r = compareImages(discScene(1), discScene(0));
  const uint64_t edges = countEdgePixels(insideDisc, 1);
  ASSERT_GT(edges, 0u);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.unmatchedPixels, 0u);  // every pixel finds itself one step away
  EXPECT_EQ(r.differingPixels, edges);
  EXPECT_DOUBLE_EQ(r.differingFraction, static_cast<double>(edges) / (kWidth * kHeight));
  EXPECT_GT(r.differingFraction, CompareThresholds{}.maxDifferingFraction);

  CompareThresholds generous;
  generous.maxDifferingFraction = 0.5;
  EXPECT_TRUE(compareImages(discScene(1), discScene(0), generous).pass) << "only rule B should have failed";
}

TEST(ImageCompare, ShapeShiftedByThreePixelsFailsBothRules) {
  const CompareResult r = compareImages(rectScene(3), rectScene(0));
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.differingPixels, countEdgePixels(insideRect, 3));
  EXPECT_EQ(r.differingPixels, 2u * 3u * kRectHeight);
  // Per side, the 3-pixel band holds 3 unmatched positions per row, except
  // the top and bottom rows of the rectangle where the background above or
  // below offers a match to one of them: 2 * (3 * (h - 2) + 2 * 2) = 6h - 4.
  EXPECT_EQ(r.unmatchedPixels, 6u * kRectHeight - 4u);
  const Reference ref = reference(rectScene(3), rectScene(0), 8, 1);
  EXPECT_EQ(r.unmatchedPixels, ref.unmatched);
}

TEST(ImageCompare, ColourShiftOf20FailsEverywhere) {
  const Rgba8Image expected = discScene();
  const CompareResult r = compareImages(shifted(expected, 20), expected);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.differingPixels, uint64_t{kWidth} * kHeight);
  EXPECT_EQ(r.unmatchedPixels, uint64_t{kWidth} * kHeight);
  EXPECT_EQ(r.maxChannelDifference, 20);
  EXPECT_DOUBLE_EQ(r.meanAbsoluteDifference, 20.0 * 3.0 / 4.0);  // alpha unchanged
  EXPECT_EQ(r.firstDifferenceX, 0);
  EXPECT_EQ(r.firstDifferenceY, 0);
}

TEST(ImageCompare, ColourShiftOf5Passes) {
  const Rgba8Image expected = discScene();
  const CompareResult r = compareImages(shifted(expected, 5), expected);
  EXPECT_TRUE(r.pass) << r.summary();
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.differingPixels, 0u);
  EXPECT_EQ(r.maxChannelDifference, 5);
  EXPECT_DOUBLE_EQ(r.meanAbsoluteDifference, 5.0 * 3.0 / 4.0);
}

TEST(ImageCompare, SizeMismatchFails) {
  const CompareResult r = compareImages(background(kWidth, kHeight), background(kHeight, kWidth));
  EXPECT_TRUE(r.sizeMismatch);
  EXPECT_FALSE(r.pass);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.width, kWidth);
  EXPECT_EQ(r.expectedWidth, kHeight);
  EXPECT_NE(r.summary().find("size mismatch"), std::string::npos) << r.summary();

  // Identical overlap does not save it.
  const CompareResult cropped = compareImages(background(32, 24), background());
  EXPECT_TRUE(cropped.sizeMismatch);
  EXPECT_FALSE(cropped.pass);
  EXPECT_EQ(cropped.differingPixels, 0u);

  Rgba8Image malformed(4, 4);
  malformed.pixels.resize(7);
  EXPECT_TRUE(compareImages(malformed, Rgba8Image(4, 4)).sizeMismatch);
}

TEST(ImageCompare, VanishedThinLineIsCaughtByRuleA) {
  Rgba8Image expected = background();
  constexpr uint8_t kWhite[4] = {250, 250, 250, 255};
  constexpr uint32_t kLength = 5;  // 5 / 3072 = 0.16 %: within rule B's budget
  for (uint32_t y = 10; y < 10 + kLength; ++y) paint(expected, 40, y, kWhite);
  const Rgba8Image actual = background();
  const CompareResult r = compareImages(actual, expected);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.differingPixels, kLength);
  EXPECT_LE(r.differingFraction, CompareThresholds{}.maxDifferingFraction);
  // Only the expected -> actual direction sees it: the background that replaced
  // the line matches the background beside the line.
  EXPECT_EQ(r.unmatchedPixels, kLength);
  EXPECT_EQ(r.firstDifferenceX, 40);
  EXPECT_EQ(r.firstDifferenceY, 10);
}

TEST(ImageCompare, ThresholdsChangeTheVerdict) {
  CompareThresholds noSearch;
  noSearch.neighbourhoodRadius = 0;
  noSearch.maxDifferingFraction = 1.0;
  EXPECT_EQ(compareImages(discScene(1), discScene(0), noSearch).unmatchedPixels, countEdgePixels(insideDisc, 1));

  CompareThresholds loose;
  loose.channelTolerance = 20;
  EXPECT_TRUE(compareImages(shifted(discScene(), 20), discScene(), loose).pass);

  // Three pixels away the gradient has moved by 9 in red, hence tolerance 12.
  CompareThresholds wide;
  wide.neighbourhoodRadius = 3;
  wide.channelTolerance = 12;
  wide.maxDifferingFraction = 1.0;
  EXPECT_EQ(compareImages(rectScene(3), rectScene(0), wide).unmatchedPixels, 0u);
}

TEST(ImageCompare, AgreesWithNaiveReference) {
  uint32_t state = 12345;
  const auto next = [&] {
    state = state * 1664525u + 1013904223u;
    return state >> 8;
  };
  for (int round = 0; round < 6; ++round) {
    const Rgba8Image expected = discScene(0);
    Rgba8Image actual = discScene(static_cast<uint32_t>(round % 3));
    for (int i = 0; i < 150; ++i) {  // scattered noise of every size
      uint8_t* p = actual.at(next() % kWidth, next() % kHeight);
      const int channel = static_cast<int>(next() % 4);
      const int delta = static_cast<int>(next() % 61) - 30;
      p[channel] = static_cast<uint8_t>(std::clamp(p[channel] + delta, 0, 255));
    }
    for (const int tolerance : {0, 8}) {
      for (const int radius : {0, 1, 2}) {
        CompareThresholds t;
        t.channelTolerance = tolerance;
        t.neighbourhoodRadius = radius;
        const CompareResult r = compareImages(actual, expected, t);
        const Reference ref = reference(actual, expected, tolerance, radius);
        SCOPED_TRACE(::testing::Message() << "round " << round << " tolerance " << tolerance << " radius " << radius);
        EXPECT_EQ(r.differingPixels, ref.differing);
        EXPECT_EQ(r.unmatchedPixels, ref.unmatched);
        EXPECT_EQ(r.maxChannelDifference, ref.maxDifference);
        EXPECT_EQ(r.firstDifferenceX, ref.firstX);
        EXPECT_EQ(r.firstDifferenceY, ref.firstY);
      }
    }
  }
}

TEST(ImageCompare, DiffImageMarksUnmatchedRedAndDifferingYellow) {
  const Rgba8Image expected = discScene();
  Rgba8Image actual = expected;
  actual.at(12, 7)[0] = static_cast<uint8_t>(actual.at(12, 7)[0] + 200);
  const Rgba8Image diff = makeDiffImage(actual, expected);
  ASSERT_EQ(diff.width, expected.width);
  ASSERT_EQ(diff.height, expected.height);
  EXPECT_TRUE(isColour(diff.at(12, 7), 255, 0, 0));
  for (uint32_t y = 0; y < diff.height; ++y) {
    for (uint32_t x = 0; x < diff.width; ++x) {
      if (x == 12 && y == 7) continue;
      const uint8_t* p = diff.at(x, y);
      ASSERT_TRUE(p[0] == p[1] && p[1] == p[2] && p[3] == 255) << "not dim gray at " << x << ", " << y;
      ASSERT_LE(p[0], 255 / 3) << "not dimmed at " << x << ", " << y;
    }
  }

  // A one-pixel shift: every edge pixel is yellow (rule B only), none red.
  const Rgba8Image shiftDiff = makeDiffImage(discScene(1), discScene(0));
  uint64_t yellow = 0, red = 0;
  for (uint32_t y = 0; y < shiftDiff.height; ++y) {
    for (uint32_t x = 0; x < shiftDiff.width; ++x) {
      if (isColour(shiftDiff.at(x, y), 255, 255, 0)) ++yellow;
      if (isColour(shiftDiff.at(x, y), 255, 0, 0)) ++red;
    }
  }
  EXPECT_EQ(yellow, countEdgePixels(insideDisc, 1));
  EXPECT_EQ(red, 0u);

  // Different sizes: the canvas covers both, positions outside the overlap red.
  const Rgba8Image sized = makeDiffImage(background(30, 10), background(20, 16));
  EXPECT_EQ(sized.width, 30u);
  EXPECT_EQ(sized.height, 16u);
  EXPECT_TRUE(isColour(sized.at(25, 5), 255, 0, 0));
  EXPECT_TRUE(isColour(sized.at(5, 12), 255, 0, 0));
  EXPECT_FALSE(isColour(sized.at(5, 5), 255, 0, 0));
}

TEST(ImageCompare, SummaryStatesEveryFigure) {
  const Rgba8Image expected = discScene();
  Rgba8Image actual = expected;
  actual.at(12, 7)[0] = static_cast<uint8_t>(actual.at(12, 7)[0] + 200);
  const CompareResult r = compareImages(actual, expected);
  const std::string s = r.summary();
  EXPECT_EQ(s.find('\n'), std::string::npos) << "summary must be one line";
  EXPECT_EQ(s.rfind("FAIL", 0), 0u) << s;
  EXPECT_NE(s.find("1 unmatched pixel,"), std::string::npos) << s;
  EXPECT_NE(s.find(std::to_string(r.differingPixels) + " differing"), std::string::npos) << s;
  EXPECT_NE(s.find("max channel diff " + std::to_string(r.maxChannelDifference)), std::string::npos) << s;
  EXPECT_NE(s.find("(12, 7)"), std::string::npos) << s;
  char mean[32];
  std::snprintf(mean, sizeof mean, "mean %.3g", r.meanAbsoluteDifference);
  EXPECT_NE(s.find(mean), std::string::npos) << s;
  EXPECT_NE(s.find(std::to_string(kWidth) + "x" + std::to_string(kHeight)), std::string::npos) << s;

  const std::string shift = compareImages(discScene(1), discScene(0)).summary();
  EXPECT_NE(shift.find("0 unmatched pixels"), std::string::npos) << shift;
  EXPECT_NE(shift.find(std::to_string(countEdgePixels(insideDisc, 1)) + " differing"), std::string::npos) << shift;
}

// The figures stay right at render size, and the timing printed by GoogleTest
// shows the cost (the design target is well under 100 ms per compare in
// Release, in the worst case where every pixel differs).
TEST(ImageCompare, RenderSizedImages) {
  Rgba8Image expected(1280, 720);
  for (uint32_t y = 0; y < expected.height; ++y) {
    for (uint32_t x = 0; x < expected.width; ++x) {
      uint8_t* p = expected.at(x, y);
      p[0] = static_cast<uint8_t>(x / 6);
      p[1] = static_cast<uint8_t>(y / 4);
      p[2] = static_cast<uint8_t>((x + y) / 10);
      p[3] = 255;
    }
  }
  Rgba8Image nearly = expected;
  nearly.at(640, 360)[1] = static_cast<uint8_t>(nearly.at(640, 360)[1] + 100);

  const auto start = std::chrono::steady_clock::now();
  const CompareResult one = compareImages(nearly, expected);
  const CompareResult all = compareImages(shifted(expected, 20), expected);
  const auto ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  RecordProperty("two_compares_ms", std::to_string(ms));

  EXPECT_EQ(one.unmatchedPixels, 1u);
  EXPECT_EQ(one.firstDifferenceX, 640);
  EXPECT_EQ(one.firstDifferenceY, 360);
  EXPECT_EQ(all.differingPixels, uint64_t{1280} * 720);
  EXPECT_EQ(all.unmatchedPixels, uint64_t{1280} * 720);
}

}  // namespace
}  // namespace skinview::image
