// `skinview view` under an Xvfb server the test starts itself, driven by
// --script as a user's keys and mouse would drive it: screenshots equal
// `skinview render` at the same state, the toggles and camera controls
// change the picture as their goldens say, resizing and model drops work
// with the validation layer silent, and the failures (no display, a bad
// script, a bad drop) are reported clearly.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/image/image_compare.hpp"
#include "engine/image/png_io.hpp"
#include "tests/app/cli_checks.hpp"
#include "tests/app/png_checks.hpp"
#include "tests/app/xvfb_display.hpp"
#include "tests/model/gltf_ribbon_model.hpp"
#include "tests/support/golden.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::expectFileMatchesGolden;
using skinview::testing::freshOutputDir;
using skinview::testing::samePicture;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::sharedModel;
using skinview::testing::skinviewPath;
using skinview::testing::XvfbDisplay;
namespace fs = std::filesystem;

namespace {

// One server for the whole suite: starting Xvfb costs a second.
class ViewerCli : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { display_ = new XvfbDisplay(); }
  static void TearDownTestSuite() {
    delete display_;
    display_ = nullptr;
  }

  // skinview --validation view ... --script DIR/script.txt, on the server.
  ProcessResult view(const std::string& dir, const std::string& script, std::vector<std::string> extra = {}) {
    EXPECT_TRUE(display_->running());
    std::ofstream(dir + "/script.txt") << script;
    std::vector<std::string> args = {skinviewPath(), "--validation", "view", "--script", dir + "/script.txt"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runProcess(args, {{"DISPLAY", display_->display()}});
  }

  static XvfbDisplay* display_;
};
XvfbDisplay* ViewerCli::display_ = nullptr;

ProcessResult render(std::vector<std::string> args) {
  args.insert(args.begin(), {skinviewPath(), "--validation", "render"});
  return runProcess(args);
}



}  // namespace

