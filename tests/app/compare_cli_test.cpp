// `skinview compare` as a user runs it (docs/gpu-skinning.md):
// - it passes at the default size and at 640x480 over whole animations for
//   the arm, the 64-bone chain and every skinned shared glTF model, with
//   each of our shaders the model's influences allow, and with a shader of
//   ours in the DirectX 8 SDK's SkinnedMesh layout driven by a binding file;
// - it fails, naming the frame and the first vertex, on the errors a shader
//   or a binding really makes: two weights swapped, the palette base off by
//   one bone, the view-projection transposed, normals blended with the wrong
//   bone's matrix (positions right, only the lighting wrong). Each broken
//   shader or binding is made here from ours by a one-line edit.
// The engine-side tests (a perturbed reference passes, a wrong bone index on
// one vertex fails) are tests/render/skinning_check_test.cpp's.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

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
std::string testData(const std::string& name) {
  return std::string(SKINVIEW_SOURCE_DIR) + "/tests/app/data/compare/" + name;
}

// The number N of the closing "PASS: N of M frames" line, or -1.
long passedFrames(const std::string& out) {
  const size_t at = out.rfind("\nPASS: ");
  if (at == std::string::npos) return -1;
  return std::stol(out.substr(at + 7));
}

struct CompareCase {
  const char* label;
  std::string model;
  std::vector<const char*> shaders;  // those the model's influences allow
  std::vector<const char*> refused;  // too few influences for the model
};

// Influences per vertex (skinview info): the arm, the chain and RiggedSimple
// and SimpleSkin need 2, CesiumMan 4; BoxAnimated and InterpolationTest are
// rigid (node animation: one influence), so every shader of ours fits them.
std::vector<CompareCase> cases() {
  const std::vector<const char*> fromTwo = {"skin2_dx9.vsh", "skin3_dx9.vsh", "skin4_dx9.vsh", "skin2_dx8.vsh", "skin4_dx8.vsh"};
  std::vector<const char*> fromOne = fromTwo;
  fromOne.insert(fromOne.begin(), "skin1_dx9.vsh");
  return {
      {"BoxAnimated", sharedModel("BoxAnimated/BoxAnimated.gltf"), fromOne, {}},
      {"InterpolationTest", sharedModel("InterpolationTest/InterpolationTest.gltf"), fromOne, {}},
      {"arm", "builtin:arm", fromTwo, {"skin1_dx9.vsh"}},
      {"chain64", "builtin:chain64", fromTwo, {"skin1_dx9.vsh"}},
      {"CesiumMan", sharedModel("CesiumMan/CesiumMan.gltf"), {"skin4_dx9.vsh", "skin4_dx8.vsh"}, {"skin3_dx9.vsh", "skin2_dx8.vsh"}},
      {"RiggedSimple", sharedModel("RiggedSimple/RiggedSimple.gltf"), fromTwo, {"skin1_dx9.vsh"}},
      {"SimpleSkin", sharedModel("SimpleSkin/SimpleSkin.gltf"), fromTwo, {"skin1_dx9.vsh"}},
  };
}

class CompareCli : public ::testing::TestWithParam<CompareCase> {};

