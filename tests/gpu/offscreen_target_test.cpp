#include <gtest/gtest.h>

#include "engine/gpu/offscreen_target.hpp"
#include "engine/render/offscreen_render.hpp"
#include "tests/support/gpu_test_context.hpp"
#include "tests/support/procedural_mesh.hpp"

using namespace skinview;

namespace {
VkPhysicalDeviceLimits limits(uint32_t side) {
  VkPhysicalDeviceLimits l{};
  l.maxFramebufferWidth = l.maxFramebufferHeight = l.maxImageDimension2D = side;
  return l;
}
}  // namespace

TEST(OffscreenExtent, AcceptsOneByOneUpToTheDocumentedMaximum) {
  EXPECT_TRUE(gpu::validateOffscreenExtent({1, 1}, limits(16384)));
  EXPECT_TRUE(gpu::validateOffscreenExtent({gpu::kMaxOffscreenDimension, 1}, limits(16384)));
  EXPECT_TRUE(gpu::validateOffscreenExtent({1, gpu::kMaxOffscreenDimension}, limits(16384)));
}

TEST(OffscreenExtent, RejectsZeroAndOversizeNamingSizeAndLimit) {
  for (VkExtent2D bad : {VkExtent2D{0, 0}, VkExtent2D{0, 10}, VkExtent2D{10, 0}, VkExtent2D{8193, 10},
                         VkExtent2D{100000, 100000}}) {
    auto r = gpu::validateOffscreenExtent(bad, limits(16384));
    ASSERT_FALSE(r);
    EXPECT_NE(r.error().find(std::to_string(bad.width) + "x" + std::to_string(bad.height)), std::string::npos)
        << r.error();
    EXPECT_NE(r.error().find("8192x8192"), std::string::npos) << r.error();
  }
}

TEST(OffscreenExtent, TheDeviceLimitWinsWhenSmaller) {
  auto r = gpu::validateOffscreenExtent({5000, 10}, limits(4096));
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("4096x4096"), std::string::npos) << r.error();
}

TEST(OffscreenTarget, RefusesAnInvalidSizeOnTheRealDevice) {
  SKINVIEW_REQUIRE_GPU(ctx);
  EXPECT_FALSE(gpu::createOffscreenTarget(ctx->device, {0, 0}));
  EXPECT_FALSE(gpu::createOffscreenTarget(ctx->device, {9000, 9000}));
}

TEST(OffscreenTarget, ClearColourReadsBackExactlyAtSeveralSizes) {
  SKINVIEW_REQUIRE_GPU(ctx);
  scene::Mesh empty = scene::makeStaticArmMesh();
  for (VkExtent2D size : {VkExtent2D{1, 1}, VkExtent2D{7, 3}, VkExtent2D{257, 129}}) {
    auto renderer = render::OffscreenRenderer::create(ctx->device, size);
    ASSERT_TRUE(renderer) << renderer.error();
    // Camera far behind: only the clear colour (UNORM: 0.2 -> 51, 0.4 -> 102) is seen.
    render::MeshRenderer mesh = render::MeshRenderer::create(ctx->device, renderer->target().renderPass(), empty);
    view::OrbitCamera camera;
    camera.target = glm::vec3(0.0f, 0.0f, 1000.0f);
    camera.distance = 1.0f;
    camera.azimuthDegrees = 0.0f;
    camera.elevationDegrees = 0.0f;
    mesh.setUniforms(render::litFrameUniforms(camera, 1.0f));
    image::Rgba8Image pixels = renderer->render(mesh, {0.2f, 0.4f, 1.0f, 1.0f});
    ASSERT_EQ(pixels.width, size.width);
    ASSERT_EQ(pixels.height, size.height);
    for (uint32_t y = 0; y < size.height; ++y) {
      for (uint32_t x = 0; x < size.width; ++x) {
        const uint8_t* p = pixels.at(x, y);
        ASSERT_EQ(p[0], 51);
        ASSERT_EQ(p[1], 102);
        ASSERT_EQ(p[2], 255);
        ASSERT_EQ(p[3], 255);
      }
    }
  }
}
