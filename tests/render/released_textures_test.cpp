// What `skinview render` frees before a frame is read relies on: a scene
// renderer reads its textures' pixels in create() alone (frames drawn after
// the pixels are released are the same bytes, and a renderer made from the
// released library refuses it with the texture's name, on both skinning
// paths), and a frame drawn without its readback and copied by
// copyToReadback after the scene is gone is the frame renderInto reads. The
// offscreen target's two ways of reading (in place, by a copy) give the same
// bytes.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "engine/render/offscreen_render.hpp"
#include "engine/render/vs_skin_scene.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/view/camera.hpp"
#include "tests/render/test_models.hpp"
#include "tests/support/gpu_test_context.hpp"

using namespace skinview;

namespace {

// CesiumMan's runtime (it has a texture), shared as `skinview render` holds
// it; null after a failure.
std::shared_ptr<scene::SkinnedRuntime> cesiumMan() {
  return skinview::testing::sharedRuntime(skinview::testing::loadTestModel("CesiumMan/CesiumMan.gltf"));
}

// A scene description for `target`, framed on the runtime's animation 0,
// and the camera that looks at it.
struct FramedScene {
  render::SceneRendererDesc desc;
  view::OrbitCamera camera;
  float aspect = 1.0f;
};

FramedScene framedScene(const render::OffscreenRenderer& target, const scene::SkinnedRuntime& runtime) {
  FramedScene f;
  Result<scene::Bounds> bounds = scene::framingBounds(runtime, size_t{0});
  EXPECT_TRUE(bounds) << bounds.error();
  if (bounds) f.desc.bounds = *bounds;
  f.desc.pass = target.target().passInfo();
  const VkExtent2D size = target.target().extent();
  f.aspect = static_cast<float>(size.width) / static_cast<float>(size.height);
  f.camera = view::frameBounds(f.desc.bounds, f.aspect, 30.0f, 15.0f, view::kDefaultFovYDegrees);
  return f;
}

class ReleasedTextures : public ::testing::TestWithParam<render::SkinningPath> {};

TEST_P(ReleasedTextures, FramesStayTheSameAndANewRendererRefusesThem) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const std::shared_ptr<scene::SkinnedRuntime> runtime = cesiumMan();
  ASSERT_TRUE(runtime);
  ASSERT_FALSE(runtime->materials->textures.empty());
  Result<render::OffscreenRenderer> target = render::OffscreenRenderer::create(ctx->device, {160, 120});
  ASSERT_TRUE(target) << target.error();
  FramedScene framed = framedScene(*target, *runtime);
  render::SceneRendererDesc& desc = framed.desc;
  desc.skinning = GetParam();
  if (GetParam() == render::SkinningPath::Gpu) {
    Result<vsskin::SkinningShader> shader =
        vsskin::loadSkinningShader(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "shaders/skin/skin4_dx9.vsh");
    ASSERT_TRUE(shader) << shader.error();
    desc.shader = *shader;
  }
  Result<render::SceneRenderer> scene = render::SceneRenderer::create(ctx->device, runtime, desc);
  ASSERT_TRUE(scene) << scene.error();

  const auto frame = [&] {
    EXPECT_TRUE(scene->prepareFrame(size_t{0}, 0.5f, framed.camera, framed.aspect));
    return target->render([&](VkCommandBuffer cmd, VkExtent2D extent) { scene->record(cmd, extent); },
                          desc.look.background);
  };
  const image::Rgba8Image before = frame();
  runtime->materials = scene::withoutTexturePixels(*runtime->materials);
  EXPECT_TRUE(runtime->materials->textures[0].rgba.empty());
  const image::Rgba8Image after = frame();
  EXPECT_TRUE(before == after) << "a frame changed once the texture pixels were released";

  Result<render::SceneRenderer> again = render::SceneRenderer::create(ctx->device, runtime, desc);
  ASSERT_FALSE(again);
  EXPECT_NE(again.error().find("texture '" + runtime->materials->textures[0].name + "' holds 0 bytes"),
            std::string::npos)
      << again.error();
}

constexpr gpu::OffscreenReadback kReadbacks[] = {gpu::OffscreenReadback::Automatic, gpu::OffscreenReadback::Copy};

