// `skinview render` as a user drives it: a small golden image (160x120) for
// every look and camera option, sequences and shards writing exactly the
// frames asked for, the progress report, clamped times, and a clear message
// with exit status 2 for every bad option.
#include <algorithm>
#include <filesystem>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/image/png_io.hpp"
#include "tests/app/cli_checks.hpp"
#include "tests/app/png_checks.hpp"
#include "tests/support/golden.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::expectFileMatchesGolden;
using skinview::testing::freshOutputDir;
using skinview::testing::samePicture;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::runSkinview;
using skinview::testing::sharedModel;
using skinview::testing::skinviewPath;
namespace fs = std::filesystem;

namespace {


std::set<std::string> filesIn(const std::string& dir) {
  std::set<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) names.insert(entry.path().filename().string());
  return names;
}


struct OptionCase {
  const char* name;  // the golden: tests/golden/render_<name>.png
  std::vector<std::string> args;
};
void PrintTo(const OptionCase& c, std::ostream* os) { *os << c.name; }

const std::string kCesiumMan = sharedModel("CesiumMan/CesiumMan.gltf");
const std::string kInterpolation = sharedModel("InterpolationTest/InterpolationTest.gltf");

std::vector<OptionCase> optionCases() {
  return {
      {"default", {}},
      {"background", {"--background", "#203048"}},
      {"msaa4", {"--msaa", "4"}},
      {"skeleton", {"--skeleton"}},
      {"wireframe", {"--wireframe"}},
      {"grid", {"--grid"}},
      {"weights_forearm", {"--weights", "forearm"}},
      {"weights_forearm_t0.3", {"--weights", "forearm", "--time", "0.3"}},
      {"weights_index0", {"--weights", "0"}},
      {"bind_pose", {"--bind-pose"}},
      {"time0.4", {"--time", "0.4"}},
      {"camera_angles", {"--camera", "-60,35"}},
      {"camera_distance", {"--camera", "30,10,6"}},
      {"fov25", {"--fov", "25"}},
      {"view_front", {"--view", "front"}},
      {"view_side", {"--view", "side"}},
      {"view_top", {"--view", "top"}},
      {"view_three_quarter", {"--view", "three-quarter"}},
      {"everything", {"--skeleton", "--wireframe", "--grid", "--msaa", "4", "--weights", "hand"}},
      {"gpu", {"--skinning", "gpu"}},
      {"gpu_wireframe_skeleton", {"--skinning", "gpu", "--wireframe", "--skeleton", "--grid"}},
      {"gpu_weights", {"--skinning", "gpu", "--weights", "forearm"}},
      {"gpu_dx8_msaa4", {"--shader", std::string(SKINVIEW_SOURCE_DIR) + "/shaders/skin/skin4_dx8.vsh", "--msaa", "4"}},
      {"cesium_man_front_skeleton_grid", {kCesiumMan, "--view", "front", "--skeleton", "--grid", "--time", "0.5"}},
      {"cesium_man_weights", {kCesiumMan, "--weights", "node 13", "--time", "1"}},
      {"anim_by_name", {kInterpolation, "--anim", "Linear Rotation", "--time", "0.8", "--view", "front"}},
      {"anim_by_index", {kInterpolation, "--anim", "7", "--time", "0.9", "--view", "front", "--grid"}},
  };
}

class RenderOptionGolden : public ::testing::TestWithParam<OptionCase> {};

TEST_P(RenderOptionGolden, MatchesItsGolden) {
  const OptionCase& c = GetParam();
  const std::string out = freshOutputDir(std::string("option-") + c.name) + "/out.png";
  std::vector<std::string> args = {"render", "--size", "160x120", "--out", out};
  args.insert(args.end(), c.args.begin(), c.args.end());
  ProcessResult r = runSkinview(args);
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "wrote " + out);
  expectFileMatchesGolden(out, std::string("render_") + c.name);
}

