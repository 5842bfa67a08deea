// The glTF loader on files this test writes: a small valid skinned triangle
// (it loads, skins as worked out by hand, and loads the same from .gltf and
// .glb), a few mapping rules on variants of it, and broken files, each of
// which must fail with an error naming the file and the glTF element at fault.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/model/gltf_test_support.hpp"
#include "tests/model/model_compare.hpp"

namespace skinview::model {
namespace {

using namespace skinview::testing::gltf;  // NOLINT: test helpers

// The base document: a triangle skinned to two joints.
//   nodes: 0 "mesh" (mesh 0, skin 0), 1 "root" (child 2), 2 "tip" (translation (0, 1, 0)).
//   scene 0: nodes [0, 1].
//   accessors: 0 indices (u16 0, 1, 2), 1 POSITION (0,0,0) (1,0,0) (0,2,0),
//   2 JOINTS_0 (u8) (0,0,0,0) (0,1,0,0) (1,0,0,0), 3 WEIGHTS_0 (1,0,0,0) (0.5,0.5,0,0) (1,0,0,0),
//   4 inverse binds: identity, translation (0, -1, 0) (tip's bind is at (0, 1, 0)),
//   5 times 0, 1, 6 tip rotations: identity, 90 degrees about z.
//   animation 0 "bend": tip rotation, LINEAR. material 0 "paint": factor (0.5, 0.25, 1, 1).
struct Base {
  Builder b;
  size_t indices = 0, positions = 0, joints = 0, weights = 0, inverseBinds = 0, times = 0, rotations = 0;
};

Base makeBase() {
  Base base;
  Builder& b = base.b;
  base.indices = b.addUint16({0, 1, 2}, "SCALAR");
  base.positions = b.addPositions({{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 2.0f, 0.0f}});
  base.joints = b.addUint8({0, 0, 0, 0, 0, 1, 0, 0, 1, 0, 0, 0}, "VEC4");
  base.weights = b.addFloats({1, 0, 0, 0, 0.5f, 0.5f, 0, 0, 1, 0, 0, 0}, "VEC4");
  base.inverseBinds = b.addFloats({1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0,  0, 1,  //
                                   1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, -1, 0, 1},
                                  "MAT4");
  base.times = b.addFloats({0.0f, 1.0f}, "SCALAR");
  const float h = std::sqrt(0.5f);
  base.rotations = b.addFloats({0, 0, 0, 1, 0, 0, h, h}, "VEC4");
  Json& d = b.doc;
  d["scene"] = 0;
  d["scenes"] = Json::array({{{"nodes", {0, 1}}}});
  d["nodes"] = Json::array({{{"name", "mesh"}, {"mesh", 0}, {"skin", 0}},
                            {{"name", "root"}, {"children", {2}}},
                            {{"name", "tip"}, {"translation", {0.0, 1.0, 0.0}}}});
  d["meshes"] = Json::array(
      {{{"name", "triangle"},
        {"primitives",
         Json::array(
             {{{"attributes", {{"POSITION", base.positions}, {"JOINTS_0", base.joints}, {"WEIGHTS_0", base.weights}}},
               {"indices", base.indices},
               {"material", 0}}})}}});
  d["skins"] = Json::array({{{"joints", {1, 2}}, {"inverseBindMatrices", base.inverseBinds}}});
  d["animations"] = Json::array(
      {{{"name", "bend"},
        {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 2}, {"path", "rotation"}}}}})},
        {"samplers",
         Json::array({{{"input", base.times}, {"output", base.rotations}, {"interpolation", "LINEAR"}}})}}});
  d["materials"] =
      Json::array({{{"name", "paint"}, {"pbrMetallicRoughness", {{"baseColorFactor", {0.5, 0.25, 1.0, 1.0}}}}}});
  return base;
}

std::filesystem::path writeGltf(const std::filesystem::path& dir, const std::string& name, const Builder& b) {
  const std::filesystem::path path = dir / name;
  writeText(path, gltfText(b.doc, b.bin));
  return path;
}

// ---- the valid base ----

