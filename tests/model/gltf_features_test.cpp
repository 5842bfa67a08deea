// glTF features the shared models do not exercise, each on a small document
// built by the test (tests/model/gltf_test_support.hpp): several skins,
// skins without inverse binds, any number of influences, all-zero weights,
// sparse accessors, KHR_mesh_quantization, byte strides, strips and fans,
// vertex colours, matrix nodes, rigid mesh nodes, ignored mesh-node
// transforms (morph targets: gltf_morph_test.cpp; materials and textures:
// gltf_material_features_test.cpp). Expected values come from the numbers written
// into each document, not from the loader.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/skin/skinning.hpp"
#include "tests/model/gltf_ribbon_model.hpp"
#include "tests/model/gltf_small_documents.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::testing::gltf {
namespace {

using model::loadGltfModel;

TEST(GltfFeatures, TwoSkinsShareAJointWithDifferentInverseBinds) {
  // Node 0 is the joint of both skins, translated by (0, 2, 0). Skin 0's
  // inverse bind is the identity, skin 1's translates by (5, 0, 0). Mesh 0
  // (skin 0) moves by (0, 2, 0), mesh 1 (skin 1) by (5, 2, 0).
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "joint"}, {"translation", {0, 2, 0}}}});
  const glm::mat4 shift = glm::translate(glm::mat4(1.0f), glm::vec3(5, 0, 0));
  std::vector<float> ibm0(16), ibm1(16);
  for (int i = 0; i < 16; ++i) {
    ibm0[static_cast<size_t>(i)] = glm::mat4(1.0f)[i / 4][i % 4];
    ibm1[static_cast<size_t>(i)] = shift[i / 4][i % 4];
  }
  b.doc["skins"] = Json::array({{{"joints", {0}}, {"inverseBindMatrices", b.addFloats(ibm0, "MAT4")}},
                                {{"joints", {0}}, {"inverseBindMatrices", b.addFloats(ibm1, "MAT4")}}});
  for (int s = 0; s < 2; ++s) {
    const size_t pos = b.addPositions(kTriangle);
    const size_t joints = b.addUint8({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
    const size_t weights = b.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
    addMeshNode(b, {{"attributes", {{"POSITION", pos}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}}, {{"skin", s}});
  }
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1, 2}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->palette.size(), 2u) << "one joint, two inverse binds: two entries";
  const std::vector<glm::vec3> p = posedPositions(*m);
  ASSERT_EQ(p.size(), 6u);
  for (size_t v = 0; v < 3; ++v) {
    EXPECT_LT(maxDiff(p[v], glm::dvec3(kTriangle[v]) + glm::dvec3(0, 2, 0)), 1e-6) << v;
    EXPECT_LT(maxDiff(p[3 + v], glm::dvec3(kTriangle[v]) + glm::dvec3(5, 2, 0)), 1e-6) << v;
  }
}

