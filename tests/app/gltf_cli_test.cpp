// The model commands on real glTF files (../shared/models), run as a user
// would: info's counts and notes, --keep-weights, render writing a picture
// with the model in it, and broken files failing with the file named.
#include <cctype>
#include <cstdlib>
#include <algorithm>
#include <sstream>
#include <array>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "engine/image/png_io.hpp"
#include "tests/app/cli_checks.hpp"
#include "tests/model/gltf_ribbon_model.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::runSkinview;
using skinview::testing::sharedModel;
using skinview::testing::skinviewPath;

namespace {


struct ModelCase {
  const char* file;
  const char* vertices;   // "vertices: N" as info prints it
  const char* triangles;  // "triangles: N"
  const char* bones;      // "bones: N" (one per node of the scene)
  const char* palette;    // "palette: N matrices"
};

// Counts from the files themselves: CesiumMan's one primitive has 3273
// vertices (accessor count of POSITION) and 14016 indices; 22 nodes; 19
// joints. RiggedSimple: 160 vertices, 564 indices, 5 nodes, 2 joints.
// SimpleSkin: 10 vertices, 24 indices, 3 nodes, 2 joints. BoxAnimated: two
// mesh nodes (24 + 296 vertices), 4 nodes, no skin: one palette entry per mesh
// node.
const ModelCase kModels[] = {
    {"CesiumMan/CesiumMan.gltf", "vertices: 3273", "triangles: 4672", "bones: 22", "palette: 19 matrices"},
    {"RiggedSimple/RiggedSimple.gltf", "vertices: 160", "triangles: 188", "bones: 5", "palette: 2 matrices"},
    {"SimpleSkin/SimpleSkin.gltf", "vertices: 10", "triangles: 8", "bones: 3", "palette: 2 matrices"},
    {"BoxAnimated/BoxAnimated.gltf", "vertices: 320", "triangles: 254", "bones: 4", "palette: 2 matrices"},
    {"InterpolationTest/InterpolationTest.gltf", "vertices: 220", "triangles: 110", "bones: 12", "palette: 10 matrices"},
    {"InterpolationTest/InterpolationTest_missing_image.gltf", "vertices: 220", "triangles: 110", "bones: 12",
     "palette: 10 matrices"},
};

class GltfModelCli : public ::testing::TestWithParam<ModelCase> {};

TEST_P(GltfModelCli, InfoPrintsTheFilesCounts) {
  const ModelCase& c = GetParam();
  const ProcessResult r = runSkinview({"info", sharedModel(c.file)});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, c.vertices);
  EXPECT_CONTAINS(r.out, c.triangles);
  EXPECT_CONTAINS(r.out, c.bones);
  EXPECT_CONTAINS(r.out, c.palette);
}