INSTANTIATE_TEST_SUITE_P(Options, RenderOptionGolden, ::testing::ValuesIn(optionCases()),
                         [](const ::testing::TestParamInfo<OptionCase>& p) {
                           std::string n = p.param.name;
                           std::replace(n.begin(), n.end(), '.', '_');
                           return n;
                         });

// Options change the picture: a look option that silently did nothing would
// still match a golden made while it did nothing, so each differs from the
// default render.
TEST(RenderOptions, EachLookOptionChangesThePicture) {
  const std::string dir = freshOutputDir("option-differs");
  auto render = [&](const std::string& name, std::vector<std::string> extra) {
    std::vector<std::string> args = {"render", "--size", "160x120", "--out", dir + "/" + name + ".png"};
    args.insert(args.end(), extra.begin(), extra.end());
    ProcessResult r = runSkinview(args);
    EXPECT_EQ(r.exitCode, 0) << r.err;
    return skinview::image::readPng(dir + "/" + name + ".png").value().image;
  };
  const auto plain = render("plain", {});
  for (const auto& [name, extra] : std::vector<std::pair<std::string, std::vector<std::string>>>{
           {"skeleton", {"--skeleton"}}, {"wireframe", {"--wireframe"}}, {"grid", {"--grid"}},
           {"weights", {"--weights", "forearm"}}, {"msaa", {"--msaa", "4"}}, {"fov", {"--fov", "30"}}}) {
    EXPECT_FALSE(render(name, extra) == plain) << name << " did not change the picture";
  }
}

TEST(RenderOptions, AnimationByNameAndByIndexAreTheSame) {
  const std::string dir = freshOutputDir("anim-name-index");
  ProcessResult byName = runSkinview({"render", kInterpolation, "--size", "64x48", "--anim", "Linear Rotation",
                                      "--time", "0.8", "--out", dir + "/name.png"});
  ProcessResult byIndex = runSkinview({"render", kInterpolation, "--size", "64x48", "--anim", "5", "--time", "0.8",
                                       "--out", dir + "/index.png"});
  ASSERT_EQ(byName.exitCode, 0) << byName.err;
  ASSERT_EQ(byIndex.exitCode, 0) << byIndex.err;
  EXPECT_TRUE(samePicture(dir + "/name.png", dir + "/index.png"));
  ProcessResult other = runSkinview({"render", kInterpolation, "--size", "64x48", "--anim", "Step Rotation", "--time",
                                     "0.8", "--out", dir + "/other.png"});
  ASSERT_EQ(other.exitCode, 0) << other.err;
  EXPECT_FALSE(samePicture(dir + "/name.png", dir + "/other.png"));
}

