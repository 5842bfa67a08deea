// image::triangleEdgeMask and the golden metric with forgiven pixels
// (compareImagesOffMask, makeMaskedDiffImage): the picture half of
// `skinview compare`'s verdict.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "engine/image/edge_mask.hpp"
#include "engine/image/image_compare.hpp"

using namespace skinview::image;

namespace {

TEST(EdgeMask, MarksThePixelsEdgesPassThroughAndNotTheInterior) {
  // A large triangle: (2, 2), (28, 2), (2, 28) in a 32x32 image.
  const std::vector<glm::dvec3> screen = {{2.5, 2.5, 0}, {28.5, 2.5, 0}, {2.5, 28.5, 0}};
  const std::vector<uint32_t> tri = {0, 1, 2};
  const PixelMask m = triangleEdgeMask(32, 32, screen, {}, tri, 0);
  EXPECT_TRUE(m.at(2, 2));
  EXPECT_TRUE(m.at(15, 2));   // on the top edge
  EXPECT_TRUE(m.at(2, 15));   // on the left edge
  EXPECT_TRUE(m.at(15, 15));  // on the diagonal x + y = 31
  EXPECT_FALSE(m.at(8, 8));   // inside
  EXPECT_FALSE(m.at(25, 25)); // outside
  // Every pixel the diagonal crosses is marked (no gaps).
  for (int x = 3; x < 28; ++x) EXPECT_TRUE(m.at(static_cast<uint32_t>(x), static_cast<uint32_t>(30 - x)) || m.at(static_cast<uint32_t>(x), static_cast<uint32_t>(31 - x))) << x;
  // Growing by one pixel takes the neighbours of the edge and no more.
  const PixelMask grown = triangleEdgeMask(32, 32, screen, {}, tri, 1);
  EXPECT_TRUE(grown.at(15, 3));
  EXPECT_TRUE(grown.at(3, 15));
  EXPECT_FALSE(grown.at(15, 5));
  EXPECT_GT(grown.count(), m.count());
}

TEST(EdgeMask, ClipsEdgesToTheImageAndSkipsUnusableTriangles) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  // An edge from far off the left to the middle: only pixels inside are marked.
  const std::vector<glm::dvec3> screen = {{-1e9, 8.5, 0}, {8.5, 8.5, 0}, {8.5, 9.5, 0}, {nan, 3, 0}};
  const PixelMask m = triangleEdgeMask(16, 16, screen, {}, std::vector<uint32_t>{0, 1, 2}, 0);
  EXPECT_TRUE(m.at(0, 8));
  EXPECT_TRUE(m.at(8, 8));
  EXPECT_FALSE(m.at(12, 8));
  // A vertex that is not finite, out of range, or marked unusable: nothing.
  EXPECT_EQ(triangleEdgeMask(16, 16, screen, {}, std::vector<uint32_t>{1, 2, 3}, 1).count(), 0u);
  EXPECT_EQ(triangleEdgeMask(16, 16, screen, {}, std::vector<uint32_t>{1, 2, 9}, 1).count(), 0u);
  const std::vector<uint8_t> usable = {1, 1, 0, 1};
  EXPECT_EQ(triangleEdgeMask(16, 16, screen, usable, std::vector<uint32_t>{0, 1, 2}, 1).count(), 0u);
  EXPECT_EQ(triangleEdgeMask(0, 0, screen, {}, std::vector<uint32_t>{0, 1, 2}, 1).count(), 0u);
}

Rgba8Image filled(uint32_t w, uint32_t h, uint8_t v) {
  Rgba8Image image(w, h);
  for (size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = (i % 4 == 3) ? 255 : v;
  return image;
}

TEST(CompareOffMask, AnIsolatedWrongPixelFailsOffTheMaskAndIsForgivenOnIt) {
  const Rgba8Image expected = filled(20, 10, 40);
  Rgba8Image actual = expected;
  actual.at(7, 4)[0] = 240;  // a colour nowhere near
  std::vector<uint8_t> mask(200, 0);
  MaskedCompareResult off = compareImagesOffMask(actual, expected, mask);
  EXPECT_FALSE(off.pass);
  EXPECT_FALSE(off.whole.pass);
  EXPECT_EQ(off.unmatchedOffMask, 1u);
  EXPECT_EQ(off.firstFailureX, 7);
  EXPECT_EQ(off.firstFailureY, 4);
  mask[4 * 20 + 7] = 1;
  MaskedCompareResult on = compareImagesOffMask(actual, expected, mask);
  EXPECT_TRUE(on.pass);
  EXPECT_FALSE(on.whole.pass);  // the plain metric still reports it
  EXPECT_EQ(on.forgivenPixels, 1u);
  EXPECT_EQ(on.differingOffMask, 0u);
  // A mask of the wrong size forgives nothing.
  EXPECT_FALSE(compareImagesOffMask(actual, expected, std::vector<uint8_t>(5, 1)).pass);
  EXPECT_TRUE(compareImagesOffMask(expected, expected, {}).pass);
}

TEST(CompareOffMask, ManyDifferingPixelsOffTheMaskFailTheBudget) {
  // Every pixel of one column is shifted in colour but matched nearby (the
  // column next door has that colour): rule A holds, rule B's budget fails.
  Rgba8Image expected = filled(100, 100, 40);
  for (uint32_t y = 0; y < 100; ++y) expected.at(50, y)[1] = 200;
  Rgba8Image actual = filled(100, 100, 40);
  for (uint32_t y = 0; y < 100; ++y) actual.at(51, y)[1] = 200;
  MaskedCompareResult r = compareImagesOffMask(actual, expected, std::vector<uint8_t>(10000, 0));
  EXPECT_EQ(r.unmatchedOffMask, 0u);
  EXPECT_EQ(r.differingOffMask, 200u);
  EXPECT_FALSE(r.pass);
}

TEST(CompareOffMask, TheDiffPictureColoursFailingMatchedAndForgivenPixels) {
  const Rgba8Image expected = filled(8, 8, 40);
  Rgba8Image actual = expected;
  actual.at(1, 1)[0] = 250;  // unmatched, off the mask: red
  actual.at(5, 5)[0] = 250;  // unmatched, on the mask: blue
  std::vector<uint8_t> mask(64, 0);
  mask[5 * 8 + 5] = 1;
  const Rgba8Image diff = makeMaskedDiffImage(actual, expected, mask);
  EXPECT_EQ(diff.at(1, 1)[0], 255);
  EXPECT_EQ(diff.at(1, 1)[1], 0);
  EXPECT_EQ(diff.at(5, 5)[2], 255);
  EXPECT_LT(diff.at(5, 5)[0], 255);
  EXPECT_LT(diff.at(3, 3)[0], 40);  // the dim background
}

}  // namespace
