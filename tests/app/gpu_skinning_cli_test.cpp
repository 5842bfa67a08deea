// GPU skinning from the command line: `skinview compare` over whole
// animations for the arm, the 64-bone chain and every skinned shared glTF
// model with each of our shaders the model's influences allow; renders that
// must be identical (DX8 D3DCOLOR vs DX9 UBYTE4; split batches vs one); and
// the failures compare must report.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/image/image_compare.hpp"
#include "engine/image/png_io.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::skinviewPath;

namespace {

ProcessResult runSkinview(std::vector<std::string> args) {
  // Validation on: a message turns exit status 0 into 3, which the tests see.
  args.insert(args.begin(), {skinviewPath(), "--validation"});
  return runProcess(args);
}

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "expected \"" << (needle) << "\" in:\n" << (haystack)

std::string shader(const std::string& name) { return std::string(SKINVIEW_SOURCE_DIR) + "/shaders/skin/" + name; }
std::string sharedModel(const std::string& relative) {
  return std::string(SKINVIEW_SOURCE_DIR) + "/../shared/models/" + relative;
}

struct CompareCase {
  const char* label;
  std::string model;
  std::vector<const char*> shaders;  // those the model's influences allow
  std::vector<const char*> refused;  // too few influences for the model
};

// Influences per vertex (skinview info): the arm, the chain and RiggedSimple
// and SimpleSkin need 2, CesiumMan 4.
std::vector<CompareCase> cases() {
  const std::vector<const char*> fromTwo = {"skin2_dx9.vsh", "skin3_dx9.vsh", "skin4_dx9.vsh", "skin2_dx8.vsh", "skin4_dx8.vsh"};
  return {
      {"arm", "builtin:arm", fromTwo, {"skin1_dx9.vsh"}},
      {"chain64", "builtin:chain64", {"skin2_dx9.vsh", "skin4_dx8.vsh"}, {"skin1_dx9.vsh"}},
      {"CesiumMan", sharedModel("CesiumMan/CesiumMan.gltf"), {"skin4_dx9.vsh", "skin4_dx8.vsh"}, {"skin3_dx9.vsh", "skin2_dx8.vsh"}},
      {"RiggedSimple", sharedModel("RiggedSimple/RiggedSimple.gltf"), fromTwo, {"skin1_dx9.vsh"}},
      {"SimpleSkin", sharedModel("SimpleSkin/SimpleSkin.gltf"), fromTwo, {"skin1_dx9.vsh"}},
  };
}

class CompareCli : public ::testing::TestWithParam<CompareCase> {};

// The whole first animation at 30 frames per second (at least 30 frames for
// every model here: the shortest, CesiumMan, lasts 2 s), positions and images.
TEST_P(CompareCli, WholeAnimationPassesWithEveryShaderThatFits) {
  const CompareCase& c = GetParam();
  for (const char* s : c.shaders) {
    // Images for the first shader only: the renders cost more than the capture.
    std::vector<std::string> args = {"compare", c.model, "--shader", shader(s), "--size", "96x72"};
    if (s != c.shaders.front()) args.push_back("--no-images");
    const ProcessResult r = runSkinview(args);
    EXPECT_EQ(r.exitCode, 0) << c.label << " " << s << "\n" << r.out << r.err;
    EXPECT_CONTAINS(r.out, "PASS: ");
    // At least 30 frames were compared.
    const size_t at = r.out.rfind("\nPASS: ") == std::string::npos ? std::string::npos : r.out.rfind("\nPASS: ") + 1;
    if (at != std::string::npos) {
      const std::string tail = r.out.substr(at + 6);
      const size_t of = tail.find(" of ");
      ASSERT_NE(of, std::string::npos);
      EXPECT_GE(std::stoul(tail.substr(0, of)), 30u) << c.label << " " << s;
    }
  }
  for (const char* s : c.refused) {
    const ProcessResult r = runSkinview({"compare", c.model, "--shader", shader(s), "--no-images"});
    EXPECT_EQ(r.exitCode, 1) << c.label << " " << s << "\n" << r.out;
    EXPECT_CONTAINS(r.err, "influences; the shader blends");
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CompareCli, ::testing::ValuesIn(cases()),
                         [](const ::testing::TestParamInfo<CompareCase>& p) { return std::string(p.param.label); });

TEST(CompareCliFailures, RawWeightsDisagreeWithTheSdkShadersAndAreReported) {
  // --keep-weights keeps CesiumMan's weights that do not sum to 1; our shaders
  // give the last bone 1 minus the others (the SDK convention), so the GPU
  // differs from the reference, and compare must say so with exit 1.
  const std::string dir = freshOutputDir("compare_keep_weights");
  const ProcessResult r = runSkinview({"compare", sharedModel("CesiumMan/CesiumMan.gltf"), "--keep-weights", "--time",
                                       "0.5", "--size", "96x72", "--out-dir", dir});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "FAIL: 0 of 1 frames");
  EXPECT_TRUE(std::filesystem::exists(dir + "/frame00015-diff.png"));
}

TEST(CompareCliFailures, BadOptionsAreUsageErrors) {
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"compare", "--frames", "9:3"}, {"compare", "--frames", "x"},
        {"compare", "--time", "1", "--frames", "0:2"}, {"compare", "--fps", "0"}, {"compare", "--anim", "walk"}}) {
    const ProcessResult r = runSkinview(args);
    EXPECT_EQ(r.exitCode, 2) << args[1] << " " << args[2] << "\n" << r.err;
  }
  const ProcessResult missing = runSkinview({"compare", "--shader", "/no/such.vsh"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_CONTAINS(missing.err, "/no/such.vsh");
}

skinview::image::Rgba8Image renderPng(const std::string& dir, const std::string& name, std::vector<std::string> args) {
  const std::string out = dir + "/" + name + ".png";
  args.insert(args.begin(), "render");
  args.insert(args.end(), {"--size", "160x120", "--out", out});
  const ProcessResult r = runSkinview(args);
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "skinned on the GPU");
  auto png = skinview::image::readPng(out);
  EXPECT_TRUE(png) << png.error();
  return png ? png->image : skinview::image::Rgba8Image{};
}

