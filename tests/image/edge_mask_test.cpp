// image::triangleEdgeMask and the golden metric with forgiven pixels
// (compareImagesOffMask, makeMaskedDiffImage): the picture half of
// `skinview compare`'s verdict.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <random>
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

TEST(EdgeMask, CollectsEachSharedEdgeOnceWithTheThirdVertexOfEveryTriangle) {
  // A quad of two triangles sharing the diagonal 0-2, and a lone repeat of one.
  const std::vector<uint32_t> indices = {0, 1, 2, 2, 3, 0, 7};
  const TriangleEdges edges = collectTriangleEdges(indices);
  ASSERT_EQ(edges.ends.size(), 5u);  // 0-1, 0-2, 0-3, 1-2, 2-3; the trailing index is no triangle
  ASSERT_EQ(edges.firstOpposite.size(), 6u);
  const std::array<uint32_t, 2> diagonal{0, 2};
  for (size_t e = 0; e < edges.ends.size(); ++e) {
    EXPECT_LT(edges.ends[e][0], edges.ends[e][1]);
    const uint32_t count = edges.firstOpposite[e + 1] - edges.firstOpposite[e];
    if (edges.ends[e] == diagonal) {
      ASSERT_EQ(count, 2u);
      EXPECT_EQ(edges.opposite[edges.firstOpposite[e]], 1u);
      EXPECT_EQ(edges.opposite[edges.firstOpposite[e] + 1], 3u);
    } else {
      EXPECT_EQ(count, 1u) << edges.ends[e][0] << "-" << edges.ends[e][1];
    }
  }
}

// Whether the segment a-b meets the closed pixel square (x, y), and how long
// the part inside is: an oracle that knows nothing of grid walking.
double lengthInPixel(glm::dvec2 a, glm::dvec2 b, int x, int y) {
  const glm::dvec2 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  const double p[4] = {-d.x, d.x, -d.y, d.y};
  const double q[4] = {a.x - x, x + 1.0 - a.x, a.y - y, y + 1.0 - a.y};
  for (int i = 0; i < 4; ++i) {
    if (p[i] == 0.0) {
      if (q[i] < 0.0) return -1.0;
      continue;
    }
    const double t = q[i] / p[i];
    if (p[i] < 0.0) t0 = std::max(t0, t); else t1 = std::min(t1, t);
  }
  return t0 <= t1 ? (t1 - t0) * glm::length(d) : -1.0;
}

TEST(EdgeMask, MarksExactlyThePixelsASegmentPassesThrough) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> coordinate(-6.0, 38.0);  // some ends off the 32x24 image
  for (int trial = 0; trial < 400; ++trial) {
    const std::vector<glm::dvec3> screen = {{coordinate(random), coordinate(random), 0},
                                            {coordinate(random), coordinate(random), 0}};
    const PixelMask m = triangleEdgeMask(32, 24, screen, {}, std::vector<uint32_t>{0, 1, 1}, 0);
    for (int y = 0; y < 24; ++y) {
      for (int x = 0; x < 32; ++x) {
        const double inside = lengthInPixel(glm::dvec2(screen[0]), glm::dvec2(screen[1]), x, y);
        const bool marked = m.at(static_cast<uint32_t>(x), static_cast<uint32_t>(y));
        // Through the pixel: marked. Marked: at least touching it (a walk
        // through a corner may take either neighbour).
        if (inside > 1e-9) {
          EXPECT_TRUE(marked) << "trial " << trial << " pixel " << x << "," << y;
        }
        if (marked) {
          EXPECT_GE(inside, -1e-12) << "trial " << trial << " pixel " << x << "," << y;
        }
      }
    }
  }
}

TEST(EdgeMask, AMeshMaskIsTheUnionOfItsTrianglesMasks) {
  // A jittered 12x9 grid of two triangles per cell; some vertices unusable,
  // so some shared edges are drawn for one of their triangles only.
  std::mt19937 random(11);
  std::uniform_real_distribution<double> jitter(-1.2, 1.2);
  std::vector<glm::dvec3> screen;
  for (int j = 0; j < 9; ++j) {
    for (int i = 0; i < 12; ++i) screen.push_back({i * 5.3 + jitter(random), j * 5.1 + jitter(random), 0});
  }
  std::vector<uint8_t> usable(screen.size(), 1);
  for (size_t v = 0; v < usable.size(); v += 7) usable[v] = 0;
  std::vector<uint32_t> indices;
  for (uint32_t j = 0; j + 1 < 9; ++j) {
    for (uint32_t i = 0; i + 1 < 12; ++i) {
      const uint32_t v = j * 12 + i;
      indices.insert(indices.end(), {v, v + 1, v + 13, v, v + 13, v + 12});
    }
  }
  for (uint32_t radius : {0u, 1u}) {
    const PixelMask whole = triangleEdgeMask(64, 48, screen, usable, indices, radius);
    std::vector<uint8_t> joined(whole.bits.size(), 0);
    for (size_t t = 0; t < indices.size(); t += 3) {
      const std::vector<uint32_t> one(indices.begin() + static_cast<std::ptrdiff_t>(t),
                                      indices.begin() + static_cast<std::ptrdiff_t>(t + 3));
      const PixelMask m = triangleEdgeMask(64, 48, screen, usable, one, radius);
      for (size_t p = 0; p < joined.size(); ++p) joined[p] |= m.bits[p];
    }
    EXPECT_EQ(whole.bits, joined) << "radius " << radius;
    EXPECT_GT(whole.count(), 0u);
    // The same edges collected once serve every frame; the output is reused.
    PixelMask reused;
    const TriangleEdges edges = collectTriangleEdges(indices);
    triangleEdgeMaskInto(reused, 64, 48, screen, usable, edges, radius);
    triangleEdgeMaskInto(reused, 64, 48, screen, usable, edges, radius);
    EXPECT_EQ(reused.bits, whole.bits);
  }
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