// A render of the model's first animation has the model in it: enough pixels
// differ from the background colour.
TEST_P(GltfModelCli, RenderDrawsTheModel) {
  const ModelCase& c = GetParam();
  const std::string dir = freshOutputDir("gltf_render_" + std::filesystem::path(c.file).stem().string());
  const std::string out = dir + "/frame.png";
  const ProcessResult r =
      runSkinview({"render", sharedModel(c.file), "--size", "96x72", "--background", "0,0,0", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto png = skinview::image::readPng(out);
  ASSERT_TRUE(png) << png.error();
  size_t covered = 0;
  const auto& px = png->image.pixels;
  for (size_t i = 0; i + 3 < px.size(); i += 4) covered += (px[i] | px[i + 1] | px[i + 2]) != 0 ? 1u : 0u;
  const size_t total = px.size() / 4;
  EXPECT_GT(covered, total / 50) << "the model covers too little of the frame";
  EXPECT_LT(covered, total) << "the model fills the whole frame: framing is wrong";
}

INSTANTIATE_TEST_SUITE_P(SharedModels, GltfModelCli, ::testing::ValuesIn(kModels),
                         [](const ::testing::TestParamInfo<ModelCase>& p) {
                           std::string name = std::filesystem::path(p.param.file).stem().string();
                           for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return name;
                         });

TEST(GltfCli, CesiumManReportsRenormalisedWeightsOnce) {
  const ProcessResult info = runSkinview({"info", sharedModel("CesiumMan/CesiumMan.gltf")});
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_CONTAINS(info.out, "210 vertices had weights not summing to 1; renormalised");
  const ProcessResult kept = runSkinview({"info", sharedModel("CesiumMan/CesiumMan.gltf"), "--keep-weights"});
  ASSERT_EQ(kept.exitCode, 0) << kept.err;
  EXPECT_CONTAINS(kept.out, "210 vertices have weights not summing to 1; kept as they are");
  // The engine's note names no option; the app says how to keep the weights,
  // and only when they were renormalised.
  EXPECT_CONTAINS(info.out, "--keep-weights loads the weights as the file has them");
  EXPECT_EQ(kept.out.find("--keep-weights loads"), std::string::npos) << kept.out;
  // Other commands print the note on stderr, once.
  const std::string dir = freshOutputDir("gltf_pose_note");
  const ProcessResult pose = runSkinview({"pose", sharedModel("CesiumMan/CesiumMan.gltf"), "--time", "0.5", "--out", dir + "/p.obj"});
  ASSERT_EQ(pose.exitCode, 0) << pose.err;
  const std::string note = "210 vertices had weights not summing to 1";
  const size_t first = pose.err.find(note);
  ASSERT_NE(first, std::string::npos) << pose.err;
  EXPECT_EQ(pose.err.find(note, first + 1), std::string::npos) << "reported twice:\n" << pose.err;
}

TEST(GltfCli, MissingImageIsAWarningNotAFailure) {
  const ProcessResult r = runSkinview({"info", sharedModel("InterpolationTest/InterpolationTest_missing_image.gltf")});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, "l.jpg");
  EXPECT_CONTAINS(r.out, "base colour factor alone");
}

TEST(GltfCli, AnimationsSelectableByNameAndIndex) {
  const std::string dir = freshOutputDir("gltf_anim_select");
  const std::string model = sharedModel("InterpolationTest/InterpolationTest.gltf");
  const ProcessResult byName =
      runSkinview({"render", model, "--anim", "CubicSpline Rotation", "--size", "32x24", "--out", dir + "/a.png"});
  EXPECT_EQ(byName.exitCode, 0) << byName.err;
  EXPECT_CONTAINS(byName.out, "'CubicSpline Rotation'");
  const ProcessResult byIndex = runSkinview({"render", model, "--anim", "4", "--size", "32x24", "--out", dir + "/b.png"});
  EXPECT_EQ(byIndex.exitCode, 0) << byIndex.err;
  EXPECT_CONTAINS(byIndex.out, "'CubicSpline Rotation'");
  const ProcessResult unknown = runSkinview({"render", model, "--anim", "Walk", "--out", dir + "/c.png"});
  EXPECT_EQ(unknown.exitCode, 2);  // a usage error, like every bad option
  EXPECT_CONTAINS(unknown.err, "'Step Scale'");  // the available ones are listed
}

TEST(GltfCli, BrokenFilesFailNamingTheFile) {
  const std::string dir = freshOutputDir("gltf_broken_cli");
  const std::string notGltf = dir + "/notes.gltf";
  std::ofstream(notGltf) << "this is not JSON\n";
  const std::string truncated = dir + "/cut.glb";
  std::ofstream(truncated, std::ios::binary) << std::string("glTF\x02\0\0\0\x40\0\0\0", 12);
  const std::string instancing = dir + "/instancing.gltf";
  std::ofstream(instancing) << R"({"asset": {"version": "2.0"}, "extensionsUsed": ["EXT_mesh_gpu_instancing"],
                             "extensionsRequired": ["EXT_mesh_gpu_instancing"], "nodes": [{}]})";
  struct Case {
    std::string path;
    std::string fragment;
  };
  for (const Case& c : {Case{dir + "/absent.gltf", "no such file"}, Case{notGltf, "notes.gltf"},
                        Case{truncated, "cut.glb"}, Case{instancing, "EXT_mesh_gpu_instancing"}}) {
    const std::string fileName = std::filesystem::path(c.path).filename().string();
    const ProcessResult info = runSkinview({"info", c.path});
    EXPECT_EQ(info.exitCode, 1) << c.path << "\n" << info.err;
    EXPECT_CONTAINS(info.err, c.fragment);
    EXPECT_CONTAINS(info.err, fileName);
    const ProcessResult render = runSkinview({"render", c.path, "--out", dir + "/x.png"});
    EXPECT_EQ(render.exitCode, 1) << c.path << "\n" << render.err;
    EXPECT_CONTAINS(render.err, c.fragment);
    EXPECT_CONTAINS(render.err, fileName);
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}