const char* readbackName(gpu::OffscreenReadback readback) {
  return readback == gpu::OffscreenReadback::Copy ? "copied" : "automatic";
}

TEST(OffscreenReadback, LavapipeReadsInPlaceAndACopyIsMadeOnRequest) {
  SKINVIEW_REQUIRE_GPU(ctx);
  ASSERT_EQ(ctx->device.info().type, VK_PHYSICAL_DEVICE_TYPE_CPU) << "the tests run on lavapipe";
  for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
    Result<gpu::OffscreenTarget> automatic = gpu::createOffscreenTarget(ctx->device, {33, 7}, samples);
    ASSERT_TRUE(automatic) << automatic.error();
    EXPECT_TRUE(automatic->readsInPlace()) << samples << " samples";
    Result<gpu::OffscreenTarget> copied =
        gpu::createOffscreenTarget(ctx->device, {33, 7}, samples, gpu::OffscreenReadback::Copy);
    ASSERT_TRUE(copied) << copied.error();
    EXPECT_FALSE(copied->readsInPlace()) << samples << " samples";
  }
}

// The same frame read in place and through a readback buffer: the same
// bytes, at odd sizes (rows that may be padded in the linear image) and at
// the default video size, with and without MSAA.
TEST(OffscreenReadback, InPlaceAndCopiedPixelsAreTheSameBytes) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const std::shared_ptr<const scene::SkinnedRuntime> runtime = cesiumMan();
  ASSERT_TRUE(runtime);
  for (VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_1_BIT, VK_SAMPLE_COUNT_4_BIT}) {
    for (VkExtent2D size : {VkExtent2D{1, 1}, VkExtent2D{3, 5}, VkExtent2D{161, 97}, VkExtent2D{1280, 720}}) {
      image::Rgba8Image pictures[2];
      for (size_t k = 0; k < 2; ++k) {
        Result<render::OffscreenRenderer> target =
            render::OffscreenRenderer::create(ctx->device, size, samples, kReadbacks[k]);
        ASSERT_TRUE(target) << target.error();
        const FramedScene framed = framedScene(*target, *runtime);
        Result<render::SceneRenderer> scene = render::SceneRenderer::create(ctx->device, runtime, framed.desc);
        ASSERT_TRUE(scene) << scene.error();
        ASSERT_TRUE(scene->prepareFrame(size_t{0}, 0.5f, framed.camera, framed.aspect));
        target->renderInto([&](VkCommandBuffer cmd, VkExtent2D extent) { scene->record(cmd, extent); },
                           framed.desc.look.background, pictures[k]);
      }
      ASSERT_EQ(pictures[0].width, size.width);
      ASSERT_EQ(pictures[0].height, size.height);
      EXPECT_TRUE(pictures[0] == pictures[1]) << size.width << "x" << size.height << ", " << samples << " samples";
    }
  }
}

