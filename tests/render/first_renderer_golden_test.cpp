#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <vector>

#include "engine/image/image_compare.hpp"
#include "engine/render/offscreen_render.hpp"
#include "tests/support/static_mesh_still.hpp"
#include "tests/render/expect_golden.hpp"
#include "tests/support/golden.hpp"
#include "tests/support/gpu_test_context.hpp"
#include "tests/support/procedural_mesh.hpp"

using namespace skinview;

namespace {

skinview::testing::StaticStill goldenOptions() {
  skinview::testing::StaticStill options;
  options.size = {320, 240};
  return options;
}

size_t distinctColours(const image::Rgba8Image& img) {
  std::vector<uint32_t> seen;
  for (size_t i = 0; i < img.pixelCount(); ++i) {
    uint32_t c = 0;
    std::memcpy(&c, img.pixels.data() + i * 4, 4);
    seen.push_back(c);
  }
  std::sort(seen.begin(), seen.end());
  return static_cast<size_t>(std::unique(seen.begin(), seen.end()) - seen.begin());
}

}  // namespace

// Golden: the static arm, lit, auto-framed, 320x240 (label "golden").
TEST(FirstRenderer, MatchesTheGoldenImage) {
  SKINVIEW_REQUIRE_GPU(ctx);
  auto picture = skinview::testing::renderStaticMesh(ctx->device, scene::makeStaticArmMesh(), goldenOptions());
  ASSERT_TRUE(picture) << picture.error();
  ASSERT_EQ(picture->width, 320u);
  ASSERT_EQ(picture->height, 240u);
  EXPECT_GT(distinctColours(*picture), 200u) << "a lit mesh has shading, not a flat fill";

  skinview::testing::expectMatchesGolden(*picture, ctx->device, "first_renderer");
}

TEST(FirstRenderer, TheSameRenderTwiceGivesIdenticalBytes) {
  SKINVIEW_REQUIRE_GPU(ctx);
  scene::Mesh mesh = scene::makeStaticArmMesh();
  auto first = skinview::testing::renderStaticMesh(ctx->device, mesh, goldenOptions());
  auto second = skinview::testing::renderStaticMesh(ctx->device, mesh, goldenOptions());
  ASSERT_TRUE(first && second);
  EXPECT_TRUE(first->pixels == second->pixels);
  EXPECT_TRUE(image::compareImages(*first, *second).exact);
}

TEST(FirstRenderer, TheMeshIsInFrameAndTheBackgroundShowsAroundIt) {
  SKINVIEW_REQUIRE_GPU(ctx);
  skinview::testing::StaticStill options = goldenOptions();
  options.background = {0.0f, 0.0f, 1.0f, 1.0f};
  auto picture = skinview::testing::renderStaticMesh(ctx->device, scene::makeStaticArmMesh(), options);
  ASSERT_TRUE(picture) << picture.error();
  // The border rows and columns are all background: automatic framing keeps the mesh inside.
  auto isBackground = [&](uint32_t x, uint32_t y) {
    const uint8_t* p = picture->at(x, y);
    return p[0] == 0 && p[1] == 0 && p[2] == 255;
  };
  for (uint32_t x = 0; x < picture->width; ++x) {
    EXPECT_TRUE(isBackground(x, 0) && isBackground(x, picture->height - 1)) << "column " << x;
  }
  for (uint32_t y = 0; y < picture->height; ++y) {
    EXPECT_TRUE(isBackground(0, y) && isBackground(picture->width - 1, y)) << "row " << y;
  }
  size_t covered = 0;
  for (uint32_t y = 0; y < picture->height; ++y) {
    for (uint32_t x = 0; x < picture->width; ++x) covered += isBackground(x, y) ? 0u : 1u;
  }
  // The arm covers a real part of the image (not a speck, not everything).
  EXPECT_GT(covered, picture->pixelCount() / 20);
  EXPECT_LT(covered, picture->pixelCount() / 2);
}