// Ribbons with many influences per vertex (JOINTS_n sets), as an exporter's
// "all bone influences" writes them. Eight: the CPU path keeps all without a
// word, and so does the vs_1_1 path, on our eight-bone shader (two registers
// of weights and indices); compare passes skinning all eight. Twelve: the
// vs_1_1 path keeps the eight largest and says so; compare says so too and
// passes, its reference skinning the same eight.
TEST(GltfCli, EveryInfluenceUpToEightReachesTheVsPathAndMoreAreLimitedWithANote) {
  const std::string dir = freshOutputDir("gltf_many_influences_cli");
  for (const uint32_t joints : {8u, 12u}) {
    SCOPED_TRACE(joints);
    const skinview::testing::gltf::Builder ribbon = skinview::testing::gltf::makeRibbonGltf(joints, 17, 20.0f);
    const std::string model = dir + "/ribbon" + std::to_string(joints) + ".gltf";
    std::ofstream(model) << skinview::testing::gltf::gltfText(ribbon.doc, ribbon.bin);
    const std::string note = "34 vertices have more than 8 influences (up to 12); the vs_1_1 path keeps the 8 largest";

    const ProcessResult info = runSkinview({"info", model});
    ASSERT_EQ(info.exitCode, 0) << info.err;
    EXPECT_CONTAINS(info.out, (joints == 8 ? ", 8: 34\n" : ", 12: 34\n"));

    const ProcessResult cpu = runSkinview({"render", model, "--time", "1", "--out", dir + "/cpu.png"});
    ASSERT_EQ(cpu.exitCode, 0) << cpu.err;
    EXPECT_EQ(cpu.err.find("influences"), std::string::npos) << cpu.err;

    const ProcessResult gpu = runSkinview({"render", model, "--time", "1", "--skinning", "gpu", "--out", dir + "/gpu.png"});
    ASSERT_EQ(gpu.exitCode, 0) << gpu.err;
    const ProcessResult compare = runSkinview({"compare", model});
    ASSERT_EQ(compare.exitCode, 0) << compare.out << compare.err;
    EXPECT_CONTAINS(compare.out, "skin8_dx9.vsh");
    EXPECT_CONTAINS(compare.out, "PASS: 31 of 31 frames");
    if (joints == 8) {
      EXPECT_EQ(gpu.err.find("influences"), std::string::npos) << gpu.err;
      EXPECT_EQ(compare.out.find("influences: "), std::string::npos) << compare.out;
    } else {
      EXPECT_CONTAINS(gpu.err, "skinview render: note: ");
      EXPECT_CONTAINS(gpu.err, "ribbon12.gltf: " + note);
      EXPECT_CONTAINS(compare.out, "influences: " + note);
    }
  }
}