// With two slots, a frame's pixels stay as they were while the next frame
// draws into the other colour image (what `skinview render` reads while it
// draws the next frame of a sequence), read in place and through a copy.
TEST(OffscreenReadback, TwoSlotsKeepAFramesPixelsWhileTheNextOneDraws) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const std::shared_ptr<const scene::SkinnedRuntime> runtime = cesiumMan();
  ASSERT_TRUE(runtime);
  for (gpu::OffscreenReadback readback : kReadbacks) {
    // The reference: each pose alone, one slot.
    image::Rgba8Image alone[3];
    {
      Result<render::OffscreenRenderer> one =
          render::OffscreenRenderer::create(ctx->device, {160, 120}, VK_SAMPLE_COUNT_1_BIT, readback, 1);
      ASSERT_TRUE(one) << one.error();
      const FramedScene framed = framedScene(*one, *runtime);
      Result<render::SceneRenderer> scene = render::SceneRenderer::create(ctx->device, runtime, framed.desc);
      ASSERT_TRUE(scene) << scene.error();
      for (size_t k = 0; k < 3; ++k) {
        ASSERT_TRUE(scene->prepareFrame(size_t{0}, 0.5f * static_cast<float>(k), framed.camera, framed.aspect));
        one->renderInto([&](VkCommandBuffer cmd, VkExtent2D extent) { scene->record(cmd, extent); },
                        framed.desc.look.background, alone[k]);
      }
      ASSERT_FALSE(alone[0] == alone[1]);
    }
    Result<render::OffscreenRenderer> two =
        render::OffscreenRenderer::create(ctx->device, {160, 120}, VK_SAMPLE_COUNT_1_BIT, readback, 2);
    ASSERT_TRUE(two) << two.error();
    EXPECT_EQ(two->target().slots(), 2u);
    const FramedScene framed = framedScene(*two, *runtime);
    Result<render::SceneRenderer> scene = render::SceneRenderer::create(ctx->device, runtime, framed.desc);
    ASSERT_TRUE(scene) << scene.error();
    const render::DrawRecorder record = [&](VkCommandBuffer cmd, VkExtent2D extent) { scene->record(cmd, extent); };
    ASSERT_TRUE(scene->prepareFrame(size_t{0}, 0.0f, framed.camera, framed.aspect));
    two->submit(record, framed.desc.look.background);
    for (size_t k = 0; k < 3; ++k) {
      two->wait();
      const image::Rgba8View finished = two->pixels();
      if (k + 1 < 3) {
        ASSERT_TRUE(scene->prepareFrame(size_t{0}, 0.5f * static_cast<float>(k + 1), framed.camera, framed.aspect));
        two->submit(record, framed.desc.look.background);
      }
      // Read while frame k + 1 draws: still frame k.
      image::Rgba8Image read(160, 120);
      for (uint32_t y = 0; y < 120; ++y) std::memcpy(read.at(0, y), finished.row(y), 160 * 4);
      EXPECT_TRUE(read == alone[k]) << "frame " << k << ", " << readbackName(readback);
    }
  }
}

TEST(OffscreenReadback, ACopyOfItsOwnAfterTheSceneIsGoneGivesTheSamePixels) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const std::shared_ptr<const scene::SkinnedRuntime> runtime = cesiumMan();
  ASSERT_TRUE(runtime);
  for (size_t run = 0; run < 4; ++run) {
    const gpu::OffscreenReadback readback = kReadbacks[run / 2];
    const VkSampleCountFlagBits samples = run % 2 == 0 ? VK_SAMPLE_COUNT_1_BIT : VK_SAMPLE_COUNT_4_BIT;
    Result<render::OffscreenRenderer> target =
        render::OffscreenRenderer::create(ctx->device, {160, 120}, samples, readback);
    ASSERT_TRUE(target) << target.error();
    const FramedScene framed = framedScene(*target, *runtime);
    const render::SceneRendererDesc& desc = framed.desc;
    const view::OrbitCamera& camera = framed.camera;
    const float aspect = framed.aspect;
    Result<render::SceneRenderer> made = render::SceneRenderer::create(ctx->device, runtime, desc);
    ASSERT_TRUE(made) << made.error();
    std::optional<render::SceneRenderer> scene(std::move(made).value());
    const render::DrawRecorder record = [&](VkCommandBuffer cmd, VkExtent2D extent) { scene->record(cmd, extent); };
    ASSERT_TRUE(scene->prepareFrame(size_t{0}, 0.5f, camera, aspect));
    image::Rgba8Image inOne;
    target->renderInto(record, desc.look.background, inOne);
    // A frame of another pose first, so that the readback buffer holds other
    // pixels than the frame compared.
    ASSERT_TRUE(scene->prepareFrame(size_t{0}, 1.5f, camera, aspect));
    image::Rgba8Image other;
    target->renderInto(record, desc.look.background, other);
    ASSERT_FALSE(other == inOne);
    ASSERT_TRUE(scene->prepareFrame(size_t{0}, 0.5f, camera, aspect));
    target->draw(record, desc.look.background, nullptr, /*readback=*/false);
    scene.reset();
    target->copyToReadback();
    image::Rgba8Image inParts;
    target->readInto(inParts);
    EXPECT_TRUE(inParts == inOne) << samples << " samples, " << readbackName(readback);
  }
}

INSTANTIATE_TEST_SUITE_P(Paths, ReleasedTextures,
                         ::testing::Values(render::SkinningPath::Cpu, render::SkinningPath::Gpu),
                         [](const ::testing::TestParamInfo<render::SkinningPath>& p) {
                           return p.param == render::SkinningPath::Cpu ? std::string("Cpu") : std::string("Gpu");
                         });

}  // namespace
