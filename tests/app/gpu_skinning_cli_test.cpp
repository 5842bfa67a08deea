// GPU skinning from the command line: renders that must be identical (DX8
// D3DCOLOR vs DX9 UBYTE4; split batches vs one) and a shader of someone
// else's layout driven by a binding file. `skinview compare` is
// compare_cli_test.cpp's.
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/image/image_compare.hpp"
#include "engine/image/png_io.hpp"
#include "tests/app/cli_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::runSkinview;
using skinview::testing::sharedModel;
using skinview::testing::skinviewPath;

namespace {

std::string shader(const std::string& name) { return skinview::testing::ourShader(name); }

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
