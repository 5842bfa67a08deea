// skinview info, pose and export-native, run as a user would: what they print
// and write, compared with the engine's own results, and bad input.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/model/native_format.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/model/model_compare.hpp"
#include "tests/model/obj_test_parser.hpp"
#include "tests/model/test_models.hpp"
#include "tests/app/cli_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::skinviewPath;
namespace scene = skinview::scene;

namespace {

ProcessResult runSkinview(std::vector<std::string> args) {
  args.insert(args.begin(), skinviewPath());
  return runProcess(args);
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string saveSmallModel(const std::string& dir) {
  const std::string path = dir + "/small.skv.json";
  auto saved = skinview::model::saveNativeModel(skinview::testing::makeSmallModel(), path);
  EXPECT_TRUE(saved) << saved.error();
  return path;
}

// The OBJ at `path` against poseReference(model, animation, time): one vertex
// per model vertex in order, within 1e-6; texcoords and faces as the model's.
void expectObjIsPose(const std::string& path, const scene::SkinnedModel& model, std::optional<size_t> animation,
                     float time) {
  auto runtime = scene::buildSkinnedRuntime(model);
  ASSERT_TRUE(runtime) << runtime.error();
  auto posed = scene::poseReference(*runtime, animation, time);
  ASSERT_TRUE(posed) << posed.error();
  const skinview::testing::ParsedObj obj = skinview::testing::parseObj(slurp(path));
  ASSERT_EQ(obj.error, "");
  ASSERT_EQ(obj.positions.size(), posed->positions.size());
  ASSERT_EQ(obj.normals.size(), posed->normals.size());
  ASSERT_EQ(obj.texcoords.size(), model.mesh.vertices.size());
  size_t bad = 0;
  for (size_t i = 0; i < obj.positions.size(); ++i) {
    const float dp = glm::length(obj.positions[i] - posed->positions[i]);
    const float dn = glm::length(obj.normals[i] - posed->normals[i]);
    if (!(dp <= 1e-6f && dn <= 1e-6f) && bad++ < 5) ADD_FAILURE() << "vertex " << i << ": off by " << dp << ", " << dn;
    EXPECT_TRUE(skinview::testing::sameVec<2>(obj.texcoords[i], model.mesh.vertices[i].texcoord)) << i;
  }
  EXPECT_EQ(bad, 0u);
  ASSERT_EQ(obj.faces.size() * 3, model.mesh.indices.size());
  for (size_t f = 0; f < obj.faces.size(); ++f) {
    for (size_t c = 0; c < 3; ++c) {
      const auto k = static_cast<int64_t>(model.mesh.indices[f * 3 + c]) + 1;
      ASSERT_TRUE(obj.faces[f][c].v == k && obj.faces[f][c].vt == k && obj.faces[f][c].vn == k) << "face " << f;
    }
  }
}

}  // namespace

TEST(InfoCli, DescribesTheBuiltInArm) {
  const scene::SkinnedModel arm = scene::makeArmModel();
  ProcessResult r = runSkinview({"info"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  EXPECT_CONTAINS(r.out, "(built in)");
  EXPECT_CONTAINS(r.out, "bones: " + std::to_string(arm.skeleton.bones.size()) + "\n");
  for (const auto& bone : arm.skeleton.bones) EXPECT_CONTAINS(r.out, " " + bone.name + " (bone ");
  EXPECT_CONTAINS(r.out, "vertices: " + std::to_string(arm.mesh.vertices.size()) + "\n");
  EXPECT_CONTAINS(r.out, "triangles: " + std::to_string(arm.mesh.indices.size() / 3) + "\n");
  EXPECT_CONTAINS(r.out, "influences per vertex: 1: ");
  EXPECT_CONTAINS(r.out, "animations: " + std::to_string(arm.animations.size()) + "\n");
  for (const auto& a : arm.animations) EXPECT_CONTAINS(r.out, " " + a.name + ": duration ");
}

TEST(InfoCli, DescribesAModelFileTreeHistogramAndKeys) {
  const std::string path = saveSmallModel(freshOutputDir("info-file"));
  ProcessResult r = runSkinview({"info", path});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, "model: three-bone \"chain\" (" + path + ")\n");
  EXPECT_CONTAINS(r.out,
                  "bones: 3\n  root (bone 0, length 1)\n    mid (bone 1, length 0.75)\n"
                  "      tip (bone 2, length 0.5)\n");
  EXPECT_CONTAINS(r.out, "vertices: 6\ntriangles: 4\n");
  EXPECT_CONTAINS(r.out, "influences per vertex: 1: 2, 2: 2, 3: 1, 4: 1\n");
  EXPECT_CONTAINS(r.out, "animations: 2\n");
  EXPECT_CONTAINS(r.out, "  0 bend: duration 2 s, 2 tracks, 8 keys (rotation 3, translation 5)\n");
  // Duration 0 in the file means the last key time.
  EXPECT_CONTAINS(r.out, "  1 wave: duration 1.5 s, 1 tracks, 3 keys (rotation 3, translation 0)\n");
}

TEST(PoseCli, ArmAtATimeEqualsPoseReference) {
  const std::string out = freshOutputDir("pose-arm") + "/sub/arm.obj";
  ProcessResult r = runSkinview({"pose", "--time", "1.3", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_EQ(r.err, "");
  const scene::SkinnedModel arm = scene::makeArmModel();
  EXPECT_CONTAINS(r.out, "wrote " + out + ": " + std::to_string(arm.mesh.vertices.size()) + " vertices");
  expectObjIsPose(out, arm, 0, 1.3f);
}

TEST(PoseCli, AnimationByNameOrIndexAndTheBindPose) {
  const std::string dir = freshOutputDir("pose-small");
  const std::string model = saveSmallModel(dir);
  const scene::SkinnedModel small = skinview::testing::makeSmallModel();
  ProcessResult byName = runSkinview({"pose", model, "--anim", "wave", "--time", "0.7", "--out", dir + "/a.obj"});
  ASSERT_EQ(byName.exitCode, 0) << byName.err;
  EXPECT_CONTAINS(byName.out, "animation 1 'wave' at 0.7 s");
  expectObjIsPose(dir + "/a.obj", small, 1, 0.7f);
  ProcessResult byIndex = runSkinview({"pose", model, "--anim", "0", "--time", "0.25", "--out", dir + "/b.obj"});
  ASSERT_EQ(byIndex.exitCode, 0) << byIndex.err;
  expectObjIsPose(dir + "/b.obj", small, 0, 0.25f);
  ProcessResult bind = runSkinview({"pose", model, "--bind-pose", "--out", dir + "/c.obj"});
  ASSERT_EQ(bind.exitCode, 0) << bind.err;
  EXPECT_CONTAINS(bind.out, "the bind pose");
  expectObjIsPose(dir + "/c.obj", small, std::nullopt, 0.0f);
}

TEST(PoseCli, TimePastTheEndIsClampedWithAWarning) {
  const std::string dir = freshOutputDir("pose-clamp");
  const std::string model = saveSmallModel(dir);
  ProcessResult r = runSkinview({"pose", model, "--anim", "bend", "--time", "100", "--out", dir + "/end.obj"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.err, "warning: --time 100 is past the end of 'bend' (2 s)");
  expectObjIsPose(dir + "/end.obj", skinview::testing::makeSmallModel(), 0, 2.0f);
}

TEST(ExportNativeCli, WritesTheArmAsTheCommittedAsset) {
  const std::string out = freshOutputDir("export-native") + "/arm.skv.json";
  ProcessResult r = runSkinview({"export-native", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, "wrote " + out);
  auto loaded = skinview::model::loadNativeModel(out);
  ASSERT_TRUE(loaded) << loaded.error();
  EXPECT_EQ(skinview::testing::compareModels(scene::makeArmModel(), *loaded), "");
  EXPECT_TRUE(slurp(out) == slurp(std::string(SKINVIEW_SOURCE_DIR) + "/assets/arm.skv.json"))
      << "assets/arm.skv.json is stale: run scripts/export-arm";
}

TEST(ModelCli, HelpListsTheModelCommandsAndOptions) {
  ProcessResult r = runSkinview({"--help"});
  ASSERT_EQ(r.exitCode, 0);
  for (const char* word : {"info", "pose", "export-native"}) EXPECT_CONTAINS(r.out, word);
  ProcessResult pose = runSkinview({"pose", "--help"});
  ASSERT_EQ(pose.exitCode, 0);
  for (const char* word : {"--anim", "--time", "--bind-pose", "--out", ".skv.json"}) EXPECT_CONTAINS(pose.out, word);
  // The unknown-command message lists the registered commands.
  ProcessResult unknown = runSkinview({"posse"});
  EXPECT_EQ(unknown.exitCode, 2);
  EXPECT_CONTAINS(unknown.err, "unknown command 'posse' (commands: compare, devices, diff, export-native, info, pose, render, shader, view;");
}

TEST(ModelCliBadFiles, BrokenModelFileAndUnwritableOutput) {
  const std::string dir = freshOutputDir("model-bad-files");
  const std::string broken = dir + "/broken.skv.json";
  std::string text = slurp(saveSmallModel(dir));
  text.replace(text.find("\"parent\": 1"), 11, "\"parent\": 9");
  std::ofstream(broken, std::ios::binary) << text;
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"info", broken},
        std::vector<std::string>{"pose", broken, "--bind-pose", "--out", dir + "/x"},
        std::vector<std::string>{"export-native", broken, "--out", dir + "/y"}}) {
    ProcessResult r = runSkinview(args);
    EXPECT_EQ(r.exitCode, 1) << args[0] << r.err;
    EXPECT_CONTAINS(r.err, broken + ": bones[2].parent: 9 is out of range (-1 to 2)");
  }
  const std::string file = dir + "/plain-file";
  std::ofstream(file) << "not a folder";
  ProcessResult r = runSkinview({"pose", "--bind-pose", "--out", file + "/x.obj"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_CONTAINS(r.err, "cannot create folder");
  // A model without animations needs --bind-pose.
  scene::SkinnedModel still = skinview::testing::makeSmallModel();
  still.animations.clear();
  ASSERT_TRUE(skinview::model::saveNativeModel(still, dir + "/still.skv.json"));
  ProcessResult none = runSkinview({"pose", dir + "/still.skv.json", "--time", "0", "--out", dir + "/s.obj"});
  EXPECT_EQ(none.exitCode, 2);
  EXPECT_CONTAINS(none.err, "has no animations; use --bind-pose");
  EXPECT_FALSE(std::filesystem::exists(dir + "/s.obj"));
}

struct BadModelInvocation {
  std::string name;
  std::vector<std::string> args;
  int exitCode;
  std::string message;
};

void PrintTo(const BadModelInvocation& c, std::ostream* os) { *os << c.name; }

class ModelCliBadInput : public ::testing::TestWithParam<BadModelInvocation> {};

// None of these gets as far as writing (the output name is never created).
TEST_P(ModelCliBadInput, ClearMessageAndNonZeroExit) {
  const BadModelInvocation& c = GetParam();
  ProcessResult r = runSkinview(c.args);
  EXPECT_EQ(r.exitCode, c.exitCode) << r.out << r.err;
  EXPECT_CONTAINS(r.err, c.message);
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists("never-written.obj"));
}

INSTANTIATE_TEST_SUITE_P(
    Cases, ModelCliBadInput,
    ::testing::Values(
        BadModelInvocation{
            "NegativeTime", {"pose", "--time", "-1", "--out", "never-written.obj"}, 2, "--time -1 is negative"},
        BadModelInvocation{
            "NanTime", {"pose", "--time", "nan", "--out", "never-written.obj"}, 2, "--time nan is not finite"},
        BadModelInvocation{
            "InfiniteTime", {"pose", "--time", "inf", "--out", "never-written.obj"}, 2, "--time inf is not finite"},
        BadModelInvocation{
            "HugeTime", {"pose", "--time", "1e999", "--out", "never-written.obj"}, 2, "--time 1e999 is out of range"},
        BadModelInvocation{"TimeNotANumber",
                           {"pose", "--time", "soon", "--out", "never-written.obj"},
                           2,
                           "--time 'soon' is not a number of seconds"},
        BadModelInvocation{"UnknownAnimation",
                           {"pose", "--anim", "wave", "--time", "1", "--out", "never-written.obj"},
                           2,
                           "--anim 'wave': no such animation (available: 0 'bicep_flex')"},
        BadModelInvocation{"AnimationIndexOutOfRange",
                           {"pose", "--anim", "1", "--time", "1", "--out", "never-written.obj"},
                           2,
                           "no such animation"},
        BadModelInvocation{"NoTime", {"pose", "--out", "never-written.obj"}, 2, "give --time SECONDS"},
        BadModelInvocation{
            "BindPoseAndTime", {"pose", "--bind-pose", "--time", "1", "--out", "never-written.obj"}, 2, "excludes"},
        BadModelInvocation{"PoseWithoutOut", {"pose", "--time", "1"}, 2, "--out is required"},
        BadModelInvocation{"ExportWithoutOut", {"export-native"}, 2, "--out is required"},
        BadModelInvocation{"MissingModel",
                           {"pose", "nope.skv.json", "--time", "1", "--out", "never-written.obj"},
                           1,
                           "nope.skv.json: file not found"},
        BadModelInvocation{"UnknownModelType",
                           {"pose", "arm.fbx", "--time", "1", "--out", "never-written.obj"},
                           1,
                           "arm.fbx: unknown model file type (supported: .skv.json, .gltf, .glb, .x)"},
        BadModelInvocation{"InfoMissingModel", {"info", "nope.skv.json"}, 1, "nope.skv.json: file not found"},
        BadModelInvocation{"InfoTwoModels", {"info", "a.skv.json", "b.skv.json"}, 2, "b.skv.json"}),
    [](const ::testing::TestParamInfo<BadModelInvocation>& p) { return p.param.name; });