// The ribbon with two morph targets driven by its animation (a skinned,
// morphed character in small): info lists the targets and the weights track;
// render draws it on both paths; compare passes over the whole animation,
// saying that both sides start from the morphed bind pose.
TEST(GltfCli, MorphedSkinnedRibbonRendersAndPassesCompare) {
  const std::string dir = freshOutputDir("gltf_morph_cli");
  const skinview::testing::gltf::Builder ribbon = skinview::testing::gltf::makeRibbonGltf(4, 33, 25.0f, true);
  const std::string model = dir + "/ribbon.gltf";
  std::ofstream(model) << skinview::testing::gltf::gltfText(ribbon.doc, ribbon.bin);

  const ProcessResult info = runSkinview({"info", model});
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_CONTAINS(info.out, "morph targets: 2 in 1 set\n");
  EXPECT_CONTAINS(info.out, "  set 0 'ribbon': vertices 0 to 65, 2 targets\n");
  EXPECT_CONTAINS(info.out, "    0 'bulge': default weight 0, moves positions and normals\n");
  EXPECT_CONTAINS(info.out, "    1 'flare': default weight 1, moves positions\n");
  EXPECT_CONTAINS(info.out, "morph weights 2)");
  EXPECT_CONTAINS(info.out, "    weights of morph set 0 'ribbon': 2 keys, LINEAR\n");
  EXPECT_EQ(info.out.find("morph targets are ignored"), std::string::npos) << info.out;

  // The weights change the picture: at t = 1 the bulge is in and the flare
  // out; the same bend without them would look otherwise (checked by the
  // model tests); here the two paths must both draw and differ from t = 0.
  for (const char* skinning : {"cpu", "gpu"}) {
    for (const char* t : {"0", "1"}) {
      const std::string out = dir + "/" + skinning + t + ".png";
      const ProcessResult r = runSkinview({"render", model, "--skinning", skinning, "--time", t, "--size", "160x120", "--out", out});
      ASSERT_EQ(r.exitCode, 0) << r.err;
    }
    auto a = skinview::image::readPng(dir + "/" + skinning + "0.png");
    auto b = skinview::image::readPng(dir + "/" + skinning + "1.png");
    ASSERT_TRUE(a && b);
    EXPECT_NE(a->image.pixels, b->image.pixels) << skinning;
  }

  const ProcessResult compare = runSkinview({"compare", model});
  ASSERT_EQ(compare.exitCode, 0) << compare.out << compare.err;
  EXPECT_CONTAINS(compare.out, "morph targets: 2 in 1 set; both sides start from the bind pose morphed by the frame's weights");
  EXPECT_CONTAINS(compare.out, "PASS: 31 of 31 frames");
}

// The test character in its compressed forms (tests/data/character), as a
// user would try it: info tells what it holds, render draws it on both
// skinning paths, compare passes every frame.
class CompressedCharacterCli : public ::testing::TestWithParam<const char*> {};