// The whole first animation at 30 frames per second (at least 30 frames for
// every model here: the shortest, InterpolationTest's first, lasts 1.7 s), every check, at the
// default size (320x240) with every shader and at 640x480 with the first.
TEST_P(CompareCli, WholeAnimationPassesWithEveryShaderThatFits) {
  const CompareCase& c = GetParam();
  for (const char* s : c.shaders) {
    for (const char* size : {"", "640x480"}) {
      if (*size && s != c.shaders.front()) continue;
      std::vector<std::string> args = {"compare", c.model, "--shader", shader(s)};
      if (*size) args.insert(args.end(), {"--size", size});
      const ProcessResult r = runSkinview(args);
      EXPECT_EQ(r.exitCode, 0) << c.label << " " << s << " " << size << "\n" << r.out << r.err;
      EXPECT_GE(passedFrames(r.out), 30) << c.label << " " << s << "\n" << r.out;
      EXPECT_CONTAINS(r.out, *size ? "at 640x480" : "at 320x240");
      EXPECT_CONTAINS(r.out, "worst picture: 0 differing pixels off the triangle edges");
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

// Ours, in the DX8 SDK SkinnedMesh layout (palette from c9 in view space, 4
// registers per bone, D3DCOLOR indices, c0 = {1, power, 0, 1020.01}, c1 the
// light, c2..c5 the projection, c7 ambient, c8 diffuse), with a specular oD1:
// every output checked over the whole CesiumMan walk.
TEST(CompareCliSdkLayout, WholeCesiumManWalkPasses) {
  for (const char* size : {"", "640x480"}) {
    std::vector<std::string> args = {"compare", sharedModel("CesiumMan/CesiumMan.gltf"), "--shader",
                                     testData("sdk_skinmesh4.vsh"), "--binding", testData("sdk_skinmesh4.binding")};
    if (*size) args.insert(args.end(), {"--size", size});
    const ProcessResult r = runSkinview(args);
    EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_GE(passedFrames(r.out), 60) << r.out;
    EXPECT_CONTAINS(r.out, "oD0, oD1   vs the CPU-skinned mesh");
    EXPECT_CONTAINS(r.out, "4 influences");
  }
  // The same check on the arm, which needs two of the four.
  const ProcessResult arm = runSkinview({"compare", "--shader", testData("sdk_skinmesh4.vsh"), "--binding",
                                         testData("sdk_skinmesh4.binding")});
  EXPECT_EQ(arm.exitCode, 0) << arm.out << arm.err;
}

// --- Real errors: each must FAIL, naming the frame and the first vertex ---

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

void writeText(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// `text` with the first `from` replaced by `to` (which must be there).
std::string edited(std::string text, const std::string& from, const std::string& to) {
  const size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

// skin4_dx9.vsh's interface annotations as a binding file, with one edit.
std::string bindingOfOurs(const std::string& from, const std::string& to) {
  std::istringstream lines(readText(shader("skin4_dx9.vsh")));
  std::string binding, line;
  while (std::getline(lines, line)) {
    if (line.rfind("; @", 0) == 0) binding += line.substr(3) + "\n";
  }
  return edited(binding, from, to);
}

struct Broken {
  ProcessResult result;
  std::string dir;
};

// compare on CesiumMan at 5 frames per second with a broken shader or binding.
Broken compareBroken(const std::string& name, const std::string& shaderText, const std::string& bindingText) {
  Broken b;
  b.dir = freshOutputDir("compare_" + name);
  const std::string shaderPath = b.dir + "/" + name + ".vsh";
  writeText(shaderPath, shaderText);
  std::vector<std::string> args = {"compare", sharedModel("CesiumMan/CesiumMan.gltf"), "--shader", shaderPath,
                                   "--fps", "5", "--out-dir", b.dir + "/out"};
  if (!bindingText.empty()) {
    writeText(b.dir + "/" + name + ".binding", bindingText);
    args.insert(args.end(), {"--binding", b.dir + "/" + name + ".binding"});
  }
  b.result = runSkinview(args);
  EXPECT_EQ(b.result.exitCode, 1) << b.result.out << b.result.err;
  EXPECT_CONTAINS(b.result.out, "\nFAIL: ");
  return b;
}

TEST(CompareCliFailures, TwoSwappedWeightsFailOnPositions) {
  const std::string ours = readText(shader("skin4_dx9.vsh"));
  const std::string swapped = edited(edited(ours, "mul r4.xyz, r2.xyz, v1.xxx", "mul r4.xyz, r2.xyz, v1.yyy"),
                                     "mad r4.xyz, r2.xyz, v1.yyy, r4.xyz", "mad r4.xyz, r2.xyz, v1.xxx, r4.xyz");
  const Broken b = compareBroken("swapped_weights", swapped, "");
  EXPECT_CONTAINS(b.result.out, "frame 0 FAIL positions: vertex ");
  EXPECT_CONTAINS(b.result.out, "model units apart");
  // The pictures of the failing frames, the diff marking the failing pixels red.
  auto diff = skinview::image::readPng(b.dir + "/out/frame00000-diff.png");
  ASSERT_TRUE(diff) << diff.error();
  size_t red = 0;
  for (size_t i = 0; i < diff->image.pixels.size(); i += 4) {
    red += diff->image.pixels[i] == 255 && diff->image.pixels[i + 1] == 0 && diff->image.pixels[i + 2] == 0;
  }
  EXPECT_GT(red, 100u);
  EXPECT_TRUE(std::filesystem::exists(b.dir + "/out/frame00000-gpu.png"));
  EXPECT_TRUE(std::filesystem::exists(b.dir + "/out/frame00000-cpu.png"));
}

TEST(CompareCliFailures, PaletteBaseOffByOneBoneFailsOnPositions) {
  // The shader reads bone k at c9 + 3k; the binding makes the driver write it
  // one bone (three registers) higher.
  const Broken b = compareBroken("palette_base", readText(shader("skin4_dx9.vsh")),
                                 bindingOfOurs("palette c9 rows=3", "palette c12 rows=3"));
  EXPECT_CONTAINS(b.result.out, "frame 0 FAIL positions: vertex 0 is skinned to");
}

TEST(CompareCliFailures, TransposedViewProjectionFailsOnTheScreen) {
  // Model-space positions stay right (the identity capture cannot see a
  // transposed transform): the screen check must.
  const Broken b = compareBroken("transposed", readText(shader("skin4_dx9.vsh")),
                                 bindingOfOurs("viewprojection c1 layout=rows", "viewprojection c1 layout=columns"));
  EXPECT_CONTAINS(b.result.out, "frame 0 FAIL screen: vertex 0 lands at");
  EXPECT_CONTAINS(b.result.out, "model-space positions agree");
  EXPECT_EQ(b.result.out.find("FAIL positions"), std::string::npos) << b.result.out;
}

TEST(CompareCliFailures, NormalsOfTheWrongBoneFailOnTheLighting) {
  // Bone 0's normal through bone 1's matrix: positions right, oD0 wrong.
  const std::string ours = readText(shader("skin4_dx9.vsh"));
  const std::string wrong = edited(ours, "m4x3 r2.xyz, v0, c[a0.x + 9]\nm3x3 r3.xyz, v3, c[a0.x + 9]\nmul r4.xyz",
                                   "m4x3 r2.xyz, v0, c[a0.x + 9]\nmov a0.x, r1.y\nm3x3 r3.xyz, v3, c[a0.x + 9]\nmul r4.xyz");
  const Broken b = compareBroken("normals_wrong_bone", wrong, "");
  EXPECT_CONTAINS(b.result.out, "FAIL oD0 (diffuse colour): vertex ");
  EXPECT_CONTAINS(b.result.out, "positions agree: the normals");
  EXPECT_EQ(b.result.out.find("FAIL positions"), std::string::npos) << b.result.out;
  EXPECT_EQ(b.result.out.find("FAIL screen"), std::string::npos) << b.result.out;
}

TEST(CompareCliFailures, RawWeightsDisagreeWithTheSdkShadersAndAreReported) {
  // --keep-weights keeps CesiumMan's weights that do not sum to 1; our shaders
  // give the last bone 1 minus the others (the SDK convention), so the GPU
  // differs from the reference, and compare must say so with exit 1.
  const std::string dir = freshOutputDir("compare_keep_weights");
  const ProcessResult r = runSkinview({"compare", sharedModel("CesiumMan/CesiumMan.gltf"), "--keep-weights", "--time",
                                       "0.5", "--out-dir", dir});
  EXPECT_EQ(r.exitCode, 1) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "FAIL: 0 of 1 frames");
  EXPECT_CONTAINS(r.out, "frame 15 FAIL positions: vertex ");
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

}  // namespace
