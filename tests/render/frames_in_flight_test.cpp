// Two frames in flight (render::FrameCopies, SceneRendererDesc::
// framesInFlight, OffscreenRenderer with two slots): the frames a sequence
// draws while the one before is still on the device are the bytes of the
// same frames drawn one at a time, on both skinning paths, with morph
// targets, BLEND materials and every overlay; the offscreen renderer waits
// for its oldest frame when both slots are busy; counts outside 1..2 and a
// replaced vertex stream with two copies are refused.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/model/gltf_loader.hpp"
#include "engine/render/frame_copies.hpp"
#include "engine/render/offscreen_render.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/view/camera.hpp"
#include "tests/render/test_models.hpp"
#include "tests/support/gpu_test_context.hpp"

using namespace skinview;

namespace {

constexpr VkExtent2D kSize{160, 120};
constexpr size_t kFrames = 7;  // odd: the last frame goes into slot 0

// The test character (tests/data/character: morph targets, a BLEND
// material, textures, three vs_1_1 batches); null after a failure.
std::shared_ptr<const scene::SkinnedRuntime> character() {
  std::shared_ptr<const scene::SkinnedRuntime> runtime = skinview::testing::sharedRuntime(
      model::loadGltfModel(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "tests/data/character/character.glb"));
  if (runtime) {
    EXPECT_TRUE(runtime->morphed());
  }
  return runtime;
}

struct Sequence {
  std::shared_ptr<const scene::SkinnedRuntime> runtime;
  render::SceneRendererDesc desc;
  view::OrbitCamera camera;
  float aspect = 1.0f;
  float seconds(size_t frame) const { return 0.13f * static_cast<float>(frame); }
};

Sequence sequence(const gpu::Device& device, render::SkinningPath path) {
  Sequence s;
  s.runtime = character();
  if (!s.runtime) return s;
  Result<scene::Bounds> bounds = scene::framingBounds(*s.runtime, size_t{0});
  EXPECT_TRUE(bounds) << bounds.error();
  if (bounds) s.desc.bounds = *bounds;
  s.desc.skinning = path;
  if (path == render::SkinningPath::Gpu) {
    Result<vsskin::SkinningShader> shader =
        vsskin::loadSkinningShader(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "shaders/skin/skin4_dx9.vsh");
    EXPECT_TRUE(shader) << shader.error();
    if (shader) s.desc.shader = *shader;
  }
  s.desc.look.grid = true;
  s.desc.look.skeleton = true;
  s.desc.look.wireframe = device.enabledFeatures().fillModeNonSolid;
  s.aspect = static_cast<float>(kSize.width) / static_cast<float>(kSize.height);
  s.camera = view::frameBounds(s.desc.bounds, s.aspect, 30.0f, 15.0f, view::kDefaultFovYDegrees);
  return s;
}

// The pixels of a finished frame, copied out.
image::Rgba8Image copyOf(const image::Rgba8View& view) {
  image::Rgba8Image out(view.width, view.height);
  for (uint32_t y = 0; y < view.height; ++y) std::memcpy(out.at(0, y), view.row(y), size_t{view.width} * 4);
  return out;
}

// A target of `frames` slots and a scene of as many frames in flight that
// draws `s` into it; empty after a failure. Declared scene first, so that the
// target is destroyed first: it waits for its frames, which read the scene's
// buffers.
struct Drawing {
  std::optional<render::SceneRenderer> scene;
  std::optional<render::OffscreenRenderer> target;
  glm::vec4 background{};

