// Golden images of the GPU path: models skinned by our translated vs_1_1
// shaders (lit per vertex by them, the D3D fixed-function texture stage after)
// on lavapipe, several times each, framed on the whole animation. The CPU
// side of the same frames is checked by `skinview compare` and
// tests/gpu/vs_skin_gpu_test.cpp; these pin the picture itself.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <string>

#include "engine/model/gltf_loader.hpp"
#include "engine/render/vs_skin_scene.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/chain_rig.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/view/camera.hpp"
#include "tests/render/expect_golden.hpp"
#include "tests/render/test_models.hpp"
#include "tests/support/golden.hpp"
#include "tests/support/gpu_test_context.hpp"

using namespace skinview;

namespace {

struct GpuGoldenCase {
  const char* model;   // "arm", "chain64" or a path under ../shared/models
  const char* shader;  // under shaders/skin
  const char* golden;
  float time;
};

const GpuGoldenCase kCases[] = {
    {"arm", "skin2_dx9.vsh", "gpu_arm_t0.8", 0.8f},
    {"arm", "skin2_dx9.vsh", "gpu_arm_t2", 2.0f},
    {"chain64", "skin2_dx9.vsh", "gpu_chain64_t0.5", 0.5f},
    {"chain64", "skin2_dx9.vsh", "gpu_chain64_t1.2", 1.2f},
    {"CesiumMan/CesiumMan.gltf", "skin4_dx9.vsh", "gpu_cesium_man_t0.3", 0.3f},
    {"CesiumMan/CesiumMan.gltf", "skin4_dx9.vsh", "gpu_cesium_man_t1.1", 1.1f},
    {"RiggedSimple/RiggedSimple.gltf", "skin2_dx9.vsh", "gpu_rigged_simple_t0.4", 0.4f},
    {"RiggedSimple/RiggedSimple.gltf", "skin2_dx9.vsh", "gpu_rigged_simple_t1.5", 1.5f},
};

Result<scene::SkinnedModel> loadCase(const std::string& name) { return skinview::testing::loadTestModel(name); }

class GpuSkinGolden : public ::testing::TestWithParam<GpuGoldenCase> {};

TEST_P(GpuSkinGolden, MatchesTheGoldenImage) {
  const GpuGoldenCase& c = GetParam();
  SKINVIEW_REQUIRE_GPU(ctx);
  Result<scene::SkinnedModel> model = loadCase(c.model);
  ASSERT_TRUE(model) << model.error();
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  ASSERT_TRUE(runtime) << runtime.error();
  Result<vsskin::SkinningShader> shader =
      vsskin::loadSkinningShader(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "shaders/skin" / c.shader);
  ASSERT_TRUE(shader) << shader.error();
  // Through the product's frame path (render::renderStill: SceneRenderer on
  // the GPU path), as `skinview render --skinning gpu` draws it.
  render::StillRequest request;
  request.size = {240, 180};
  request.animation = size_t{0};
  request.seconds = c.time;
  request.azimuthDegrees = 30.0f;
  request.elevationDegrees = 15.0f;
  Result<scene::Bounds> bounds = scene::animationBounds(*runtime, size_t{0});
  ASSERT_TRUE(bounds) << bounds.error();
  request.framing = *bounds;
  request.scene.skinning = render::SkinningPath::Gpu;
  request.scene.shader = *shader;
  Result<image::Rgba8Image> rendered = render::renderStill(ctx->device, *runtime, request);
  ASSERT_TRUE(rendered) << rendered.error();
  const image::Rgba8Image& picture = *rendered;
  skinview::testing::expectMatchesGolden(picture, ctx->device, c.golden);
}

INSTANTIATE_TEST_SUITE_P(Models, GpuSkinGolden, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<GpuGoldenCase>& p) {
                           return skinview::testing::goldenTestName(p.param.golden);
                         });

}  // namespace