TEST_P(CompressedCharacterCli, InfoRenderAndCompareWork) {
  const std::string model = std::string(SKINVIEW_SOURCE_DIR "/tests/data/character/") + GetParam();
  const std::string dir = freshOutputDir(std::string("compressed_cli_") + GetParam());
  const ProcessResult info = runSkinview({"info", model});
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_CONTAINS(info.out, "morph targets: 2 in 1 set\n");
  EXPECT_CONTAINS(info.out, "alpha MASK (cutoff 0.5), double-sided");
  EXPECT_CONTAINS(info.out, "weights of morph set 0");
  EXPECT_EQ(info.out.find("import notes"), std::string::npos) << info.out;
  for (const char* skinning : {"cpu", "gpu"}) {
    const ProcessResult r = runSkinview({"render", model, "--skinning", skinning, "--time", "0.35", "--size", "160x120",
                                         "--out", dir + "/" + skinning + ".png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  const ProcessResult compare = runSkinview({"compare", model});
  ASSERT_EQ(compare.exitCode, 0) << compare.out << compare.err;
  EXPECT_CONTAINS(compare.out, "morph targets: 2 in 1 set; both sides start from the bind pose morphed");
  EXPECT_CONTAINS(compare.out, "PASS: 61 of 61 frames");
}

INSTANTIATE_TEST_SUITE_P(Forms, CompressedCharacterCli,
                         ::testing::Values("character-gltfpack.glb", "character-meshopt.gltf", "character-draco.glb"),
                         [](const ::testing::TestParamInfo<const char*>& p) {
                           std::string name = p.param;
                           for (char& ch : name) ch = std::isalnum(static_cast<unsigned char>(ch)) ? ch : '_';
                           return name;
                         });

// A quad facing the camera whose material (`material`, glTF JSON) samples a
// 2x2 texture of four sRGB colours (nearest filtering), rendered by `skinview
// render` from the front with `extra` arguments: every pixel of the quad
// must be one of the texture's sRGB colours within 2/255, each covering part
// of it, and the PNG says it is sRGB.
void expectQuadShowsItsTexels(const std::string& dir, const nlohmann::json& material,
                              const std::vector<std::string>& extra = {}) {
  using namespace skinview::testing::gltf;
  const std::vector<std::array<int, 3>> texels = {{188, 64, 32}, {20, 120, 220}, {250, 250, 250}, {90, 200, 40}};
  skinview::image::Rgba8Image texture(2, 2);
  texture.pixels.clear();
  for (const auto& t : texels) texture.pixels.insert(texture.pixels.end(), {uint8_t(t[0]), uint8_t(t[1]), uint8_t(t[2]), 255});
  ASSERT_TRUE(skinview::image::writePng(dir + "/tex.png", texture));
  Builder b;
  const size_t pos = b.addPositions({{-1, -1, 0}, {1, -1, 0}, {1, 1, 0}, {-1, 1, 0}});
  const size_t uv = b.addFloats({0, 1, 1, 1, 1, 0, 0, 0}, "VEC2");
  const size_t idx = b.addUint16({0, 1, 2, 0, 2, 3}, "SCALAR");
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}, {"TEXCOORD_0", uv}}},
                                                                 {"indices", idx}, {"material", 0}}})}}});
  b.doc["nodes"] = Json::array({{{"mesh", 0}}});
  b.doc["images"] = Json::array({{{"uri", "tex.png"}}});
  b.doc["samplers"] = Json::array({{{"magFilter", 9728}, {"minFilter", 9728}}});
  b.doc["textures"] = Json::array({{{"source", 0}, {"sampler", 0}}});
  b.doc["extensionsUsed"] = {"KHR_materials_unlit"};
  b.doc["materials"] = Json::array({material});
  const std::string model = dir + "/quad.gltf";
  std::ofstream(model) << gltfText(b.doc, b.bin);
  std::vector<std::string> args = {"render", model, "--view", "front", "--size", "160x160", "--out", dir + "/q.png"};
  args.insert(args.end(), extra.begin(), extra.end());
  const ProcessResult r = runSkinview(args);
  ASSERT_EQ(r.exitCode, 0) << r.err;
  auto png = skinview::image::readPng(dir + "/q.png");
  ASSERT_TRUE(png) << png.error();
  const skinview::image::Rgba8Image& img = png->image;
  const uint8_t* corner = img.pixels.data();
  std::vector<size_t> seen(texels.size(), 0);
  size_t quad = 0;
  for (size_t p = 0; p < img.pixels.size(); p += 4) {
    const uint8_t* px = img.pixels.data() + p;
    if (std::equal(px, px + 3, corner)) continue;  // the background
    ++quad;
    size_t match = texels.size();
    for (size_t t = 0; t < texels.size(); ++t) {
      if (std::abs(px[0] - texels[t][0]) <= 2 && std::abs(px[1] - texels[t][1]) <= 2 && std::abs(px[2] - texels[t][2]) <= 2) match = t;
    }
    ASSERT_LT(match, texels.size()) << "pixel " << p / 4 << ": " << int(px[0]) << " " << int(px[1]) << " " << int(px[2]);
    ++seen[match];
  }
  EXPECT_GT(quad, img.pixels.size() / 4 / 10) << "the quad covers part of the picture";
  for (size_t t = 0; t < texels.size(); ++t) EXPECT_GT(seen[t], quad / 8) << "texel " << t;
  std::stringstream bytes;
  bytes << std::ifstream(dir + "/q.png", std::ios::binary).rdbuf();
  EXPECT_NE(bytes.str().find("sRGB"), std::string::npos) << "an sRGB chunk";
}

