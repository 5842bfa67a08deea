// DirectX .x models from the command line (docs/x-import.md), on the real
// exporters' files of Debian's assimp-testmodels: info lists what they hold,
// compare passes on every animated one with every shader its influences
// allow (and with the DX8 SDK-layout test shader), golden images of two
// characters at two times each, and the three encodings of one cube render
// the same picture.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/image/image_compare.hpp"
#include "engine/image/png_io.hpp"
#include "tests/app/cli_checks.hpp"
#include "tests/app/png_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::expectFileMatchesGolden;
using skinview::testing::freshOutputDir;
using skinview::testing::ourShader;
using skinview::testing::ProcessResult;
using skinview::testing::runSkinview;
using skinview::testing::samePicture;

namespace {

std::string xModel(const std::string& name) { return "/usr/share/assimp/models/X/" + name; }

TEST(XCli, InfoListsFramesSkinAndAnimationSets) {
  const ProcessResult r = runSkinview({"info", xModel("Testwuson.X")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, "bones: 39");
  EXPECT_CONTAINS(r.out, "triangles: 3732");
  EXPECT_CONTAINS(r.out, "palette: 37 matrices");
  EXPECT_CONTAINS(r.out, "Wuson_Run: duration 0.966667 s");
  EXPECT_CONTAINS(r.out, "Wuson_Walk: duration 3.6 s");
  EXPECT_CONTAINS(r.out, "Wuson_Bind");
  EXPECT_CONTAINS(r.out, "influences per vertex: 1: 1624, 2: 939, 3: 485, 4: 157");
  // The missing frames of anim_test.x are said, once, naming the line and template.
  const ProcessResult a = runSkinview({"info", xModel("anim_test.x")});
  ASSERT_EQ(a.exitCode, 0) << a.err;
  EXPECT_CONTAINS(a.out, "anim_test.x: line 26539: SkinWeights: names frame 'joint3', which the file does not have");
}

struct XCompareCase {
  const char* file;
  std::vector<const char*> shaders;  // those its influences allow
  int animations;
};

class XCompare : public ::testing::TestWithParam<XCompareCase> {};

TEST_P(XCompare, EveryAnimationPassesWithEveryShaderThatFits) {
  const XCompareCase& c = GetParam();
  for (int anim = 0; anim < c.animations; ++anim) {
    for (const char* s : c.shaders) {
      // Pictures with the first shader; every other check with the rest.
      std::vector<std::string> args = {"compare", xModel(c.file), "--shader", ourShader(s), "--anim", std::to_string(anim)};
      if (s != c.shaders.front()) args.push_back("--no-images");
      const ProcessResult r = runSkinview(args);
      EXPECT_EQ(r.exitCode, 0) << c.file << " " << s << " --anim " << anim << "\n" << r.out << r.err;
      EXPECT_CONTAINS(r.out, "\nPASS: ");
    }
  }
}

INSTANTIATE_TEST_SUITE_P(
    AssimpTestModels, XCompare,
    ::testing::Values(XCompareCase{"anim_test.x", {"skin2_dx9.vsh", "skin3_dx9.vsh", "skin4_dx9.vsh", "skin2_dx8.vsh", "skin4_dx8.vsh"}, 1},
                      XCompareCase{"BCN_Epileptic.X", {"skin3_dx9.vsh", "skin4_dx9.vsh", "skin4_dx8.vsh"}, 1},
                      XCompareCase{"Testwuson.X", {"skin4_dx9.vsh", "skin4_dx8.vsh"}, 3}),
    [](const ::testing::TestParamInfo<XCompareCase>& p) {
      std::string n = p.param.file;
      return n.substr(0, n.find('.'));
    });

TEST(XCompareSdkLayout, TheDx8SdkLayoutShaderSkinsAnXCharacter) {
  const std::string data = std::string(SKINVIEW_SOURCE_DIR) + "/tests/app/data/compare/";
  const ProcessResult r = runSkinview({"compare", xModel("Testwuson.X"), "--anim", "Wuson_Walk", "--shader",
                                       data + "sdk_skinmesh4.vsh", "--binding", data + "sdk_skinmesh4.binding"});
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "PASS: 109 of 109 frames");
}

TEST(XCli, GoldenImagesOfTwoCharactersAtTwoTimes) {
  const std::string dir = freshOutputDir("x_goldens");
  const struct {
    const char* file;
    const char* anim;
    const char* time;
    const char* golden;
  } cases[] = {{"BCN_Epileptic.X", "0", "0.5", "x_bcn_epileptic_t0.5"},
               {"BCN_Epileptic.X", "0", "2.2", "x_bcn_epileptic_t2.2"},
               {"Testwuson.X", "Wuson_Run", "0.3", "x_wuson_run_t0.3"},
               {"Testwuson.X", "Wuson_Walk", "2", "x_wuson_walk_t2"}};
  for (const auto& c : cases) {
    const std::string out = dir + "/" + c.golden + ".png";
    const ProcessResult r =
        runSkinview({"render", xModel(c.file), "--anim", c.anim, "--time", c.time, "--size", "320x240", "--out", out});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    expectFileMatchesGolden(out, c.golden);
  }
}

TEST(XCli, TheThreeEncodingsOfTheCubeRenderAlike) {
  const std::string dir = freshOutputDir("x_cube");
  for (const char* f : {"test_cube_text.x", "test_cube_binary.x", "test_cube_compressed.x"}) {
    const ProcessResult r = runSkinview({"render", xModel(f), "--size", "160x120", "--out", dir + "/" + f + ".png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  // Binary and compressed hold the same floats: the same pixels. The text
  // spells its material colour with six digits (0.639216 where the binary has
  // 0.6392157), so it may differ by a unit of rounding: the golden metric.
  EXPECT_TRUE(samePicture(dir + "/test_cube_binary.x.png", dir + "/test_cube_compressed.x.png"));
  auto text = skinview::image::readPng(dir + "/test_cube_text.x.png");
  auto binary = skinview::image::readPng(dir + "/test_cube_binary.x.png");
  ASSERT_TRUE(text && binary);
  const skinview::image::CompareResult d = skinview::image::compareImages(text->image, binary->image);
  EXPECT_TRUE(d.pass) << d.summary();
  EXPECT_LE(d.maxChannelDifference, 1) << d.summary();
}

}  // namespace