// The untouched window and `render` share their frame code and framing: a
// screenshot at t equals `render --time t` pixel for pixel, on the CPU and
// the GPU path.
TEST_F(ViewerCli, ScreenshotEqualsRenderAtTheSameState) {
  const std::string dir = freshOutputDir("viewer-equals-render");
  ProcessResult r = view(dir,
                         "0 key space\n"      // pause at 0 s
                         "0 screenshot t0.png\n"
                         "0.1 key right\n0.1 key right\n0.1 key right\n0.1 key right\n0.1 key right\n0.1 key right\n"
                         "0.2 screenshot t0.2.png\n"
                         "0.3 key c\n"        // GPU skinning
                         "0.4 screenshot gpu.png\n",
                         {"--size", "320x240"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "frames drawn in");
  ASSERT_EQ(render({"--size", "320x240", "--time", "0", "--out", dir + "/r0.png"}).exitCode, 0);
  ASSERT_EQ(render({"--size", "320x240", "--time", "0.2", "--out", dir + "/r0.2.png"}).exitCode, 0);
  ASSERT_EQ(render({"--size", "320x240", "--time", "0.2", "--skinning", "gpu", "--out", dir + "/rgpu.png"}).exitCode, 0);
  EXPECT_TRUE(samePicture(dir + "/t0.png", dir + "/r0.png"));
  EXPECT_TRUE(samePicture(dir + "/t0.2.png", dir + "/r0.2.png"));
  EXPECT_TRUE(samePicture(dir + "/gpu.png", dir + "/rgpu.png"));
  EXPECT_FALSE(samePicture(dir + "/t0.png", dir + "/t0.2.png"));
}

// A skinned and morphed model (the ribbon of tests/model/gltf_ribbon_model.hpp,
// written here): paused mid-animation, the window's CPU and GPU pictures
// equal `render`'s, and the GPU-vs-CPU error it prints at exit, measured with
// the morphed bind pose fed to the shader, is a rounding error.
TEST_F(ViewerCli, MorphedModelMatchesRenderOnBothPaths) {
  const std::string dir = freshOutputDir("viewer-morph");
  const auto ribbon = skinview::testing::gltf::makeRibbonGltf(4, 33, 25.0f, true);
  const std::string model = dir + "/ribbon.gltf";
  std::ofstream(model) << skinview::testing::gltf::gltfText(ribbon.doc, ribbon.bin);
  std::ofstream(dir + "/script.txt") << "0.5 key space\n0.5 screenshot cpu.png\n0.6 key c\n0.7 screenshot gpu.png\n"
                                        "2.2 quit\n";
  ProcessResult r = runProcess({skinviewPath(), "--validation", "view", model, "--size", "240x180", "--script",
                                dir + "/script.txt"},
                               {{"DISPLAY", display_->display()}});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  ASSERT_EQ(render({model, "--size", "240x180", "--time", "0.5", "--out", dir + "/rcpu.png"}).exitCode, 0);
  ASSERT_EQ(render({model, "--size", "240x180", "--time", "0.5", "--skinning", "gpu", "--out", dir + "/rgpu.png"}).exitCode, 0);
  EXPECT_TRUE(samePicture(dir + "/cpu.png", dir + "/rcpu.png"));
  EXPECT_TRUE(samePicture(dir + "/gpu.png", dir + "/rgpu.png"));
  const size_t at = r.out.find("GPU vs CPU max vertex error ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_LT(std::stod(r.out.substr(at + 28)), 1e-5) << r.out;
}

// The test character with a draco-compressed mesh (skinned, morphed,
// alpha-masked hair): it plays in the window, and paused, the window's CPU
// and GPU pictures equal `render`'s.
TEST_F(ViewerCli, DracoCharacterPlaysAndMatchesRender) {
  const std::string dir = freshOutputDir("viewer-draco-character");
  const std::string model = SKINVIEW_SOURCE_DIR "/tests/data/character/character-draco.glb";
  std::ofstream(dir + "/script.txt") << "0.6 key space\n0.6 screenshot cpu.png\n0.7 key c\n0.8 screenshot gpu.png\n"
                                        "1.0 quit\n";
  ProcessResult r = runProcess({skinviewPath(), "--validation", "view", model, "--size", "240x180", "--script",
                                dir + "/script.txt"},
                               {{"DISPLAY", display_->display()}});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "frames drawn in");
  ASSERT_EQ(render({model, "--size", "240x180", "--time", "0.6", "--out", dir + "/rcpu.png"}).exitCode, 0);
  ASSERT_EQ(render({model, "--size", "240x180", "--time", "0.6", "--skinning", "gpu", "--out", dir + "/rgpu.png"}).exitCode, 0);
  EXPECT_TRUE(samePicture(dir + "/cpu.png", dir + "/rcpu.png"));
  EXPECT_TRUE(samePicture(dir + "/gpu.png", dir + "/rgpu.png"));
}

// --vs-colour reaches the window as it reaches render: on the GPU path the
// window's picture in linear mode equals render's, and differs from D3D9's.
TEST_F(ViewerCli, VsColourLinearMatchesRender) {
  const std::string dir = freshOutputDir("viewer-vs-colour");
  const std::string model = SKINVIEW_SOURCE_DIR "/tests/data/character/character.glb";
  std::ofstream(dir + "/script.txt") << "0 key space\n0 screenshot linear.png\n0.2 quit\n";
  ProcessResult r = runProcess({skinviewPath(), "--validation", "view", model, "--size", "240x180", "--skinning", "gpu",
                                "--vs-colour", "linear", "--script", dir + "/script.txt"},
                               {{"DISPLAY", display_->display()}});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  for (const char* mode : {"linear", "d3d9"}) {
    ASSERT_EQ(render({model, "--size", "240x180", "--time", "0", "--skinning", "gpu", "--vs-colour", mode, "--out",
                      dir + "/r" + mode + ".png"})
                  .exitCode,
              0);
  }
  EXPECT_TRUE(samePicture(dir + "/linear.png", dir + "/rlinear.png"));
  EXPECT_FALSE(samePicture(dir + "/linear.png", dir + "/rd3d9.png"));
}

// F9 starts and stops a recording: a video of what the window shows (the
// scene, without the panel) at --record-fps on the window's clock (the
// script's here): one second at 30 fps is 30 frames, and its first frame is
// `render --time 0`'s picture within what H.264 keeps. --record-format gif
// records a GIF; an odd window size refuses H.264 with a message.
TEST_F(ViewerCli, F9RecordsAVideoOfTheWindow) {
  const std::string dir = freshOutputDir("viewer-record");
  ProcessResult r = view(dir, "0 key space\n0 key f9\n1 key f9\n1.2 quit\n",
                         {"--size", "320x240", "--screenshots", dir});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "recording " + dir + "/skinview-rec-001.mp4 (320x240, H.264 in MP4 at 30 fps; F9 stops)");
  EXPECT_CONTAINS(r.out, "recorded 30 frames (1.00 s) to " + dir + "/skinview-rec-001.mp4");
  const ProcessResult probe = runProcess({"ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                                          "stream=nb_read_frames,r_frame_rate", "-of", "csv=p=0", dir + "/skinview-rec-001.mp4"});
  ASSERT_EQ(probe.exitCode, 0) << probe.err;
  EXPECT_EQ(probe.out, "30/1,30\n");
  ASSERT_EQ(runProcess({"ffmpeg", "-v", "error", "-i", dir + "/skinview-rec-001.mp4", "-frames:v", "1", dir + "/first.png"}).exitCode, 0);
  ASSERT_EQ(render({"--size", "320x240", "--time", "0", "--out", dir + "/r0.png"}).exitCode, 0);
  auto first = skinview::image::readPng(dir + "/first.png");
  auto rendered = skinview::image::readPng(dir + "/r0.png");
  ASSERT_TRUE(first && rendered);
  EXPECT_LT(skinview::image::compareImages(first->image, rendered->image).meanAbsoluteDifference, 3.0);

  r = view(dir, "0 key f9\n0.5 key f9\n0.6 quit\n",
           {"--size", "160x120", "--screenshots", dir + "/gif", "--record-format", "gif", "--record-fps", "10"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "recorded 5 frames (0.50 s) to " + dir + "/gif/skinview-rec-001.gif");
  r = view(dir, "0 key f9\n0.2 quit\n", {"--size", "161x120", "--screenshots", dir + "/odd"});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.err, "the window is 161x120: H.264 in MP4 needs an even width and height");
  EXPECT_FALSE(std::filesystem::exists(dir + "/odd/skinview-rec-001.mp4"));
}

// Keys and the mouse, each checked against a golden of its own.
TEST_F(ViewerCli, ControlsMatchTheirGoldens) {
  const std::string dir = freshOutputDir("viewer-controls");
  ProcessResult r = view(dir,
                         "0 key space\n"
                         "0.05 key right\n0.05 key right\n0.05 key right\n0.05 key right\n0.05 key right\n"
                         "0.1 key b\n0.1 key g\n0.1 key w\n"
                         "0.2 screenshot overlays.png\n"
                         "0.3 key b\n0.3 key g\n0.3 key w\n0.3 key h\n0.3 key h\n"
                         "0.4 screenshot weights.png\n"
                         "0.5 key h shift\n0.5 key h shift\n0.5 key 3\n"
                         "0.6 screenshot top.png\n"
                         "0.7 key r\n"
                         "0.7 mouse-down left 100 100\n0.75 mouse-move 180 120\n0.8 mouse-up left 180 120\n"
                         "0.9 scroll 3\n"
                         "1.0 screenshot orbit_zoom.png\n"
                         "1.1 mouse-down middle 160 120\n1.15 mouse-move 120 100\n1.2 mouse-up middle 120 100\n"
                         "1.3 screenshot pan.png\n"
                         "1.4 key p\n"
                         "1.5 screenshot bind_pose.png\n",
                         {"--size", "320x240"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  for (const char* shot : {"overlays", "weights", "top", "orbit_zoom", "pan", "bind_pose"}) {
    expectFileMatchesGolden(dir + "/" + shot + ".png", std::string("viewer_") + shot);
  }
  EXPECT_FALSE(samePicture(dir + "/orbit_zoom.png", dir + "/pan.png"));
}

// Playing advances the simulated clock 1/60 s a frame: a screenshot one
// second in equals render at 1 s.
TEST_F(ViewerCli, PlayingFollowsTheScriptClock) {
  const std::string dir = freshOutputDir("viewer-playing");
  ProcessResult r = view(dir, "1 screenshot t1.png\n", {"--size", "200x150"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  ASSERT_EQ(render({"--size", "200x150", "--time", "1", "--out", dir + "/r1.png"}).exitCode, 0);
  EXPECT_TRUE(samePicture(dir + "/t1.png", dir + "/r1.png"));
}

// PageDown picks the next animation from 0 s; Up doubles the speed: half a
// second of script clock later the pose is that animation's at 1 s.
TEST_F(ViewerCli, NextAnimationAndSpeedFollowTheKeys) {
  const std::string dir = freshOutputDir("viewer-animation-speed");
  const std::string model = sharedModel("InterpolationTest/InterpolationTest.gltf");
  std::ofstream(dir + "/script.txt") << "0 key pagedown\n0 key up\n0.5 screenshot fast.png\n";
  ProcessResult r = runProcess({skinviewPath(), "--validation", "view", model, "--size", "240x180", "--script",
                                dir + "/script.txt"},
                               {{"DISPLAY", display_->display()}});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  ASSERT_EQ(render({model, "--size", "240x180", "--anim", "1", "--time", "1", "--out", dir + "/r.png"}).exitCode, 0);
  ASSERT_EQ(render({model, "--size", "240x180", "--anim", "0", "--time", "1", "--out", dir + "/other.png"}).exitCode, 0);
  EXPECT_TRUE(samePicture(dir + "/fast.png", dir + "/r.png"));
  EXPECT_FALSE(samePicture(dir + "/fast.png", dir + "/other.png"));
}

// A DirectX .x character (Debian's assimp-testmodels): PageDown steps through
// its three AnimationSets, and each screenshot equals `render --anim N`.
TEST_F(ViewerCli, SwitchesTheAnimationSetsOfAnXCharacter) {
  const std::string dir = freshOutputDir("viewer-x-animation-sets");
  const std::string model = "/usr/share/assimp/models/X/Testwuson.X";
  std::ofstream(dir + "/script.txt") << "0 key space\n0 screenshot run.png\n0.1 key pagedown\n0.2 screenshot walk.png\n"
                                        "0.3 key pagedown\n0.4 screenshot bind.png\n";
  ProcessResult r = runProcess({skinviewPath(), "--validation", "view", model, "--size", "240x180", "--script",
                                dir + "/script.txt"},
                               {{"DISPLAY", display_->display()}});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const char* names[] = {"run", "walk", "bind"};
  for (int a = 0; a < 3; ++a) {
    const std::string want = dir + "/" + names[a] + "-render.png";
    ASSERT_EQ(render({model, "--size", "240x180", "--anim", std::to_string(a), "--time", "0", "--out", want}).exitCode, 0);
    EXPECT_TRUE(samePicture(dir + "/" + names[a] + ".png", want)) << names[a];
  }
  EXPECT_FALSE(samePicture(dir + "/run.png", dir + "/walk.png"));
}

TEST_F(ViewerCli, ResizesAndMinimumSizesKeepTheValidationLayerSilent) {
  const std::string dir = freshOutputDir("viewer-resize");
  ProcessResult r = view(dir,
                         "0 key space\n"
                         "0.1 resize 400 300\n0.3 screenshot a.png\n"
                         "0.4 resize 1 1\n0.5 resize 173 97\n0.7 screenshot b.png\n"
                         "0.8 resize 640 360\n1.0 screenshot c.png\n",
                         {"--size", "320x240"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;  // 3 would mean validation messages
  const auto size = [&](const char* name) {
    skinview::Result<skinview::image::PngFile> png = skinview::image::readPng(dir + "/" + name);
    EXPECT_TRUE(png) << name;
    return png ? std::to_string(png->image.width) + "x" + std::to_string(png->image.height) : std::string("none");
  };
  EXPECT_EQ(size("a.png"), "400x300");
  EXPECT_EQ(size("b.png"), "173x97");
  EXPECT_EQ(size("c.png"), "640x360");
}

TEST_F(ViewerCli, DroppingAModelOpensItAndABadDropKeepsTheCurrentOne) {
  const std::string dir = freshOutputDir("viewer-drop");
  ProcessResult r = view(dir,
                         "0 drop /nonexistent/model.gltf\n"
                         "0.1 drop " + sharedModel("CesiumMan/CesiumMan.gltf") + "\n"
                         "0.2 key space\n0.2 key home\n"
                         "0.3 screenshot man.png\n",
                         {"--size", "320x240"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.err, "/nonexistent/model.gltf");
  EXPECT_CONTAINS(r.out, "opened " + sharedModel("CesiumMan/CesiumMan.gltf"));
  ASSERT_EQ(render({sharedModel("CesiumMan/CesiumMan.gltf"), "--size", "320x240", "--time", "0", "--out",
                    dir + "/r.png"})
                .exitCode,
            0);
  EXPECT_TRUE(samePicture(dir + "/man.png", dir + "/r.png"));
}

TEST_F(ViewerCli, F12WritesNumberedScreenshotsIntoTheFolder) {
  const std::string dir = freshOutputDir("viewer-f12");
  ProcessResult r = view(dir, "0 key f12\n0.1 key f12\n0.2 quit\n", {"--size", "160x120", "--screenshots", dir + "/shots"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_TRUE(fs::exists(dir + "/shots/skinview-001.png"));
  EXPECT_TRUE(fs::exists(dir + "/shots/skinview-002.png"));
}

TEST_F(ViewerCli, ABadScriptIsRefusedWithItsLine) {
  const std::string dir = freshOutputDir("viewer-bad-script");
  ProcessResult r = view(dir, "0 key space\n0.5 klick left\n");
  EXPECT_EQ(r.exitCode, 2) << r.out << r.err;
  EXPECT_CONTAINS(r.err, "script.txt:2");
  EXPECT_CONTAINS(r.err, "klick");
}

TEST(ViewerWithoutDisplay, SaysSoAndSuggestsRender) {
  ProcessResult r = runProcess({skinviewPath(), "view"}, {{"DISPLAY", ""}, {"WAYLAND_DISPLAY", ""}});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_CONTAINS(r.err, "no display");
  EXPECT_CONTAINS(r.err, "skinview render");
}

TEST(ViewerWithoutDisplay, AnUnreachableServerIsNamed) {
  ProcessResult r = runProcess({skinviewPath(), "view"}, {{"DISPLAY", ":87654"}});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_CONTAINS(r.err, ":87654");
  EXPECT_CONTAINS(r.err, "skinview render");
}