// The colour pipeline end to end, under KHR_materials_unlit: texels are
// decoded to linear, the result encoded to sRGB before the PNG.
TEST(GltfCli, AnUnlitTextureComesOutAsItsOwnSrgbBytes) {
  const nlohmann::json unlit = {{"pbrMetallicRoughness", {{"baseColorTexture", {{"index", 0}}}}},
                                {"extensions", {{"KHR_materials_unlit", nlohmann::json::object()}}}};
  expectQuadShowsItsTexels(freshOutputDir("gltf_unlit_srgb_cli"), unlit);
}

// The emissive texture on the vs_1_1 path: a black base colour (the shader's
// light multiplies 0) and emissiveFactor 1, so the emission alone shows, in
// both colour modes (added linear, or as its sRGB value in D3D9's
// display-space sum: the same bytes either way).
TEST(GltfCli, AnEmissiveTextureShowsOnTheVsPathInBothColourModes) {
  const nlohmann::json glowing = {{"pbrMetallicRoughness", {{"baseColorFactor", {0, 0, 0, 1}}}},
                                  {"emissiveFactor", {1, 1, 1}},
                                  {"emissiveTexture", {{"index", 0}}}};
  std::string dir;
  for (const char* mode : {"d3d9", "linear"}) {
    SCOPED_TRACE(mode);
    dir = freshOutputDir(std::string("gltf_emissive_vs_") + mode);
    expectQuadShowsItsTexels(dir, glowing, {"--skinning", "gpu", "--vs-colour", mode});
  }
  const ProcessResult info = runSkinview({"info", dir + "/quad.gltf"});
  ASSERT_EQ(info.exitCode, 0) << info.err;
  EXPECT_CONTAINS(info.out, "base colour (0, 0, 0, 1), no texture, emissive (1, 1, 1) x texture 0 'tex.png'\n");
}

// The vs_1_1 path's two colour modes: D3D9's display-space arithmetic by
// default, or the linear one; both draw CesiumMan, differently where its
// texture meets the shader's light. A word that is neither is a usage error.
TEST(GltfCli, VsColourModesBothRenderAndDiffer) {
  const std::string dir = freshOutputDir("gltf_vs_colour_cli");
  const std::string model = sharedModel("CesiumMan/CesiumMan.gltf");
  for (const char* mode : {"d3d9", "linear"}) {
    const ProcessResult r = runSkinview({"render", model, "--skinning", "gpu", "--vs-colour", mode, "--size", "120x90",
                                         "--out", dir + "/" + mode + ".png"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
  }
  auto d3d9 = skinview::image::readPng(dir + "/d3d9.png"), linear = skinview::image::readPng(dir + "/linear.png");
  ASSERT_TRUE(d3d9 && linear);
  EXPECT_NE(d3d9->image.pixels, linear->image.pixels);
  const ProcessResult bad = runSkinview({"render", model, "--vs-colour", "gamma", "--out", dir + "/x.png"});
  EXPECT_EQ(bad.exitCode, 2);
  EXPECT_CONTAINS(bad.err, "--vs-colour: gamma not in {d3d9,linear}");
}

}  // namespace