  // Poses frame i of `s` into the scene's current copy.
  void pose(const Sequence& s, size_t i) {
    EXPECT_TRUE(scene->prepareFrame(size_t{0}, s.seconds(i), s.camera, s.aspect)) << "frame " << i;
  }
  render::DrawRecorder recorder() {
    return [this](VkCommandBuffer cmd, VkExtent2D extent) { scene->record(cmd, extent); };
  }
};

Drawing drawing(const gpu::Device& device, const Sequence& s, gpu::OffscreenReadback readback, uint32_t frames) {
  Drawing d;
  Result<render::OffscreenRenderer> target =
      render::OffscreenRenderer::create(device, kSize, VK_SAMPLE_COUNT_1_BIT, readback, frames);
  EXPECT_TRUE(target) << target.error();
  if (!target) return d;
  render::SceneRendererDesc desc = s.desc;
  desc.pass = target->target().passInfo();
  desc.framesInFlight = frames;
  Result<render::SceneRenderer> scene = render::SceneRenderer::create(device, s.runtime, desc);
  EXPECT_TRUE(scene) << scene.error();
  if (!scene) return d;
  d.target.emplace(std::move(target).value());
  d.scene.emplace(std::move(scene).value());
  d.background = desc.look.background;
  return d;
}

// Every frame drawn and waited for before the next is posed.
std::vector<image::Rgba8Image> oneAtATime(const gpu::Device& device, const Sequence& s,
                                          gpu::OffscreenReadback readback) {
  std::vector<image::Rgba8Image> frames;
  Drawing d = drawing(device, s, readback, 1);
  if (!d.scene) return frames;
  const render::DrawRecorder record = d.recorder();
  for (size_t i = 0; i < kFrames; ++i) {
    d.pose(s, i);
    frames.push_back(d.target->render(record, d.background));
  }
  return frames;
}

// As `skinview render` draws a sequence: frames 0 and 1 submitted, then for
// each frame i: wait for it, read it (frame i + 1 still drawing), pose and
// submit frame i + 2 into its buffers and slot.
std::vector<image::Rgba8Image> twoInFlight(const gpu::Device& device, const Sequence& s,
                                           gpu::OffscreenReadback readback) {
  std::vector<image::Rgba8Image> frames;
  Drawing d = drawing(device, s, readback, 2);
  if (!d.scene) return frames;
  std::optional<render::OffscreenRenderer>& target = d.target;
  const render::DrawRecorder record = d.recorder();
  const auto submit = [&](size_t i) {
    d.pose(s, i);
    target->submit(record, d.background);
  };
  submit(0);
  submit(1);
  EXPECT_EQ(target->framesOnDevice(), 2u);
  for (size_t i = 0; i < kFrames; ++i) {
    target->wait();
    if (!target->target().readsInPlace()) {
      // A copied frame is read from its readback buffer, which the frame's
      // own submission filled.
      image::Rgba8Image read;
      target->readInto(read);
      frames.push_back(std::move(read));
    } else {
      frames.push_back(copyOf(target->pixels()));
    }
    if (i + 2 < kFrames) submit(i + 2);
  }
  EXPECT_EQ(target->framesOnDevice(), 0u);
  return frames;
}

const char* pathName(render::SkinningPath path) { return path == render::SkinningPath::Gpu ? "GPU" : "CPU"; }

class FramesInFlight : public ::testing::TestWithParam<render::SkinningPath> {};

TEST_P(FramesInFlight, TwoGiveTheBytesOfFramesDrawnOneAtATime) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const Sequence s = sequence(ctx->device, GetParam());
  ASSERT_TRUE(s.runtime);
  for (gpu::OffscreenReadback readback : {gpu::OffscreenReadback::Automatic, gpu::OffscreenReadback::Copy}) {
    const std::vector<image::Rgba8Image> serial = oneAtATime(ctx->device, s, readback);
    const std::vector<image::Rgba8Image> pipelined = twoInFlight(ctx->device, s, readback);
    ASSERT_EQ(serial.size(), kFrames);
    ASSERT_EQ(pipelined.size(), kFrames);
    // The frames differ (the walk, the morph weights): a frame drawn from
    // the other copy's buffers would show.
    for (size_t i = 1; i < kFrames; ++i) EXPECT_FALSE(serial[i] == serial[i - 1]) << "frame " << i;
    for (size_t i = 0; i < kFrames; ++i) {
      EXPECT_TRUE(pipelined[i] == serial[i]) << pathName(GetParam()) << " frame " << i
                                             << (readback == gpu::OffscreenReadback::Copy ? ", copied" : ", in place");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothPaths, FramesInFlight,
                         ::testing::Values(render::SkinningPath::Cpu, render::SkinningPath::Gpu),
                         [](const auto& param) { return std::string(pathName(param.param)); });

// Three submissions without a wait: the third waits for the first (its
// slot), and the frames come out oldest first.
TEST(OffscreenFramesInFlight, ASubmissionIntoABusySlotWaitsForTheOldestFrame) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const Sequence s = sequence(ctx->device, render::SkinningPath::Cpu);
  ASSERT_TRUE(s.runtime);
  const std::vector<image::Rgba8Image> serial = oneAtATime(ctx->device, s, gpu::OffscreenReadback::Automatic);
  ASSERT_EQ(serial.size(), kFrames);

  Result<render::OffscreenRenderer> two = render::OffscreenRenderer::create(
      ctx->device, kSize, VK_SAMPLE_COUNT_1_BIT, gpu::OffscreenReadback::Automatic, 2);
  ASSERT_TRUE(two) << two.error();
  render::SceneRendererDesc desc = s.desc;
  desc.pass = two->target().passInfo();
  desc.framesInFlight = 2;
  // Two renderers of two copies each: no copy is written while a frame that
  // reads it may be on the device (frames 0 and 2 share a scene, 1 the other).
  Result<render::SceneRenderer> even = render::SceneRenderer::create(ctx->device, s.runtime, desc);
  Result<render::SceneRenderer> odd = render::SceneRenderer::create(ctx->device, s.runtime, desc);
  ASSERT_TRUE(even && odd);
  const auto submit = [&](render::SceneRenderer& scene, size_t i) {
    ASSERT_TRUE(scene.prepareFrame(size_t{0}, s.seconds(i), s.camera, s.aspect));
    two->submit([&](VkCommandBuffer cmd, VkExtent2D extent) { scene.record(cmd, extent); }, desc.look.background);
  };
  submit(*even, 0);
  submit(*odd, 1);
  submit(*even, 2);  // slot 0 again: frame 0 is waited for first
  EXPECT_EQ(two->framesOnDevice(), 2u);
  two->wait();
  EXPECT_TRUE(copyOf(two->pixels()) == serial[1]);
  EXPECT_EQ(two->framesOnDevice(), 1u);
  two->wait();
  EXPECT_TRUE(copyOf(two->pixels()) == serial[2]);
  EXPECT_EQ(two->framesOnDevice(), 0u);
  two->wait();  // nothing on the device: nothing to do
  EXPECT_TRUE(copyOf(two->pixels()) == serial[2]);
}

TEST(OffscreenFramesInFlight, CopyToReadbackWithAFrameOnTheDeviceIsRefused) {
  SKINVIEW_REQUIRE_GPU(ctx);
  Result<render::OffscreenRenderer> two = render::OffscreenRenderer::create(
      ctx->device, kSize, VK_SAMPLE_COUNT_1_BIT, gpu::OffscreenReadback::Copy, 2);
  ASSERT_TRUE(two) << two.error();
  const render::DrawRecorder nothing = [](VkCommandBuffer, VkExtent2D) {};
  two->submit(nothing, glm::vec4(0.2f, 0.3f, 0.4f, 1.0f), /*readback=*/false);
  EXPECT_THROW(two->copyToReadback(), std::logic_error);
  two->wait();
  two->copyToReadback();
  image::Rgba8Image read;
  two->readInto(read);
  ASSERT_EQ(read.width, kSize.width);
  EXPECT_EQ(read.at(5, 5)[2], 102u);  // 0.4 of 255, the clear colour as written
}

TEST(FrameCopies, CountsOutsideOneToTwoAreRefused) {
  EXPECT_THROW(render::FrameCopies::make(0, "Test"), std::invalid_argument);
  EXPECT_THROW(render::FrameCopies::make(render::kMaxFramesInFlight + 1, "Test"), std::invalid_argument);
  render::FrameCopies copies = render::FrameCopies::make(2, "Test");
  EXPECT_EQ(copies.current, 0u);
  copies.advance();
  EXPECT_EQ(copies.current, 1u);
  copies.advance();
  EXPECT_EQ(copies.current, 0u);
  render::FrameCopies one = render::FrameCopies::make(1, "Test");
  one.advance();
  EXPECT_EQ(one.current, 0u);

  SKINVIEW_REQUIRE_GPU(ctx);
  const Sequence s = sequence(ctx->device, render::SkinningPath::Cpu);
  ASSERT_TRUE(s.runtime);
  Result<render::OffscreenRenderer> target = render::OffscreenRenderer::create(ctx->device, kSize);
  ASSERT_TRUE(target) << target.error();
  render::SceneRendererDesc desc = s.desc;
  desc.pass = target->target().passInfo();
  for (uint32_t count : {0u, 3u}) {
    desc.framesInFlight = count;
    Result<render::SceneRenderer> scene = render::SceneRenderer::create(ctx->device, s.runtime, desc);
    ASSERT_FALSE(scene);
    EXPECT_EQ(scene.failure().kind, ErrorKind::InvalidArgument);
    EXPECT_NE(scene.error().find(std::to_string(count) + " frames in flight (1 to 2)"), std::string::npos)
        << scene.error();
  }
}

// compare's CPU side replaces the stream once for the frames after: with two
// copies the other would keep the old one, so it is refused.
TEST(FrameCopies, AReplacedVertexStreamNeedsOneFrameInFlight) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const Sequence s = sequence(ctx->device, render::SkinningPath::Gpu);
  ASSERT_TRUE(s.runtime);
  Result<render::OffscreenRenderer> target = render::OffscreenRenderer::create(ctx->device, kSize);
  ASSERT_TRUE(target) << target.error();
  render::SceneRendererDesc desc = s.desc;
  desc.pass = target->target().passInfo();
  desc.framesInFlight = 2;
  Result<render::SceneRenderer> scene = render::SceneRenderer::create(ctx->device, s.runtime, desc);
  ASSERT_TRUE(scene) << scene.error();
  Result<vsskin::PreparedMesh> prepared = vsskin::prepareMesh(*desc.shader, *s.runtime);
  ASSERT_TRUE(prepared) << prepared.error();
  Result<void> replaced = scene->setVertexStream(prepared->stream.bytes);
  ASSERT_FALSE(replaced);
  EXPECT_EQ(replaced.failure().kind, ErrorKind::InvalidArgument);
  EXPECT_NE(replaced.error().find("2 frames in flight"), std::string::npos) << replaced.error();
}

}  // namespace