TEST(GltfFeatures, SkinWithoutInverseBindsUsesIdentityAndJointsWithoutACommonRoot) {
  // Two root joints, (1, 0, 0) and (0, 0, 3); vertex 0 follows joint A,
  // vertex 1 joint B, vertex 2 half each. The skinned mesh node's own
  // translation (100, 0, 0) must be ignored.
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "A"}, {"translation", {1, 0, 0}}}, {{"name", "B"}, {"translation", {0, 0, 3}}}});
  b.doc["skins"] = Json::array({{{"joints", {0, 1}}}});
  const size_t pos = b.addPositions(kTriangle);
  const size_t joints = b.addUint8({0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0}, "VEC4");
  const size_t weights = b.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 0.5f, 0.5f, 0, 0}, "VEC4");
  addMeshNode(b, {{"attributes", {{"POSITION", pos}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}},
              {{"skin", 0}, {"translation", {100, 0, 0}}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1, 2}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<glm::vec3> p = posedPositions(*m);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_LT(maxDiff(p[0], {1, 0, 0}), 1e-6);
  EXPECT_LT(maxDiff(p[1], {1, 0, 3}), 1e-6);
  EXPECT_LT(maxDiff(p[2], {0.5, 1, 1.5}), 1e-6);
}

TEST(GltfFeatures, EveryInfluenceOfEveryJointsSetIsKept) {
  // Eight influences on vertex 0: weights 0.3 0.05 0.2 0.05 | 0.1 0.15 0.1 0.05
  // on joints 0..7 (sum 1). All are kept, largest first (ties in the order
  // read): j0 0.3, j2 0.2, j5 0.15, j4 0.1, j6 0.1, j1 0.05, j3 0.05, j7 0.05.
  Builder b;
  for (int j = 0; j < 8; ++j) b.doc["nodes"].push_back({{"name", "j" + std::to_string(j)}});
  b.doc["skins"] = Json::array({{{"joints", {0, 1, 2, 3, 4, 5, 6, 7}}}});
  const size_t pos = b.addPositions(kTriangle);
  const size_t j0 = b.addUint8({0, 1, 2, 3, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  const size_t w0 = b.addFloats({0.3f, 0.05f, 0.2f, 0.05f, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  const size_t j1 = b.addUint8({4, 5, 6, 7, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  const size_t w1 = b.addFloats({0.1f, 0.15f, 0.1f, 0.05f, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  addMeshNode(b, {{"attributes",
                   {{"POSITION", pos}, {"JOINTS_0", j0}, {"WEIGHTS_0", w0}, {"JOINTS_1", j1}, {"WEIGHTS_1", w1}}}},
              {{"skin", 0}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1, 2, 3, 4, 5, 6, 7, 8}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->mesh.influences, 8u);
  const char* names[8] = {"j0", "j2", "j5", "j4", "j6", "j1", "j3", "j7"};
  const float expected[8] = {0.3f, 0.2f, 0.15f, 0.1f, 0.1f, 0.05f, 0.05f, 0.05f};
  for (size_t i = 0; i < 8; ++i) {
    EXPECT_EQ(paletteBoneName(*m, m->mesh.jointsOf(0)[i]), names[i]) << i;
    EXPECT_EQ(m->mesh.weightsOf(0)[i], expected[i]) << i;
  }
  // Vertices 1 and 2 have one influence; their other seven slots are empty.
  for (size_t i = 1; i < 8; ++i) EXPECT_EQ(m->mesh.weightsOf(1)[i], 0.0f);
  EXPECT_EQ(allNotes(*m).find("influences"), std::string::npos) << allNotes(*m);
}

// Every joint moved by its own translation, inverse binds the identity: the
// palette entry of joint j is a translation by t_j, so a vertex goes to
// p + sum_j w_j t_j. Twelve influences (three sets) of distinct weights on
// vertex 0, so that the ninth to twelfth change where it goes.
TEST(GltfFeatures, TwelveInfluencesSkinTheVertexExactlyOnBothCpuSkinners) {
  Builder b;
  std::vector<glm::dvec3> offsets;
  Json joints = Json::array();
  for (int j = 0; j < 12; ++j) {
    const glm::dvec3 t(j + 1, 0.5 * j, -0.25 * j * j);
    offsets.push_back(t);
    b.doc["nodes"].push_back({{"name", "j" + std::to_string(j)}, {"translation", {t.x, t.y, t.z}}});
    joints.push_back(j);
  }
  b.doc["skins"] = Json::array({{{"joints", joints}}});
  const size_t pos = b.addPositions(kTriangle);
  // Vertex 0: weight (j + 1) / 78 on joint j (1 + ... + 12 = 78); vertices 1
  // and 2 follow j0 and j11 alone.
  std::vector<float> w[3];
  std::vector<uint8_t> jt[3];
  for (int set = 0; set < 3; ++set) {
    for (int k = 0; k < 4; ++k) {
      const int j = 4 * set + k;
      jt[set].push_back(static_cast<uint8_t>(j));
      w[set].push_back(static_cast<float>(j + 1) / 78.0f);
    }
    jt[set].insert(jt[set].end(), {0, 0, 0, 0, 11, 0, 0, 0});
    const float one = set == 0 ? 1.0f : 0.0f;
    w[set].insert(w[set].end(), {one, 0, 0, 0, one, 0, 0, 0});
  }
  Json attributes = {{"POSITION", pos}};
  for (int set = 0; set < 3; ++set) {
    attributes["JOINTS_" + std::to_string(set)] = b.addUint8(jt[set], "VEC4");
    attributes["WEIGHTS_" + std::to_string(set)] = b.addFloats(w[set], "VEC4");
  }
  addMeshNode(b, {{"attributes", attributes}}, {{"skin", 0}});
  Json roots = Json::array();
  for (int n = 0; n < 13; ++n) roots.push_back(n);
  b.doc["scenes"] = Json::array({{{"nodes", roots}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m->mesh.influences, 12u);
  glm::dvec3 want0(kTriangle[0]);
  double sum = 0.0;
  for (int j = 0; j < 12; ++j) sum += static_cast<double>(static_cast<float>(j + 1) / 78.0f);
  for (int j = 0; j < 12; ++j) {
    // The loader renormalises the float weights' sum (1 within 1e-5: kept as it is).
    want0 += static_cast<double>(static_cast<float>(j + 1) / 78.0f) * offsets[static_cast<size_t>(j)];
  }
  ASSERT_NEAR(sum, 1.0, 1e-5);
  const std::vector<glm::vec3> p = posedPositions(*m);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_LT(maxDiff(p[0], want0), 1e-5);
  EXPECT_LT(maxDiff(p[1], glm::dvec3(kTriangle[1]) + offsets[0]), 1e-6);
  EXPECT_LT(maxDiff(p[2], glm::dvec3(kTriangle[2]) + offsets[11]), 1e-6);
  // Keeping only four would put vertex 0 visibly elsewhere.
  auto runtime = scene::buildSkinnedRuntime(*m);
  ASSERT_TRUE(runtime) << runtime.error();
  const scene::LimitedInfluences four = scene::limitInfluences(*runtime, 4);
  EXPECT_EQ(four.reducedVertices, 1u);
  EXPECT_EQ(four.mostBefore, 12u);
  auto reduced = scene::poseReference(four.runtime, std::nullopt, 0.0f);
  ASSERT_TRUE(reduced) << reduced.error();
  EXPECT_GT(maxDiff(reduced->positions[0], want0), 0.5);
  // The fast skinner agrees with the reference at twelve influences.
  std::vector<glm::vec3> fast(runtime->vertexCount());
  auto palette = scene::samplePalette(*runtime, std::nullopt, 0.0f);
  ASSERT_TRUE(palette) << palette.error();
  skin::SkinningInput positionsOnly = runtime->skinningInput();
  positionsOnly.normals = {};
  const Result<void> skinned = skin::skinFast(positionsOnly, *palette, false, {fast, {}});
  ASSERT_TRUE(skinned) << skinned.error();
  for (size_t v = 0; v < 3; ++v) EXPECT_LT(maxDiff(fast[v], glm::dvec3(p[v])), 1e-5) << v;
}

// The ribbon (gltf_ribbon_model.hpp) at the end of its bend, eight
// influences on every vertex: positions derived here from the chain's
// rotations, sum_j w_j G_j B_j^-1 p in double, against both CPU skinners.
TEST(GltfFeatures, EightInfluenceRibbonPosesAsTheChainDerivedByHand) {
  constexpr uint32_t kJoints = 8;
  const Builder b = makeRibbonGltf(kJoints, 17, 20.0f);
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m->mesh.influences, kJoints);
  auto runtime = scene::buildSkinnedRuntime(*m);
  ASSERT_TRUE(runtime) << runtime.error();
  ASSERT_EQ(runtime->animations.size(), 1u);
  auto posed = scene::poseReference(*runtime, 0, 1.0f);
  ASSERT_TRUE(posed) << posed.error();

  const double spacing = 1.0 / kJoints;
  const glm::dmat4 turn = glm::rotate(glm::dmat4(1.0), glm::radians(20.0), glm::dvec3(0, 0, 1));
  std::vector<glm::dmat4> global(kJoints);
  for (uint32_t j = 0; j < kJoints; ++j) {
    const glm::dmat4 local = (j == 0 ? glm::dmat4(1.0) : glm::translate(glm::dmat4(1.0), glm::dvec3(0, spacing, 0))) * turn;
    global[j] = j == 0 ? local : global[j - 1] * local;
  }
  size_t checked = 0;
  for (size_t v = 0; v < m->mesh.vertices.size(); ++v) {
    const glm::dvec4 p(glm::dvec3(m->mesh.vertices[v].position), 1.0);
    glm::dvec3 want(0.0);
    for (uint32_t k = 0; k < m->mesh.influences; ++k) {
      const double w = static_cast<double>(m->mesh.weightsOf(v)[k]);
      if (w == 0.0) continue;
      const uint32_t j = static_cast<uint32_t>(std::stoi(paletteBoneName(*m, m->mesh.jointsOf(v)[k]).substr(1)));
      const glm::dmat4 inverseBind = glm::translate(glm::dmat4(1.0), glm::dvec3(0, -spacing * j, 0));
      want += w * glm::dvec3(global[j] * inverseBind * p);
    }
    EXPECT_LT(maxDiff(posed->positions[v], want), 1e-6) << "vertex " << v;
    ++checked;
  }
  EXPECT_EQ(checked, 34u);
  // The top vertex moved far: the bend is real, not the bind pose.
  EXPECT_GT(glm::length(posed->positions.back() - m->mesh.vertices.back().position), 0.3f);
  // The fast skinner agrees at eight influences.
  auto palette = scene::samplePalette(*runtime, 0, 1.0f);
  ASSERT_TRUE(palette) << palette.error();
  std::vector<glm::vec3> fast(runtime->vertexCount()), fastNormals(runtime->vertexCount());
  ASSERT_TRUE(skin::skinFast(runtime->skinningInput(), *palette, false, {fast, fastNormals}));
  for (size_t v = 0; v < fast.size(); ++v) {
    EXPECT_LT(glm::length(fast[v] - posed->positions[v]), 1e-5f) << v;
    EXPECT_LT(glm::length(fastNormals[v] - posed->normals[v]), 1e-5f) << v;
  }
}

TEST(GltfFeatures, InfluencesBeyondTheLimitKeepTheLargestRenormalisedWithANote) {
  // Nine sets: 36 influences on vertex 0, weight (j + 1) / 666 on joint j. The
  // 32 largest (j4..j35) are kept and renormalised to sum to 1.
  Builder b;
  Json joints = Json::array();
  for (int j = 0; j < 36; ++j) {
    b.doc["nodes"].push_back({{"name", "j" + std::to_string(j)}});
    joints.push_back(j);
  }
  b.doc["skins"] = Json::array({{{"joints", joints}}});
  const size_t pos = b.addPositions(kTriangle);
  Json attributes = {{"POSITION", pos}};
  for (int set = 0; set < 9; ++set) {
    std::vector<uint8_t> jt;
    std::vector<float> w;
    for (int k = 0; k < 4; ++k) {
      jt.push_back(static_cast<uint8_t>(4 * set + k));
      w.push_back(static_cast<float>(4 * set + k + 1) / 666.0f);
    }
    const float one = set == 0 ? 1.0f : 0.0f;
    jt.insert(jt.end(), {0, 0, 0, 0, 0, 0, 0, 0});
    w.insert(w.end(), {one, 0, 0, 0, one, 0, 0, 0});
    attributes["JOINTS_" + std::to_string(set)] = b.addUint8(jt, "VEC4");
    attributes["WEIGHTS_" + std::to_string(set)] = b.addFloats(w, "VEC4");
  }
  addMeshNode(b, {{"attributes", attributes}}, {{"skin", 0}});
  Json roots = Json::array();
  for (int n = 0; n < 37; ++n) roots.push_back(n);
  b.doc["scenes"] = Json::array({{{"nodes", roots}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->mesh.influences, scene::kMaxInfluences);
  double kept = 0.0;
  for (int j = 4; j < 36; ++j) kept += static_cast<double>(static_cast<float>(j + 1) / 666.0f);
  for (size_t i = 0; i < scene::kMaxInfluences; ++i) {
    const int j = 35 - static_cast<int>(i);
    EXPECT_EQ(paletteBoneName(*m, m->mesh.jointsOf(0)[i]), "j" + std::to_string(j)) << i;
    EXPECT_NEAR(m->mesh.weightsOf(0)[i], static_cast<double>(static_cast<float>(j + 1) / 666.0f) / kept, 1e-7) << i;
  }
  EXPECT_CONTAINS(allNotes(*m), "1 vertices had more than 32 influences (up to 36); the 32 largest were kept and renormalised");
  // keepWeights keeps the 32 largest as they are.
  auto raw = load(b, {.keepWeights = true});
  ASSERT_TRUE(raw) << raw.error();
  EXPECT_EQ(raw->mesh.weightsOf(0)[0], 36.0f / 666.0f);
}

TEST(GltfFeatures, AllZeroWeightsFollowTheMeshNode) {
  // A parent node at (0, 0, 7) holds the skinned mesh node; vertex 1 has all
  // weights zero and must follow the mesh node rigidly (its global transform,
  // (0, 0, 7)), while vertices 0 and 2 follow joint J at (2, 0, 0).
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "J"}, {"translation", {2, 0, 0}}}, {{"name", "holder"}, {"translation", {0, 0, 7}}, {"children", {2}}}});
  b.doc["skins"] = Json::array({{{"joints", {0}}}});
  const size_t pos = b.addPositions(kTriangle);
  const size_t joints = b.addUint8({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  const size_t weights = b.addFloats({1, 0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  addMeshNode(b, {{"attributes", {{"POSITION", pos}, {"JOINTS_0", joints}, {"WEIGHTS_0", weights}}}}, {{"skin", 0}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<glm::vec3> p = posedPositions(*m);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_LT(maxDiff(p[0], {2, 0, 0}), 1e-6);
  EXPECT_LT(maxDiff(p[1], {1, 0, 7}), 1e-6);
  EXPECT_LT(maxDiff(p[2], {2, 1, 0}), 1e-6);
  EXPECT_CONTAINS(allNotes(*m), "1 skinned vertices have all weights zero");
}

TEST(GltfFeatures, SparseAccessorReplacesChosenElements) {
  // POSITION: the base triangle, with a sparse override of element 1 -> (4, 5, 6).
  Builder b;
  const size_t pos = b.addPositions(kTriangle);
  const std::vector<uint16_t> indices = {1};
  const std::vector<float> values = {4, 5, 6};
  const size_t iv = b.addView(indices.data(), 2);
  const size_t vv = b.addView(values.data(), 12);
  b.doc["accessors"][pos]["sparse"] = {{"count", 1},
                                       {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
                                       {"values", {{"bufferView", vv}}}};
  b.doc["accessors"][pos]["max"] = {4, 5, 6};
  addMeshNode(b, {{"attributes", {{"POSITION", pos}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->mesh.vertices.size(), 3u);
  EXPECT_EQ(m->mesh.vertices[1].position, glm::vec3(4, 5, 6));
  EXPECT_EQ(m->mesh.vertices[2].position, glm::vec3(0, 1, 0));
}

TEST(GltfFeatures, MeshQuantizationAndInterleavedStride) {
  // KHR_mesh_quantization: SHORT positions (not normalised: values are units)
  // and normalised BYTE normals, interleaved in one view with byteStride 12:
  // x y z (3 shorts = 6 bytes), 2 bytes padding, nx ny nz (3 bytes), 1 byte.
  Builder b;
  std::vector<uint8_t> bytes(36, 0);
  const int16_t positions[3][3] = {{0, 0, 0}, {10, 0, 0}, {0, 20, 0}};
  for (size_t v = 0; v < 3; ++v) {
    std::memcpy(&bytes[v * 12], positions[v], 6);
    bytes[v * 12 + 8] = 0;
    bytes[v * 12 + 9] = 0;
    bytes[v * 12 + 10] = 127;  // +z, normalised: 127 / 127 = 1
  }
  const size_t view = b.addView(bytes.data(), bytes.size());
  b.doc["bufferViews"][view]["byteStride"] = 12;
  const size_t pos = b.addAccessor(view, 5122, 3, "VEC3");
  b.doc["accessors"][pos]["min"] = {0, 0, 0};
  b.doc["accessors"][pos]["max"] = {10, 20, 0};
  const size_t nrm = b.addAccessor(view, 5120, 3, "VEC3");
  b.doc["accessors"][nrm]["byteOffset"] = 8;
  b.doc["accessors"][nrm]["normalized"] = true;
  b.doc["extensionsUsed"] = {"KHR_mesh_quantization"};
  b.doc["extensionsRequired"] = {"KHR_mesh_quantization"};
  addMeshNode(b, {{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->mesh.vertices.size(), 3u);
  EXPECT_EQ(m->mesh.vertices[1].position, glm::vec3(10, 0, 0));
  EXPECT_EQ(m->mesh.vertices[2].position, glm::vec3(0, 20, 0));
  for (const scene::SkinnedVertex& v : m->mesh.vertices) EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
}

TEST(GltfFeatures, StripsAndFansBecomeListsPointsAreSkipped) {
  // Four vertices of a unit square: 0 (0,0) 1 (1,0) 2 (0,1) 3 (1,1).
  // Strip 0 1 2 3 -> (0 1 2), (1 3 2) (glTF 2.0 3.7.2.1: p_i = v_i, v_{i+1+i%2}, v_{i+2-i%2}).
  // Fan 0 1 3 2 -> (1 3 0), (3 2 0).
  Builder b;
  const std::vector<glm::vec3> square = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}};
  const size_t p1 = b.addPositions(square);
  addMeshNode(b, {{"attributes", {{"POSITION", p1}}}, {"mode", 5}});
  const size_t p2 = b.addPositions(square);
  const size_t fanIndices = b.addUint16({0, 1, 3, 2}, "SCALAR");
  addMeshNode(b, {{"attributes", {{"POSITION", p2}}}, {"indices", fanIndices}, {"mode", 6}});
  const size_t p3 = b.addPositions(square);
  addMeshNode(b, {{"attributes", {{"POSITION", p3}}}, {"mode", 0}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<uint32_t> expected = {0, 1, 2, 1, 3, 2, 4 + 1, 4 + 3, 4 + 0, 4 + 3, 4 + 2, 4 + 0};
  EXPECT_EQ(m->mesh.indices, expected);
  EXPECT_EQ(m->mesh.vertices.size(), 8u) << "the points primitive adds no vertices";
  EXPECT_CONTAINS(allNotes(*m), "mode 0 (points or lines) is not drawn");
  // Every triangle faces +z (counter-clockwise seen from +z), strips included.
  for (size_t t = 0; t < m->mesh.indices.size(); t += 3) {
    const glm::vec3 a = m->mesh.vertices[m->mesh.indices[t]].position;
    const glm::vec3 n = glm::cross(m->mesh.vertices[m->mesh.indices[t + 1]].position - a,
                                   m->mesh.vertices[m->mesh.indices[t + 2]].position - a);
    EXPECT_GT(n.z, 0.0f) << "triangle " << t / 3;
  }
  // No NORMAL: smooth normals from the faces, +z here, and one note for both.
  for (const scene::SkinnedVertex& v : m->mesh.vertices) EXPECT_NEAR(v.normal.z, 1.0f, 1e-6f);
  EXPECT_CONTAINS(allNotes(*m), "smooth normals were computed for 2 primitives without NORMAL "
                                "(meshes[0].primitives[0], meshes[1].primitives[0])");
}

// However many primitives lack NORMAL, one note says so: four named, the
// rest counted.
TEST(GltfFeatures, PrimitivesWithoutNormalsAreOneNote) {
  Builder b;
  for (int i = 0; i < 6; ++i) addMeshNode(b, {{"attributes", {{"POSITION", b.addPositions(kTriangle)}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  size_t notes = 0;
  for (const std::string& note : m->importNotes) notes += note.find("smooth normals") != std::string::npos;
  EXPECT_EQ(notes, 1u);
  EXPECT_CONTAINS(allNotes(*m), "smooth normals were computed for 6 primitives without NORMAL (meshes[0].primitives[0], "
                                "meshes[1].primitives[0], meshes[2].primitives[0], meshes[3].primitives[0] and 2 more)");
}

TEST(GltfFeatures, VertexColoursNormalisedBytes) {
  Builder b;
  const size_t pos = b.addPositions(kTriangle);
  const size_t color = b.addUint8({255, 0, 0, 0, 255, 51, 0, 0, 255}, "VEC3");
  b.doc["accessors"][color]["normalized"] = true;
  addMeshNode(b, {{"attributes", {{"POSITION", pos}, {"COLOR_0", color}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m->mesh.vertices[0].color, glm::vec4(1, 0, 0, 1));
  EXPECT_NEAR(m->mesh.vertices[1].color.b, 0.2f, 1e-6f);
  EXPECT_EQ(m->mesh.vertices[2].color.a, 1.0f);
}

TEST(GltfFeatures, RigidMeshUnderMatrixNodeFollowsItsParents) {
  // parent: matrix = translate (1, 2, 3) * rotate 90 degrees about z; child
  // mesh node: translation (1, 0, 0). The vertex (0, 1, 0) lands at
  // parent * child * p = T(1,2,3) * Rz90 * (1, 1, 0) = (1 - 1, 2 + 1, 3).
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "parent"}, {"matrix", {0, 1, 0, 0, -1, 0, 0, 0, 0, 0, 1, 0, 1, 2, 3, 1}}, {"children", {1}}}});
  const size_t pos = b.addPositions(kTriangle);
  addMeshNode(b, {{"attributes", {{"POSITION", pos}}}}, {{"translation", {1, 0, 0}}});
  b.doc["scenes"] = Json::array({{{"nodes", {0}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<glm::vec3> p = posedPositions(*m);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_LT(maxDiff(p[2], {0, 3, 3}), 1e-6);
  EXPECT_LT(maxDiff(p[0], {1, 3, 3}), 1e-6);
}

TEST(GltfFeatures, ShearedMatrixIsRefused) {
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "sheared"}, {"matrix", {1, 0, 0, 0, 0.5, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}}});
  const size_t pos = b.addPositions(kTriangle);
  addMeshNode(b, {{"attributes", {{"POSITION", pos}}}});
  auto m = load(b);
  ASSERT_FALSE(m);
  EXPECT_CONTAINS(m.error(), "nodes[0].matrix");
  EXPECT_CONTAINS(m.error(), "shear");
}

TEST(GltfFeatures, RigidNodeAnimationMovesItsMesh) {
  // A plain (unskinned) mesh node translated by a LINEAR channel from (0,0,0)
  // at t=0 to (0, 4, 0) at t=2: at t=0.5 the mesh is up by 1.
  Builder b;
  const size_t pos = b.addPositions(kTriangle);
  addMeshNode(b, {{"attributes", {{"POSITION", pos}}}}, {{"name", "box"}});
  const size_t times = b.addFloats({0, 2}, "SCALAR");
  const size_t values = b.addFloats({0, 0, 0, 0, 4, 0}, "VEC3");
  b.doc["animations"] = Json::array({{{"samplers", Json::array({{{"input", times}, {"output", values}}})},
                                      {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->animations.size(), 1u);
  EXPECT_EQ(m->animations[0].name, "animation 0");
  const std::vector<glm::vec3> p = posedPositions(*m, size_t{0}, 0.5f);
  ASSERT_EQ(p.size(), 3u);
  for (size_t v = 0; v < 3; ++v) EXPECT_LT(maxDiff(p[v], glm::dvec3(kTriangle[v]) + glm::dvec3(0, 1, 0)), 1e-6) << v;
}

TEST(GltfFeatures, GlbLoadsLikeGltf) {
  Builder b;
  const size_t pos = b.addPositions(kTriangle);
  const size_t idx = b.addUint16({0, 1, 2}, "SCALAR");
  addMeshNode(b, {{"attributes", {{"POSITION", pos}}}, {"indices", idx}});
  const std::filesystem::path dir = freshDir();
  writeBytes(dir / "doc.glb", glbBytes(b.doc, b.bin));
  auto m = loadGltfModel(dir / "doc.glb");
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->mesh.vertices.size(), 3u);
  EXPECT_EQ(m->mesh.vertices[1].position, glm::vec3(1, 0, 0));
  EXPECT_EQ(m->mesh.indices, (std::vector<uint32_t>{0, 1, 2}));
}

}  // namespace
}  // namespace skinview::testing::gltf