TEST(GltfBase, LoadsAndSkinsAsWorkedOutByHand) {
  const Base base = makeBase();
  const auto path = writeGltf(freshDir(), "triangle.gltf", base.b);
  Result<scene::SkinnedModel> model = loadGltfModel(path);
  ASSERT_TRUE(model) << model.error();
  ASSERT_EQ(model->skeleton.bones.size(), 3u);
  for (const char* name : {"mesh", "root", "tip"}) EXPECT_TRUE(boneIndex(*model, name)) << name;
  const uint32_t root = boneIndex(*model, "root").value_or(0);
  EXPECT_EQ(model->skeleton.bones[boneIndex(*model, "tip").value_or(0)].parent, static_cast<int32_t>(root));
  ASSERT_EQ(model->mesh.vertices.size(), 3u);
  EXPECT_EQ(model->mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
  EXPECT_EQ(model->mesh.vertices[2].position, glm::vec3(0.0f, 2.0f, 0.0f));
  // Vertex 1: half root, half tip, through palette entries naming those bones.
  std::map<std::string, float> influences;
  for (size_t k = 0; k < model->mesh.influences; ++k) {
    const float w = model->mesh.weightsOf(1)[k];
    if (w != 0.0f) influences[paletteBoneName(*model, model->mesh.jointsOf(1)[k])] += w;
  }
  EXPECT_EQ(influences, (std::map<std::string, float>{{"root", 0.5f}, {"tip", 0.5f}}));
  ASSERT_EQ(model->materials.materials.size(), 1u);
  EXPECT_EQ(model->materials.materials[0].baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  ASSERT_EQ(model->animations.size(), 1u);
  EXPECT_EQ(model->animations[0].name, "bend");

  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  ASSERT_TRUE(runtime) << runtime.error();
  // tip turns about z by 90 t degrees around its origin (0, 1, 0); palette 1 =
  // T(0, 1, 0) R(90 t) T(0, -1, 0). Vertex 2 (0, 2, 0), all tip: (-sin a, 1 + cos a, 0).
  // Vertex 1 (1, 0, 0), half each: 0.5 (1, 0, 0) + 0.5 (R (1, -1, 0) + (0, 1, 0))
  //   = 0.5 (1, 0, 0) + 0.5 (cos a + sin a, 1 + sin a - cos a, 0). Vertex 0 stays.
  for (float t : {0.0f, 0.5f, 1.0f, 2.0f}) {
    Result<scene::PosedMesh> posed = scene::poseReference(*runtime, 0, t);
    ASSERT_TRUE(posed) << posed.error();
    const double a = std::min(double{t}, 1.0) * 3.14159265358979323846 / 2.0;
    const glm::dvec3 v1 = 0.5 * glm::dvec3(1.0, 0.0, 0.0) +
                          0.5 * glm::dvec3(std::cos(a) + std::sin(a), 1.0 + std::sin(a) - std::cos(a), 0.0);
    EXPECT_LT(maxDiff(posed->positions[0], glm::dvec3(0.0)), 1e-6) << "t " << t;
    EXPECT_LT(maxDiff(posed->positions[1], v1), 1e-5) << "t " << t;
    EXPECT_LT(maxDiff(posed->positions[2], glm::dvec3(-std::sin(a), 1.0 + std::cos(a), 0.0)), 1e-5) << "t " << t;
  }
}

// The same data as .gltf and as .glb (and as .glb content in a file named
// .gltf: the loader decides by the content) loads to the same model.
TEST(GltfBase, GlbRoundTrip) {
  const Base base = makeBase();
  const auto dir = freshDir();
  std::filesystem::create_directories(dir / "gltf");
  std::filesystem::create_directories(dir / "glb");
  std::filesystem::create_directories(dir / "renamed");
  const auto gltfPath = writeGltf(dir / "gltf", "triangle.gltf", base.b);
  const std::vector<uint8_t> glb = glbBytes(base.b.doc, base.b.bin);
  writeBytes(dir / "glb" / "triangle.glb", glb);
  writeBytes(dir / "renamed" / "triangle.gltf", glb);

  Result<scene::SkinnedModel> a = loadGltfModel(gltfPath);
  ASSERT_TRUE(a) << a.error();
  for (const auto& other : {dir / "glb" / "triangle.glb", dir / "renamed" / "triangle.gltf"}) {
    SCOPED_TRACE(other.string());
    Result<scene::SkinnedModel> b = loadGltfModel(other);
    ASSERT_TRUE(b) << b.error();
    EXPECT_EQ(skinview::testing::compareModels(*a, *b), "");
    ASSERT_EQ(a->palette.size(), b->palette.size());
    for (size_t e = 0; e < a->palette.size(); ++e) {
      EXPECT_EQ(a->palette[e].bone, b->palette[e].bone);
      EXPECT_EQ(a->palette[e].inverseBind, b->palette[e].inverseBind);
    }
    ASSERT_EQ(a->materials.materials.size(), b->materials.materials.size());
    EXPECT_EQ(a->materials.materials[0].baseColorFactor, b->materials.materials[0].baseColorFactor);
    ASSERT_EQ(a->mesh.submeshes.size(), b->mesh.submeshes.size());
    EXPECT_EQ(a->importNotes.size(), b->importNotes.size());
  }
}

// ---- mapping rules on variants ----

// A mesh used by two nodes is appended twice, each copy following its node.
TEST(GltfMapping, MeshUsedByTwoNodesIsAppendedTwice) {
  Builder b;
  b.addUint16({0, 1, 2}, "SCALAR");
  b.addPositions({{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
  b.doc["nodes"] = Json::array({{{"name", "left"}, {"mesh", 0}, {"translation", {-2.0, 0.0, 0.0}}},
                                {{"name", "right"}, {"mesh", 0}, {"translation", {2.0, 0.0, 0.0}}}});
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", 1}}}, {"indices", 0}}})}}});
  const auto path = writeGltf(freshDir(), "twice.gltf", b);
  Result<scene::SkinnedModel> model = loadGltfModel(path);
  ASSERT_TRUE(model) << model.error();
  ASSERT_EQ(model->mesh.vertices.size(), 6u);
  ASSERT_EQ(model->mesh.indices.size(), 6u);
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
  ASSERT_TRUE(runtime) << runtime.error();
  Result<scene::PosedMesh> posed = scene::poseReference(*runtime, std::nullopt, 0.0f);
  ASSERT_TRUE(posed) << posed.error();
  // Each copy's vertices sit at its node's translation plus the mesh positions.
  std::vector<std::string> owners;
  for (size_t v = 0; v < 6; ++v) {
    const std::string owner = paletteBoneName(*model, model->mesh.jointsOf(v)[0]);
    owners.push_back(owner);
    const double dx = owner == "left" ? -2.0 : 2.0;
    const glm::vec3& p = model->mesh.vertices[v].position;
    EXPECT_LT(maxDiff(posed->positions[v], glm::dvec3(double{p.x} + dx, double{p.y}, double{p.z})), 1e-6) << v;
  }
  EXPECT_EQ(std::count(owners.begin(), owners.end(), "left"), 3);
  EXPECT_EQ(std::count(owners.begin(), owners.end(), "right"), 3);
}

// Eight influences (JOINTS_0/1, WEIGHTS_0/1) are all kept. Vertex 0 has
// weights 0.05 0.3 0.02 0.2 | 0.16 0.03 0.1 0.14 on joints j0..j7 (sum 1).
TEST(GltfMapping, KeepsAllEightInfluences) {
  Builder b;
  b.addUint16({0, 1, 2}, "SCALAR");
  b.addPositions({{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}});
  const size_t j0 = b.addUint8({0, 1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  const size_t j1 = b.addUint8({4, 5, 6, 7, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  const size_t w0 = b.addFloats({0.05f, 0.3f, 0.02f, 0.2f, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  const size_t w1 = b.addFloats({0.16f, 0.03f, 0.1f, 0.14f, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  Json joints = Json::array();
  Json nodes = Json::array({{{"name", "mesh"}, {"mesh", 0}, {"skin", 0}}});
  Json rootNodes = Json::array({0});
  std::vector<float> inverseBinds;
  for (int j = 0; j < 8; ++j) {
    nodes.push_back({{"name", "j" + std::to_string(j)}});
    joints.push_back(j + 1);
    rootNodes.push_back(j + 1);
    inverseBinds.insert(inverseBinds.end(), {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1});
  }
  const size_t ibm = b.addFloats(inverseBinds, "MAT4");
  b.doc["scenes"] = Json::array({{{"nodes", rootNodes}}});
  b.doc["nodes"] = nodes;
  b.doc["skins"] = Json::array({{{"joints", joints}, {"inverseBindMatrices", ibm}}});
  b.doc["meshes"] = Json::array(
      {{{"primitives",
         Json::array({{{"attributes",
                        {{"POSITION", 1}, {"JOINTS_0", j0}, {"JOINTS_1", j1}, {"WEIGHTS_0", w0}, {"WEIGHTS_1", w1}}},
                       {"indices", 0}}})}}});
  const auto path = writeGltf(freshDir(), "eight.gltf", b);
  Result<scene::SkinnedModel> model = loadGltfModel(path);
  ASSERT_TRUE(model) << model.error();
  ASSERT_EQ(model->mesh.vertices.size(), 3u);
  std::map<std::string, double> got;
  for (size_t k = 0; k < model->mesh.influences; ++k) {
    const float w = model->mesh.weightsOf(0)[k];
    if (w != 0.0f) got[paletteBoneName(*model, model->mesh.jointsOf(0)[k])] += double{w};
  }
  const std::map<std::string, double> want{{"j0", 0.05}, {"j1", 0.3},  {"j2", 0.02}, {"j3", 0.2},
                                           {"j4", 0.16}, {"j5", 0.03}, {"j6", 0.1},  {"j7", 0.14}};
  ASSERT_EQ(got.size(), want.size()) << allNotes(*model);
  for (const auto& [joint, w] : want) {
    ASSERT_TRUE(got.count(joint)) << joint;
    EXPECT_NEAR(got[joint], w, 1e-7) << joint;
  }
  // Vertices 1 and 2 follow j0 alone.
  for (size_t v = 1; v < 3; ++v) {
    double sum = 0.0;
    for (size_t k = 0; k < model->mesh.influences; ++k) {
      const float w = model->mesh.weightsOf(v)[k];
      if (w != 0.0f) {
        EXPECT_EQ(paletteBoneName(*model, model->mesh.jointsOf(v)[k]), "j0");
        sum += double{w};
      }
    }
    EXPECT_NEAR(sum, 1.0, 1e-6);
  }
  EXPECT_EQ(allNotes(*model).find("influences"), std::string::npos) << "nothing was dropped";
}

// ---- files that are not glTF at all ----

void expectFailureNaming(const std::filesystem::path& path, const std::vector<std::string>& elements = {}) {
  Result<scene::SkinnedModel> r = loadGltfModel(path);
  ASSERT_FALSE(r) << path << " loaded";
  EXPECT_CONTAINS(r.error(), path.filename().string());
  if (!elements.empty()) {
    const bool named = std::any_of(elements.begin(), elements.end(),
                                   [&](const std::string& e) { return r.error().find(e) != std::string::npos; });
    EXPECT_TRUE(named) << "expected one of {" << [&] {
      std::string s;
      for (const std::string& e : elements) s += "\"" + e + "\" ";
      return s;
    }() << "} in:\n" << r.error();
  }
}

TEST(GltfFileErrors, MissingFile) { expectFailureNaming(freshDir() / "nothere.gltf"); }

TEST(GltfFileErrors, TextThatIsNotJson) {
  const auto path = freshDir() / "notes.gltf";
  writeText(path, "This is not a glTF file,\njust some words.\n");
  expectFailureNaming(path);
}

TEST(GltfFileErrors, EmptyFile) {
  const auto path = freshDir() / "empty.gltf";
  writeText(path, "");
  expectFailureNaming(path);
}

TEST(GltfFileErrors, JsonThatIsNotGltf) {
  const auto dir = freshDir();
  const auto object = dir / "settings.gltf";
  writeText(object, R"({"name": "not a model", "values": [1, 2, 3]})");
  expectFailureNaming(object, {"asset"});
  const auto array = dir / "list.gltf";
  writeText(array, "[1, 2, 3]");
  expectFailureNaming(array);
}

TEST(GltfFileErrors, TruncatedGlb) {
  const Base base = makeBase();
  const std::vector<uint8_t> glb = glbBytes(base.b.doc, base.b.bin);
  const auto dir = freshDir();
  // The whole file loads; every cut of it fails: inside the header, inside the
  // JSON chunk, and inside the BIN chunk (the last 16 bytes are the tip's
  // second rotation key).
  writeBytes(dir / "whole.glb", glb);
  Result<scene::SkinnedModel> whole = loadGltfModel(dir / "whole.glb");
  ASSERT_TRUE(whole) << whole.error();
  for (size_t size : {size_t{0}, size_t{7}, size_t{12}, size_t{30}, glb.size() / 2, glb.size() - 16, glb.size() - 1}) {
    SCOPED_TRACE("cut to " + std::to_string(size) + " of " + std::to_string(glb.size()) + " bytes");
    const auto path = dir / ("cut" + std::to_string(size) + ".glb");
    writeBytes(path, std::span<const uint8_t>(glb.data(), size));
    expectFailureNaming(path);
  }
}

// ---- broken documents: variants of the base ----

struct BrokenCase {
  std::string name;
  std::function<void(Base&)> change;
  std::vector<std::string> elements;  // the message names one of these
};

void PrintTo(const BrokenCase& c, std::ostream* os) { *os << c.name; }

class GltfBrokenDocument : public ::testing::TestWithParam<BrokenCase> {};

TEST_P(GltfBrokenDocument, FailsNamingTheFileAndTheElement) {
  const BrokenCase& c = GetParam();
  Base base = makeBase();
  c.change(base);
  const auto dir = freshDir();
  const auto path = writeGltf(dir, c.name + ".gltf", base.b);
  expectFailureNaming(path, c.elements);
  // The same document as .glb fails the same way.
  const auto glbPath = dir / (c.name + ".glb");
  writeBytes(glbPath, glbBytes(base.b.doc, base.b.bin));
  expectFailureNaming(glbPath, c.elements);
}

std::string bracket(const char* array, size_t index) { return std::string(array) + "[" + std::to_string(index) + "]"; }

INSTANTIATE_TEST_SUITE_P(
    Cases, GltfBrokenDocument,
    ::testing::Values(
        // The buffer ends 16 bytes before the last bufferView (the rotations) does.
        BrokenCase{"BufferShorterThanItsBufferView",
                   [](Base& b) { b.b.bin.resize(b.b.bin.size() - 16); },
                   {bracket("bufferViews", 6)}},
        // WEIGHTS_0 (3 x 16 bytes) starting 16 bytes into its 48-byte view.
        BrokenCase{"AccessorOutOfItsBufferView",
                   [](Base& b) { b.b.doc["accessors"][b.weights]["byteOffset"] = 16; },
                   {bracket("accessors", 3)}},
        // Three positions as 3 x VEC3 would fit: the type is what is wrong.
        BrokenCase{"PositionAsVec2",
                   [](Base& b) {
                     Json& a = b.b.doc["accessors"][b.positions];
                     a["type"] = "VEC2";
                     a["min"] = {0.0, 0.0};
                     a["max"] = {1.0, 2.0};
                   },
                   {bracket("accessors", 1), "POSITION"}},
        BrokenCase{"IndexPastTheVertices",
                   [](Base& b) { b.b.poke<uint16_t>(b.b.dataOffset(b.indices) + 4, 3); },
                   {bracket("accessors", 0), "indices"}},
        // Vertex 2's first joint (weight 1) is 2; skins[0] has two joints.
        BrokenCase{"JointPastTheSkinJoints",
                   [](Base& b) { b.b.poke<uint8_t>(b.b.dataOffset(b.joints) + 8, 2); },
                   {bracket("accessors", 2), "JOINTS_0", bracket("skins", 0)}},
        BrokenCase{"SkinJointNodeMissing",
                   [](Base& b) {
                     b.b.doc["skins"][0]["joints"] = {1, 7};
                   },
                   {bracket("skins", 0)}},
        BrokenCase{"RequiredExtension",
                   [](Base& b) {
                     b.b.doc["extensionsUsed"] = {"EXT_mesh_gpu_instancing"};
                     b.b.doc["extensionsRequired"] = {"EXT_mesh_gpu_instancing"};
                   },
                   {"EXT_mesh_gpu_instancing"}},
        // More indices and counts the header promises to check before use.
        BrokenCase{"AccessorBufferViewMissing",
                   [](Base& b) { b.b.doc["accessors"][b.positions]["bufferView"] = 42; },
                   {bracket("accessors", 1)}},
        BrokenCase{"AccessorCountPastItsBufferView",
                   [](Base& b) { b.b.doc["accessors"][b.inverseBinds]["count"] = 3; },
                   {bracket("accessors", 4), bracket("skins", 0)}},
        BrokenCase{"NodeMeshMissing", [](Base& b) { b.b.doc["nodes"][0]["mesh"] = 5; }, {bracket("nodes", 0)}},
        BrokenCase{"ChannelNodeMissing",
                   [](Base& b) { b.b.doc["animations"][0]["channels"][0]["target"]["node"] = 9; },
                   {bracket("animations", 0)}},
        BrokenCase{"SamplerOutputTooShort",
                   [](Base& b) { b.b.doc["accessors"][b.rotations]["count"] = 1; },
                   {bracket("animations", 0), bracket("accessors", 6)}},
        BrokenCase{"InverseBindsFewerThanJoints",
                   [](Base& b) { b.b.doc["accessors"][b.inverseBinds]["count"] = 1; },
                   {bracket("skins", 0), bracket("accessors", 4)}},
        BrokenCase{"NodeIsItsOwnChild", [](Base& b) { b.b.doc["nodes"][2]["children"] = {2}; }, {bracket("nodes", 2)}},
        BrokenCase{"SceneMissing", [](Base& b) { b.b.doc["scene"] = 3; }, {"scene"}}),
    [](const ::testing::TestParamInfo<BrokenCase>& param) { return param.param.name; });

}  // namespace
}  // namespace skinview::model