TEST(GpuRenderCli, D3DColorAndUByte4ShadersGiveIdenticalImages) {
  const std::string dir = freshOutputDir("gpu_dx8_dx9");
  for (const std::string& model : {std::string("builtin:arm"), sharedModel("CesiumMan/CesiumMan.gltf")}) {
    const auto dx8 = renderPng(dir, "dx8", {model, "--shader", shader("skin4_dx8.vsh"), "--time", "0.9"});
    const auto dx9 = renderPng(dir, "dx9", {model, "--shader", shader("skin4_dx9.vsh"), "--time", "0.9"});
    EXPECT_TRUE(skinview::image::compareImages(dx8, dx9).exact) << model;
  }
}

TEST(GpuRenderCli, SplitBatchesGiveTheImageOfOneBatch) {
  const std::string dir = freshOutputDir("gpu_batches");
  const auto split = renderPng(dir, "c96", {"builtin:chain64", "--skinning", "gpu", "--constants", "96", "--time", "0.7"});
  const auto whole = renderPng(dir, "c256", {"builtin:chain64", "--skinning", "gpu", "--constants", "256", "--time", "0.7"});
  const ProcessResult info = runSkinview({"info", "builtin:chain64", "--constants", "96"});
  EXPECT_CONTAINS(info.out, "batches: 3");
  EXPECT_TRUE(skinview::image::compareImages(split, whole).exact);
}

}  // namespace

namespace {

// A shader laid out like the DirectX 8 SDK's (world-view palette, 4 registers
// per bone, projection alone, view-space light), driven by a sidecar binding
// file: compare passes, and its picture matches our own DX8 shader's within
// the golden tolerance (the same light, computed in view instead of world space).
TEST(GpuRenderCli, SdkLayoutShaderWithBindingFile) {
  const std::string data = std::string(SKINVIEW_SOURCE_DIR) + "/tests/vsskin/data/";
  const ProcessResult cmp = runSkinview({"compare", "--shader", data + "sdk_style_skin4.vsh", "--binding",
                                         data + "sdk_style_skin4.binding", "--fps", "5", "--size", "96x72"});
  EXPECT_EQ(cmp.exitCode, 0) << cmp.out << cmp.err;
  const std::string dir = freshOutputDir("gpu_sdk_layout");
  const auto sdk = renderPng(dir, "sdk", {"--shader", data + "sdk_style_skin4.vsh", "--binding",
                                          data + "sdk_style_skin4.binding", "--time", "1.4"});
  const auto ours = renderPng(dir, "ours", {"--shader", shader("skin4_dx8.vsh"), "--time", "1.4"});
  const skinview::image::CompareResult diff = skinview::image::compareImages(sdk, ours);
  EXPECT_TRUE(diff.pass) << diff.summary();
  // Without its binding file the shader has no interface: a clear error.
  const ProcessResult bare = runSkinview({"render", "--shader", data + "sdk_style_skin4.vsh", "--out", dir + "/x.png"});
  EXPECT_EQ(bare.exitCode, 1);
  EXPECT_CONTAINS(bare.err, "no interface annotations");
}

}  // namespace
