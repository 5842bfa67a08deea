// Golden images of the shared glTF models (../shared/models), CPU-skinned by
// the reference skinner and drawn with their materials, each at three times
// of its first animation, framed on the whole animation. The CC BY 4.0
// credit for CesiumMan and RiggedSimple sits beside the baselines, in
// tests/golden/README.md.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <string>

#include "engine/model/gltf_loader.hpp"
#include "engine/render/offscreen_render.hpp"
#include "tests/support/static_mesh_still.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/model/gltf_ribbon_model.hpp"
#include "tests/render/expect_golden.hpp"
#include "tests/support/golden.hpp"
#include "tests/support/gpu_test_context.hpp"

using namespace skinview;

namespace {

struct GoldenCase {
  const char* file;    // under ../shared/models
  const char* golden;  // tests/golden/<golden>.png
  float time;          // seconds into animation 0
};

// Times chosen inside each animation: CesiumMan walks for 2 s, RiggedSimple
// bends for about 2.08 s, SimpleSkin's keys run to 5.5 s.
const GoldenCase kCases[] = {
    {"CesiumMan/CesiumMan.gltf", "cesium_man_t0", 0.0f},
    {"CesiumMan/CesiumMan.gltf", "cesium_man_t0.6", 0.6f},
    {"CesiumMan/CesiumMan.gltf", "cesium_man_t1.3", 1.3f},
    {"RiggedSimple/RiggedSimple.gltf", "rigged_simple_t0", 0.0f},
    {"RiggedSimple/RiggedSimple.gltf", "rigged_simple_t0.5", 0.5f},
    {"RiggedSimple/RiggedSimple.gltf", "rigged_simple_t1", 1.0f},
    {"SimpleSkin/SimpleSkin.gltf", "simple_skin_t0", 0.0f},
    {"SimpleSkin/SimpleSkin.gltf", "simple_skin_t1.5", 1.5f},
    {"SimpleSkin/SimpleSkin.gltf", "simple_skin_t3.5", 3.5f},
};

// Poses `runtime` with the reference skinner at `time` of animation 0 and
// renders it framed on that animation from (azimuth, elevation) at 240x180,
// checked against golden `golden`.
void expectPoseMatchesGolden(const gpu::Device& device, const scene::SkinnedRuntime& runtime, float time,
                             float azimuth, float elevation, const char* golden) {
  Result<scene::PosedMesh> posed = scene::poseReference(runtime, size_t{0}, time);
  ASSERT_TRUE(posed) << posed.error();
  Result<scene::Bounds> bounds = scene::animationBounds(runtime, size_t{0});
  ASSERT_TRUE(bounds) << bounds.error();
  skinview::testing::StaticStill options;
  options.size = {240, 180};
  options.azimuthDegrees = azimuth;
  options.elevationDegrees = elevation;
  options.framing = *bounds;
  auto picture = skinview::testing::renderStaticMesh(device, scene::toStaticMesh(runtime, *posed), options);
  ASSERT_TRUE(picture) << picture.error();
  skinview::testing::expectMatchesGolden(*picture, device, golden);
}

class GltfGolden : public ::testing::TestWithParam<GoldenCase> {};

TEST_P(GltfGolden, MatchesTheGoldenImage) {
  const GoldenCase& c = GetParam();
  SKINVIEW_REQUIRE_GPU(ctx);
  const std::filesystem::path file = std::filesystem::path(SKINVIEW_SOURCE_DIR) / "../shared/models" / c.file;
  Result<scene::SkinnedModel> model = model::loadGltfModel(file);
  ASSERT_TRUE(model) << model.error();
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  ASSERT_TRUE(runtime) << runtime.error();
  expectPoseMatchesGolden(ctx->device, *runtime, c.time, 30.0f, 15.0f, c.golden);
}

INSTANTIATE_TEST_SUITE_P(SharedModels, GltfGolden, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<GoldenCase>& p) {
                           return skinview::testing::goldenTestName(p.param.golden);
                         });

// A skinned and morphed model (tests/model/gltf_ribbon_model.hpp: the ribbon
// with its bulge and flare targets), written by the test: the CPU reference,
// morph then skin, at the start, the middle and the end of its animation.
struct MorphGoldenCase {
  const char* golden;
  float time;
};

class MorphSkinGolden : public ::testing::TestWithParam<MorphGoldenCase> {};

TEST_P(MorphSkinGolden, MatchesTheGoldenImage) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const auto ribbon = skinview::testing::gltf::makeRibbonGltf(4, 33, 25.0f, true);
  // One file per case: ctest runs the cases as parallel processes.
  const std::filesystem::path file =
      std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / (std::string(GetParam().golden) + ".gltf");
  std::filesystem::create_directories(file.parent_path());
  skinview::testing::gltf::writeText(file, skinview::testing::gltf::gltfText(ribbon.doc, ribbon.bin));
  Result<scene::SkinnedModel> model = model::loadGltfModel(file);
  ASSERT_TRUE(model) << model.error();
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  ASSERT_TRUE(runtime) << runtime.error();
  ASSERT_TRUE(runtime->morphed());
  expectPoseMatchesGolden(ctx->device, *runtime, GetParam().time, 35.0f, 20.0f, GetParam().golden);
}

INSTANTIATE_TEST_SUITE_P(Ribbon, MorphSkinGolden,
                         ::testing::Values(MorphGoldenCase{"morph_ribbon_t0", 0.0f},
                                           MorphGoldenCase{"morph_ribbon_t0.5", 0.5f},
                                           MorphGoldenCase{"morph_ribbon_t1", 1.0f}),
                         [](const ::testing::TestParamInfo<MorphGoldenCase>& p) {
                           return skinview::testing::goldenTestName(p.param.golden);
                         });

}  // namespace

// The test character (tests/data/character: skinned, morphed, alpha-masked
// hair cards) in each of its forms, plain and compressed, against one
// golden: meshopt and draco must draw what the plain file draws. Seen from
// behind and above so that the masked hair shows, at a time when the head
// is morphed.
class CharacterGolden : public ::testing::TestWithParam<const char*> {};

TEST_P(CharacterGolden, EveryFormMatchesThePlainCharactersGolden) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const std::filesystem::path file = std::filesystem::path(SKINVIEW_SOURCE_DIR) / "tests/data/character" / GetParam();
  Result<scene::SkinnedModel> model = model::loadGltfModel(file);
  ASSERT_TRUE(model) << model.error();
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  ASSERT_TRUE(runtime) << runtime.error();
  ASSERT_TRUE(runtime->morphed());
  expectPoseMatchesGolden(ctx->device, *runtime, 0.35f, 160.0f, 25.0f, "character_t0.35");
}

INSTANTIATE_TEST_SUITE_P(Forms, CharacterGolden,
                         ::testing::Values("character.glb", "character-gltfpack.glb", "character-meshopt.gltf",
                                           "character-draco.glb"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           std::string name = p.param;
                           for (char& c : name) {
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           }
                           return name;
                         });
