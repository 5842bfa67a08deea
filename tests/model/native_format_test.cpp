// The native format: exact round trips (a small model, the arm), the
// committed asset, what the saver refuses, and the loader dispatch.
#include <algorithm>
#include <array>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

#include "engine/model/model_loader.hpp"
#include "engine/model/native_format.hpp"
#include "engine/scene/arm.hpp"
#include "tests/model/model_compare.hpp"
#include "tests/model/test_models.hpp"
#include "tests/model/test_output_dir.hpp"

namespace skinview::model {
namespace {

using skinview::testing::compareModels;
using skinview::testing::freshModelTestDir;
using skinview::testing::makeSmallModel;

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "expected \"" << (needle) << "\" in:\n" << (haystack)

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(NativeFormat, SmallModelRoundTripsExactly) {
  const scene::SkinnedModel model = makeSmallModel();
  Result<std::string> text = formatNativeModel(model);
  ASSERT_TRUE(text) << text.error();
  Result<scene::SkinnedModel> back = parseNativeModel(*text, "small.skv.json");
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(compareModels(model, *back), "");
  // Formatting the loaded model gives the same bytes.
  Result<std::string> again = formatNativeModel(*back);
  ASSERT_TRUE(again) << again.error();
  EXPECT_EQ(*text, *again);
}

// More than four influences: the file lists them, and loading gives the
// mesh as many slots as its longest list.
TEST(NativeFormat, SixInfluencesRoundTripExactly) {
  scene::SkinnedModel model = makeSmallModel();
  model.mesh.setInfluenceSlots(6);
  const std::array<uint16_t, 6> joints{2, 1, 0, 2, 1, 0};
  const std::array<float, 6> weights{0.3f, 0.2f, 0.2f, 0.1f, 0.1f, 0.1f};
  std::copy(joints.begin(), joints.end(), model.mesh.jointsOf(3).begin());
  std::copy(weights.begin(), weights.end(), model.mesh.weightsOf(3).begin());
  Result<std::string> text = formatNativeModel(model);
  ASSERT_TRUE(text) << text.error();
  EXPECT_NE(text->find("\"joints\": [2, 1, 0, 2, 1, 0]"), std::string::npos) << *text;
  Result<scene::SkinnedModel> back = parseNativeModel(*text, "six.skv.json");
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(back->mesh.influences, 6u);
  EXPECT_EQ(compareModels(model, *back), "");
}

TEST(NativeFormat, SaveAndLoadThroughAFile) {
  const std::string dir = freshModelTestDir("native-save-load");
  const std::string path = dir + "/small.skv.json";
  const scene::SkinnedModel model = makeSmallModel();
  ASSERT_TRUE(saveNativeModel(model, path));
  Result<scene::SkinnedModel> back = loadNativeModel(path);
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(compareModels(model, *back), "");
  Result<scene::SkinnedModel> dispatched = loadModel(path);
  ASSERT_TRUE(dispatched) << dispatched.error();
  EXPECT_EQ(compareModels(model, *dispatched), "");
}

TEST(NativeFormat, TextHasTheHeaderOffsetsAndXyzwRotations) {
  Result<std::string> text = formatNativeModel(makeSmallModel());
  ASSERT_TRUE(text) << text.error();
  EXPECT_CONTAINS(*text, "\"format\": \"skinview-model\"");
  EXPECT_CONTAINS(*text, "\"version\": 1");
  // mid sits at the root's length plus (0.1, 0, 0): the offset is stored.
  EXPECT_CONTAINS(*text, "{\"name\": \"mid\", \"parent\": 0, \"length\": 0.75, \"offset\": [0.1, 0, 0]");
  EXPECT_CONTAINS(*text, "{\"name\": \"tip\", \"parent\": 1, \"length\": 0.5, \"offset\": [0, 0, 0]");
  EXPECT_CONTAINS(*text, "\"rotation\": [0, 0, 0, 1]");  // identity as x, y, z, w
  EXPECT_CONTAINS(*text, "[0, -0.0, 0.33333334]");       // negative zero kept
  EXPECT_CONTAINS(*text, "\"interpolation\": \"step\"");
  EXPECT_CONTAINS(*text, "\"joints\": [2, 1], \"weights\": [1, 0]");  // the zero-weight joint kept
}

TEST(NativeFormat, TranslationIsStoredWhenAnOffsetWouldNotReproduceIt) {
  scene::SkinnedModel model = makeSmallModel();
  // 1e-8 - 0.75 rounds, so 0.75 + offset would not give 1e-8 back.
  model.skeleton.bones[2].bind.translation = glm::vec3(0.0f, 1e-8f, 0.0f);
  Result<std::string> text = formatNativeModel(model);
  ASSERT_TRUE(text) << text.error();
  EXPECT_CONTAINS(*text, "\"translation\": [0, 1e-08, 0]");
  Result<scene::SkinnedModel> back = parseNativeModel(*text, "t.skv.json");
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(compareModels(model, *back), "");
}

TEST(NativeFormat, ExtremeFloatsRoundTrip) {
  scene::SkinnedModel model = makeSmallModel();
  model.mesh.vertices[0].position = glm::vec3(FLT_MAX, -FLT_MAX, FLT_MIN);
  model.mesh.vertices[1].position = glm::vec3(1.4e-45f, -1.17549421e-38f, 16777217.0f);
  model.mesh.vertices[2].texcoord = glm::vec2(0.1f, 1.0f / 3.0f);
  Result<std::string> text = formatNativeModel(model);
  ASSERT_TRUE(text) << text.error();
  Result<scene::SkinnedModel> back = parseNativeModel(*text, "x.skv.json");
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(compareModels(model, *back), "");
}

TEST(NativeFormat, HandWrittenMinimalFileLoads) {
  // Optional fields left out: name, animations, interpolation (linear).
  const std::string text = R"({
    "format": "skinview-model", "version": 1,
    "bones": [{"name": "a", "parent": -1, "length": 2, "offset": [0, 0, 0], "rotation": [0, 0, 0, 1]},
              {"name": "b", "parent": 0, "length": 1, "offset": [0.5, 0, 0], "rotation": [0, 0, 0, 1]}],
    "vertices": [{"position": [0, 0, 0], "normal": [0, 0, 1], "texcoord": [0, 0], "joints": [0], "weights": [1]},
                 {"position": [1, 0, 0], "normal": [0, 0, 1], "texcoord": [1, 0], "joints": [0, 1], "weights": [0.5, 0.5]},
                 {"position": [0, 3, 0], "normal": [0, 0, 1], "texcoord": [0, 1], "joints": [1], "weights": [1]}],
    "triangles": [[0, 1, 2]]
  })";
  Result<scene::SkinnedModel> model = parseNativeModel(text, "min.skv.json");
  ASSERT_TRUE(model) << model.error();
  EXPECT_EQ(model->name, "");
  ASSERT_EQ(model->skeleton.bones.size(), 2u);
  // b sits at a's length along +y plus its offset.
  EXPECT_EQ(model->skeleton.bones[1].bind.translation, anim::nativeChildTranslation(2.0f, glm::vec3(0.5f, 0.0f, 0.0f)));
  EXPECT_TRUE(std::ranges::equal(model->mesh.jointsOf(1), std::array<uint16_t, 4>{0, 1, 0, 0}));
  EXPECT_TRUE(std::ranges::equal(model->mesh.weightsOf(1), std::array<float, 4>{0.5f, 0.5f, 0.0f, 0.0f}));
  EXPECT_EQ(model->mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_TRUE(model->animations.empty());
}

TEST(NativeFormat, TheDocumentedExampleLoads) {
  const std::string doc = slurp(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "docs/native-format.md");
  const size_t begin = doc.find("```json\n");
  ASSERT_NE(begin, std::string::npos) << "docs/native-format.md has no json example";
  const size_t end = doc.find("```", begin + 8);
  ASSERT_NE(end, std::string::npos);
  Result<scene::SkinnedModel> model = parseNativeModel(doc.substr(begin + 8, end - begin - 8), "native-format.md");
  ASSERT_TRUE(model) << model.error();
  EXPECT_EQ(model->skeleton.bones.size(), 2u);
  EXPECT_EQ(model->mesh.vertices.size(), 3u);
  ASSERT_EQ(model->animations.size(), 1u);
  EXPECT_EQ(model->animations[0].tracks[0].rotation.keyCount(), 3u);
}

TEST(NativeFormatSave, RefusesWhatTheFormatCannotHold) {
  struct Case {
    const char* name;
    void (*change)(scene::SkinnedModel&);
    const char* message;
  };
  const Case cases[] = {
      {"scale", [](scene::SkinnedModel& m) { m.skeleton.bones[1].bind.scale = glm::vec3(2.0f); }, "bind scale"},
      {"inverse bind", [](scene::SkinnedModel& m) { m.skeleton.inverseBind.assign(3, glm::mat4(1.0f)); },
       "inverse bind"},
      {"scale keys",
       [](scene::SkinnedModel& m) {
         m.animations[0].tracks[0].scale.times = {0.0f};
         m.animations[0].tracks[0].scale.values = {glm::vec3(1.0f)};
       },
       "scale keys"},
      {"cubic",
       [](scene::SkinnedModel& m) {
         auto& r = m.animations[1].tracks[0].rotation;
         r.interpolation = anim::Interpolation::CubicSpline;
         r.values.resize(r.times.size() * 3, glm::quat(1.0f, 0.0f, 0.0f, 0.0f));
       },
       "cubic-spline"},
      {"times", [](scene::SkinnedModel& m) { m.animations[0].tracks[0].translation.times[1] = 1.5f; },
       "different times"},
      {"nan", [](scene::SkinnedModel& m) { m.mesh.vertices[3].texcoord.x = std::nanf(""); }, "vertex 3 has a non-finite texture coordinate"},
      {"utf8", [](scene::SkinnedModel& m) { m.name = "bad \xff name"; }, "not valid UTF-8"},
      {"palette", [](scene::SkinnedModel& m) { m.palette.assign(3, {}); }, "imported joint palette"},
      {"materials", [](scene::SkinnedModel& m) { m.materials.materials.push_back({}); }, "has materials"},
      {"colour", [](scene::SkinnedModel& m) { m.mesh.vertices[2].color = glm::vec4(0.5f); }, "vertex 2 has a colour"},
  };
  for (const Case& c : cases) {
    scene::SkinnedModel model = makeSmallModel();
    c.change(model);
    Result<std::string> text = formatNativeModel(model);
    ASSERT_FALSE(text) << c.name;
    EXPECT_CONTAINS(text.error(), c.message);
  }
  const std::string dir = freshModelTestDir("native-save-errors");
  // Missing folders are made (as for every output file); a folder that is a
  // file is an error naming the path.
  ASSERT_TRUE(saveNativeModel(makeSmallModel(), dir + "/new/folder/x.skv.json"));
  Result<void> saved = saveNativeModel(makeSmallModel(), dir + "/new/folder/x.skv.json/y.skv.json");
  ASSERT_FALSE(saved);
  EXPECT_CONTAINS(saved.error(), dir + "/new/folder/x.skv.json/y.skv.json");
}

TEST(ModelLoader, DispatchesByExtensionAndNamesTheSupportedOnes) {
  Result<scene::SkinnedModel> r = loadModel("models/thing.fbx");
  ASSERT_FALSE(r);
  EXPECT_CONTAINS(r.error(), "models/thing.fbx");
  EXPECT_CONTAINS(r.error(), "supported: .skv.json");
  const std::string dir = freshModelTestDir("loader-dispatch");
  ASSERT_TRUE(saveNativeModel(makeSmallModel(), dir + "/UPPER.SKV.JSON"));
  Result<scene::SkinnedModel> upper = loadModel(dir + "/UPPER.SKV.JSON");
  EXPECT_TRUE(upper) << upper.error();
}

// The arm needs makeArmModel and the runtime (engine/scene).
TEST(NativeFormatArm, ArmRoundTripsExactly) {
  const scene::SkinnedModel arm = scene::makeArmModel();
  Result<std::string> text = formatNativeModel(arm);
  ASSERT_TRUE(text) << text.error();
  Result<scene::SkinnedModel> back = parseNativeModel(*text, "arm.skv.json");
  ASSERT_TRUE(back) << back.error();
  EXPECT_EQ(compareModels(arm, *back), "");
}

TEST(NativeFormatArm, CommittedAssetIsAFreshExportAndLoadsAsTheArm) {
  const std::filesystem::path asset = std::filesystem::path(SKINVIEW_SOURCE_DIR) / "assets/arm.skv.json";
  ASSERT_TRUE(std::filesystem::exists(asset)) << asset << " is missing: run scripts/export-arm";
  const scene::SkinnedModel arm = scene::makeArmModel();
  Result<std::string> fresh = formatNativeModel(arm);
  ASSERT_TRUE(fresh) << fresh.error();
  EXPECT_TRUE(slurp(asset) == *fresh) << asset << " differs from a fresh export: run scripts/export-arm";
  Result<scene::SkinnedModel> loaded = loadModel(asset);
  ASSERT_TRUE(loaded) << loaded.error();
  EXPECT_EQ(compareModels(arm, *loaded), "");
}

}  // namespace
}  // namespace skinview::model