TEST(RenderSequence, WritesExactlyTheFramesAsked) {
  const std::string dir = freshOutputDir("sequence-frames");
  ProcessResult r = runSkinview({"render", "--size", "32x24", "--frames", "3:9", "--fps", "10", "--out",
                                 dir + "/sub/arm_{frame}.png"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  std::set<std::string> expected;
  for (int n = 3; n <= 9; ++n) expected.insert("arm_000" + std::to_string(n) + ".png");
  EXPECT_EQ(filesIn(dir + "/sub"), expected);
  EXPECT_CONTAINS(r.out, "wrote frames 3..9");
  EXPECT_CONTAINS(r.out, "rendered 7 frames in");
  // Not a terminal: one line per frame.
  EXPECT_CONTAINS(r.out, "frame 3 (t=0.300 s) -> " + dir + "/sub/arm_0003.png");

  const std::string loop = freshOutputDir("sequence-duration");
  r = runSkinview({"render", "--size", "32x24", "--duration", "0.5", "--fps", "10", "--out", loop + "/f{frame:2}.png"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(filesIn(loop), (std::set<std::string>{"f00.png", "f01.png", "f02.png", "f03.png", "f04.png"}));

  // {frame} alone: the whole animation at --fps, ends included (4 s at 4 fps: 0..16).
  const std::string whole = freshOutputDir("sequence-whole");
  r = runSkinview({"render", "--size", "32x24", "--fps", "4", "--out", whole + "/{frame}.png"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(filesIn(whole).size(), 17u);
  EXPECT_TRUE(filesIn(whole).count("0016.png"));
}

// Shards split one sequence: together they write every frame exactly once,
// and each frame is the same picture as in the unsharded render.
TEST(RenderShards, TogetherWriteEveryFrameOnceAndTheSamePictures) {
  const std::string all = freshOutputDir("shards-all");
  ProcessResult r = runSkinview({"render", "--size", "48x36", "--duration", "1", "--fps", "7", "--turntable", "5",
                                 "--out", all + "/{frame}.png"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::set<std::string> every = filesIn(all);
  ASSERT_EQ(every.size(), 7u);
  std::multiset<std::string> together;
  for (int k = 1; k <= 3; ++k) {
    const std::string dir = freshOutputDir("shards-" + std::to_string(k));
    r = runSkinview({"render", "--size", "48x36", "--duration", "1", "--fps", "7", "--turntable", "5", "--shard",
                     std::to_string(k) + "/3", "--out", dir + "/{frame}.png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    for (const std::string& name : filesIn(dir)) {
      together.insert(name);
      EXPECT_TRUE(samePicture(dir + "/" + name, all + "/" + name)) << "shard " << k;
    }
  }
  EXPECT_EQ(together, std::multiset<std::string>(every.begin(), every.end()));
  // More shards than frames: the extra ones are empty, not an error.
  const std::string empty = freshOutputDir("shards-empty");
  r = runSkinview({"render", "--size", "32x24", "--frames", "0:1", "--shard", "5/6", "--out", empty + "/{frame}.png"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, "nothing to render");
  EXPECT_TRUE(filesIn(empty).empty());
}

// --shard auto as each scheduler runs it, by its environment variables
// alone (one shared command line): a Slurm array of 4, a Kubernetes Indexed
// Job of 3 and GNU parallel's 2 each write every frame of the 24-frame
// sequence exactly once. Without any of them it is a command-line error.
TEST(RenderShards, AutoTakesTheIndexFromTheScheduler) {
  // What the tests' own environment might hold is cleared (empty is unset).
  const std::map<std::string, std::string> none = {
      {"SLURM_ARRAY_TASK_ID", ""}, {"SLURM_ARRAY_TASK_MIN", ""}, {"SLURM_ARRAY_TASK_MAX", ""},
      {"SLURM_ARRAY_TASK_COUNT", ""}, {"SLURM_ARRAY_TASK_STEP", ""}, {"JOB_COMPLETION_INDEX", ""}, {"PARALLEL_SEQ", ""}};
  struct Scheduler {
    const char* name;
    int tasks;
    std::vector<std::string> extra;  // after the shared arguments
    std::function<std::map<std::string, std::string>(int)> environment;  // of task i, from 0
  };
  const std::vector<Scheduler> schedulers = {
      {"slurm", 4, {}, [&](int i) {
         auto e = none;
         e["SLURM_ARRAY_TASK_ID"] = std::to_string(i);
         e["SLURM_ARRAY_TASK_MIN"] = "0";
         e["SLURM_ARRAY_TASK_MAX"] = "3";
         return e;
       }},
      {"kubernetes", 3, {"--shard-count", "3"}, [&](int i) {
         auto e = none;
         e["JOB_COMPLETION_INDEX"] = std::to_string(i);
         return e;
       }},
      {"parallel", 2, {"--shard-count", "2"}, [&](int i) {
         auto e = none;
         e["PARALLEL_SEQ"] = std::to_string(i + 1);
         return e;
       }},
  };
  for (const Scheduler& s : schedulers) {
    SCOPED_TRACE(s.name);
    const std::string dir = freshOutputDir(std::string("shards-auto-") + s.name);
    for (int i = 0; i < s.tasks; ++i) {
      std::vector<std::string> args = {skinviewPath(), "render", "--size", "32x24", "--frames", "0:23", "--shard",
                                       "auto", "--out", dir + "/{frame}.png"};
      args.insert(args.end(), s.extra.begin(), s.extra.end());
      const ProcessResult r = runProcess(args, s.environment(i));
      ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    const std::set<std::string> frames = filesIn(dir);
    EXPECT_EQ(frames.size(), 24u);
    EXPECT_TRUE(frames.count("0000.png") && frames.count("0023.png"));
  }
  const ProcessResult bare = runProcess(
      {skinviewPath(), "render", "--frames", "0:3", "--shard", "auto", "--out", freshOutputDir("shards-auto-none") + "/{frame}.png"},
      none);
  EXPECT_EQ(bare.exitCode, 2);
  EXPECT_CONTAINS(bare.err, "--shard auto: none of SLURM_ARRAY_TASK_ID");
  EXPECT_TRUE(filesIn(freshOutputDir("shards-auto-none")).empty());
  const ProcessResult stray = runSkinview({"render", "--shard-count", "3", "--out", freshOutputDir("shards-count") + "/x.png"});
  EXPECT_EQ(stray.exitCode, 2);
  EXPECT_CONTAINS(stray.err, "--shard-count goes with --shard auto");
}

TEST(RenderTurntable, OrbitsOnceOverNFramesAndMatchesItsGolden) {
  const std::string dir = freshOutputDir("turntable");
  ProcessResult r = runSkinview({"render", "--size", "160x120", "--turntable", "8", "--out", dir + "/t{frame}.png"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_EQ(filesIn(dir).size(), 8u);
  expectFileMatchesGolden(dir + "/t0003.png", "render_turntable8_frame3");
  // Frame 0 and frame 4 (half a turn) differ.
  EXPECT_FALSE(samePicture(dir + "/t0000.png", dir + "/t0004.png"));
  // With a range the orbit repeats every N frames: frame 4 of a turn of 4 is frame 0's view.
  const std::string loop = freshOutputDir("turntable-loop");
  r = runSkinview({"render", "--size", "64x48", "--bind-pose", "--turntable", "4", "--frames", "0:4", "--out",
                   loop + "/{frame}.png"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_TRUE(samePicture(loop + "/0000.png", loop + "/0004.png"));
  EXPECT_FALSE(samePicture(loop + "/0000.png", loop + "/0002.png"));
}

TEST(RenderContactSheet, LaysOutTheAnimationWithTimeLabels) {
  const std::string out = freshOutputDir("contact-sheet") + "/sheet.png";
  ProcessResult r = runSkinview({"render", "--size", "160x120", "--contact-sheet", "3x2", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "3x2 cells of 160x120");
  skinview::Result<skinview::image::PngFile> png = skinview::image::readPng(out);
  ASSERT_TRUE(png);
  EXPECT_GT(png->image.width, 3u * 160);
  EXPECT_GT(png->image.height, 2u * 120);
  expectFileMatchesGolden(out, "render_contact_sheet_3x2");
}

TEST(RenderTime, PastTheEndWarnsAndShowsTheLastPose) {
  const std::string dir = freshOutputDir("time-clamp");
  ProcessResult late = runSkinview({"render", "--size", "64x48", "--time", "50", "--out", dir + "/late.png"});
  ASSERT_EQ(late.exitCode, 0) << late.err;
  EXPECT_CONTAINS(late.err, "warning");
  EXPECT_CONTAINS(late.err, "past the end of 'bicep_flex'");
  ProcessResult end = runSkinview({"render", "--size", "64x48", "--time", "4", "--out", dir + "/end.png"});
  ASSERT_EQ(end.exitCode, 0) << end.err;
  EXPECT_EQ(end.err.find("warning"), std::string::npos) << end.err;
  EXPECT_TRUE(samePicture(dir + "/late.png", dir + "/end.png"));
}

TEST(RenderProgress, DrawsABarWhenAskedAndPrintsTheSummary) {
  const std::string dir = freshOutputDir("progress-bar");
  ProcessResult r = runSkinview({"render", "--size", "32x24", "--frames", "0:4", "--out", dir + "/{frame}.png"},
                                {{"SKINVIEW_PROGRESS", "bar"}});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.err, "5/5");
  EXPECT_CONTAINS(r.err, "frames/s");
  EXPECT_EQ(r.out.find("frame 0 (t="), std::string::npos) << r.out;
  EXPECT_CONTAINS(r.out, "rendered 5 frames in");
}

struct BadOption {
  const char* name;
  std::vector<std::string> args;
  const char* message;
};
void PrintTo(const BadOption& c, std::ostream* os) { *os << c.name; }

class RenderBadOption : public ::testing::TestWithParam<BadOption> {};

TEST_P(RenderBadOption, ClearMessageAndExitStatus2) {
  const BadOption& c = GetParam();
  const std::string dir = freshOutputDir(std::string("bad-") + c.name);
  std::vector<std::string> args = {"render"};
  if (std::find(c.args.begin(), c.args.end(), "--size") == c.args.end()) {
    args.push_back("--size");
    args.push_back("32x24");
  }
  for (const std::string& a : c.args) {
    // Output names go into the case's folder, where "nothing written" is checked.
    args.push_back(a.find("{frame") != std::string::npos && a.find('/') == std::string::npos ? dir + "/" + a : a);
  }
  if (std::find(c.args.begin(), c.args.end(), "--out") == c.args.end()) {
    args.push_back("--out");
    args.push_back(dir + "/out.png");
  }
  ProcessResult r = runSkinview(args);
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_CONTAINS(r.err, c.message);
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos);
  EXPECT_TRUE(filesIn(dir).empty()) << "nothing is written on a bad option";
}

INSTANTIATE_TEST_SUITE_P(
    Cases, RenderBadOption,
    ::testing::Values(
        BadOption{"FramesReversed", {"--frames", "9:3", "--out", "x{frame}.png"}, "--frames"},
        BadOption{"FramesNotARange", {"--frames", "abc"}, "--frames"},
        BadOption{"FpsZero", {"--frames", "0:3", "--fps", "0", "--out", "x{frame}.png"}, "--fps"},
        BadOption{"DurationNegative", {"--duration", "-1"}, "--duration"},
        BadOption{"TimeAndFrames", {"--time", "1", "--frames", "0:3"}, "--time"},
        BadOption{"FramesAndDuration", {"--frames", "0:3", "--duration", "1"}, "--duration"},
        BadOption{"SequenceWithoutFramePlaceholder", {"--frames", "0:3"}, "{frame}"},
        BadOption{"BadFramePlaceholder", {"--frames", "0:3", "--out", "x{frame:x}.png"}, "{frame"},
        BadOption{"ShardZero", {"--frames", "0:3", "--shard", "0/3", "--out", "x{frame}.png"}, "--shard"},
        BadOption{"ShardBeyondCount", {"--frames", "0:3", "--shard", "4/3", "--out", "x{frame}.png"}, "--shard"},
        BadOption{"ShardOfContactSheet", {"--contact-sheet", "2x2", "--shard", "1/2"}, "--shard"},
        BadOption{"ContactSheetZero", {"--contact-sheet", "0x2"}, "--contact-sheet"},
        BadOption{"ContactSheetHuge", {"--contact-sheet", "65x2"}, "--contact-sheet"},
        BadOption{"ContactSheetWithFramePlaceholder", {"--contact-sheet", "2x2", "--out", "s{frame}.png"}, "{frame}"},
        BadOption{"MsaaNotAPowerOfTwo", {"--msaa", "3"}, "--msaa 3"},
        BadOption{"MsaaUnsupported", {"--msaa", "64"}, "it supports 1"},
        BadOption{"CameraTooManyNumbers", {"--camera", "1,2,3,4"}, "--camera"},
        BadOption{"CameraElevation", {"--camera", "0,95"}, "--camera"},
        BadOption{"CameraDistanceZero", {"--camera", "0,10,0"}, "--camera"},
        BadOption{"CameraNotNumbers", {"--camera", "left"}, "--camera"},
        BadOption{"ViewUnknown", {"--view", "sideways"}, "presets: front"},
        BadOption{"FovZero", {"--fov", "0"}, "--fov"},
        BadOption{"FovHuge", {"--fov", "179"}, "--fov"},
        BadOption{"TurntableZero", {"--turntable", "0"}, "--turntable"},
        BadOption{"WeightsUnknownBone", {"--weights", "elbow"}, "no bone named 'elbow'"},
        BadOption{"WeightsBoneOutOfRange", {"--weights", "99"}, "bone 99 does not exist"},
        BadOption{"AnimUnknown", {"--anim", "dance"}, "bicep_flex"},
        BadOption{"TimeNegative", {"--time", "-1"}, "--time -1 is negative"},
        BadOption{"WeightsEmpty", {"--weights", ""}, "--weights is empty"},
        BadOption{"AnimEmpty", {"--anim", ""}, "--anim is empty"},
        BadOption{"TimeNotFinite", {"--time", "inf"}, "--time"},
        BadOption{"FpsTiny", {"--frames", "0:1", "--fps", "1e-40", "--out", "x{frame}.png"}, "--fps"},
        BadOption{"ContactSheetTooLarge", {"--contact-sheet", "64x64", "--size", "4096x4096"}, "would be"},
        BadOption{"CpuSkinningWithShader", {"--skinning", "cpu", "--shader", "shaders/skin/skin2_dx9.vsh"}, "--skinning cpu"},
        BadOption{"BindPoseWithAnim", {"--bind-pose", "--anim", "0"}, "--anim"}),
    [](const ::testing::TestParamInfo<BadOption>& p) { return p.param.name; });

}  // namespace

// Output files get the permissions open(2) would give (0666 masked by the
// umask), not mkstemp's private 0600, and are still written atomically (no
// temporary left beside them): a PNG, a sequence's frames, an OBJ from pose,
// a SPIR-V module from shader, under two umasks.
TEST(OutputFiles, HaveOrdinaryPermissionsUnderTheUmask) {
  const std::string dir = freshOutputDir("output-permissions");
  for (const char* mask : {"002", "027"}) {
    SCOPED_TRACE(mask);
    const std::string sub = dir + "/" + mask;
    const auto run = [&](std::vector<std::string> args) {
      args.insert(args.begin(), {"/bin/sh", "-c", std::string("umask ") + mask + " && exec \"$0\" \"$@\"", skinviewPath()});
      return runProcess(args);
    };
    ASSERT_EQ(run({"render", "--size", "32x24", "--out", sub + "/still.png"}).exitCode, 0);
    ASSERT_EQ(run({"render", "--size", "32x24", "--frames", "0:1", "--out", sub + "/seq/{frame}.png"}).exitCode, 0);
    ASSERT_EQ(run({"pose", "--bind-pose", "--out", sub + "/arm.obj"}).exitCode, 0);
    ASSERT_EQ(run({"shader", "spirv", SKINVIEW_SOURCE_DIR "/shaders/skin/skin4_dx9.vsh", "-o", sub + "/s.spv"}).exitCode, 0);
    const auto expected = static_cast<std::filesystem::perms>(0666 & ~std::stoi(mask, nullptr, 8));
    size_t files = 0;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(sub)) {
      if (!entry.is_regular_file()) continue;
      ++files;
      EXPECT_EQ(entry.status().permissions() & std::filesystem::perms::all, expected) << entry.path();
      EXPECT_EQ(entry.path().filename().string().find(".tmp-"), std::string::npos) << "a temporary was left: " << entry.path();
    }
    EXPECT_EQ(files, 5u);
  }
}
