// Morph targets of glTF files built by the test (glTF 2.0, 3.7.2.2: the bind
// pose is morphed first, then skinned): animated weights (LINEAR, STEP,
// CUBICSPLINE), default weights from the node or the mesh, sparse and dense
// deltas, normals, one set per mesh instance, the target limit, what is noted.
// Expected positions come from the numbers written into each document.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/skin/skinning.hpp"
#include "tests/model/gltf_small_documents.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::testing::gltf {
namespace {

// ---- morph targets (glTF 2.0, 3.7.2.2: morphed first, then skinned) ----

// A triangle with one target moving every vertex by (0, 0, 1), its weight
// animated LINEAR from 0 at t=0 to 1 at t=1 (or as `weightKeys` says).
Builder morphTriangle(const std::string& interpolation = "LINEAR", std::vector<float> times = {0, 1},
                      std::vector<float> weightKeys = {0, 1}) {
  Builder b;
  const size_t pos = b.addPositions(kTriangle);
  const size_t delta = b.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", pos}}},
                                                                 {"targets", Json::array({{{"POSITION", delta}}})}}})},
                                  {"extras", {{"targetNames", {"lift"}}}}}});
  b.doc["nodes"] = Json::array({{{"name", "face"}, {"mesh", 0}}});
  const size_t input = b.addFloats(times, "SCALAR");
  const size_t output = b.addFloats(weightKeys, "SCALAR");
  b.doc["animations"] = Json::array(
      {{{"name", "morph"},
        {"samplers", Json::array({{{"input", input}, {"output", output}, {"interpolation", interpolation}}})},
        {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "weights"}}}}})}}});
  return b;
}

TEST(GltfFeatures, MorphTargetsMoveTheVerticesByTheirAnimatedWeights) {
  auto m = load(morphTriangle());
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->morphs.size(), 1u);
  const scene::MorphSet& set = m->morphs[0];
  EXPECT_EQ(set.name, "face");
  EXPECT_EQ(set.firstVertex, 0u);
  EXPECT_EQ(set.vertexCount, 3u);
  ASSERT_EQ(set.targets.size(), 1u);
  EXPECT_EQ(set.targets[0].name, "lift");
  EXPECT_TRUE(set.targets[0].normals.empty()) << "no NORMAL deltas in the file";
  EXPECT_EQ(set.weights, std::vector<float>{0.0f});
  ASSERT_EQ(m->animations.size(), 1u);
  ASSERT_EQ(m->animations[0].morphTracks.size(), 1u);
  EXPECT_EQ(allNotes(*m).find("morph"), std::string::npos) << allNotes(*m);
  for (const float t : {0.0f, 0.25f, 0.5f, 1.0f, 2.0f}) {
    const std::vector<glm::vec3> p = posedPositions(*m, 0, t);
    ASSERT_EQ(p.size(), 3u);
    const double w = std::min(1.0, static_cast<double>(t));
    for (size_t v = 0; v < 3; ++v) {
      EXPECT_LT(maxDiff(p[v], glm::dvec3(kTriangle[v]) + glm::dvec3(0, 0, w)), 1e-6) << "t " << t << " vertex " << v;
    }
  }
  // The bind pose has the default weight, 0.
  EXPECT_LT(maxDiff(posedPositions(*m)[1], glm::dvec3(kTriangle[1])), 1e-7);
}

TEST(GltfFeatures, MorphDefaultWeightsComeFromTheNodeElseTheMesh) {
  Builder b = morphTriangle();
  b.doc.erase("animations");
  b.doc["meshes"][0]["weights"] = {0.25};
  auto fromMesh = load(b);
  ASSERT_TRUE(fromMesh) << fromMesh.error();
  EXPECT_LT(maxDiff(posedPositions(*fromMesh)[0], {0, 0, 0.25}), 1e-7);
  b.doc["nodes"][0]["weights"] = {0.75};
  auto fromNode = load(b);
  ASSERT_TRUE(fromNode) << fromNode.error();
  EXPECT_LT(maxDiff(posedPositions(*fromNode)[0], {0, 0, 0.75}), 1e-7);
}

TEST(GltfFeatures, StepAndCubicSplineMorphWeights) {
  // STEP: 0.2 from t=0, 0.8 from t=1.
  auto step = load(morphTriangle("STEP", {0, 1}, {0.2f, 0.8f}));
  ASSERT_TRUE(step) << step.error();
  EXPECT_LT(maxDiff(posedPositions(*step, 0, 0.99f)[0], {0, 0, 0.2}), 1e-6);
  EXPECT_LT(maxDiff(posedPositions(*step, 0, 1.0f)[0], {0, 0, 0.8}), 1e-6);
  // CUBICSPLINE (in-tangent, value, out-tangent per key): keys at t=0 (value
  // 0, out-tangent 1) and t=2 (value 2, in-tangent 1): with dt = 2 the
  // spline is w(s) = 2 s, s = t / 2, a straight line: w(t) = t.
  auto cubic = load(morphTriangle("CUBICSPLINE", {0, 2}, {0, 0, 1, 1, 2, 0}));
  ASSERT_TRUE(cubic) << cubic.error();
  EXPECT_LT(maxDiff(posedPositions(*cubic, 0, 0.5f)[2], {0, 1, 0.5}), 1e-5);
  EXPECT_LT(maxDiff(posedPositions(*cubic, 0, 1.5f)[2], {0, 1, 1.5}), 1e-5);
  // Zero tangents: w(s) = 2 (-2 s^3 + 3 s^2); at t = 0.5 (s = 0.25): 0.3125.
  auto flat = load(morphTriangle("CUBICSPLINE", {0, 2}, {0, 0, 0, 0, 2, 0}));
  ASSERT_TRUE(flat) << flat.error();
  EXPECT_LT(maxDiff(posedPositions(*flat, 0, 0.5f)[0], {0, 0, 0.3125}), 1e-5);
}

TEST(GltfFeatures, SparseAndDenseMorphTargetsGiveIdenticalVertices) {
  // Target 0 moves vertex 1 by (4, 5, 6) and no other: once dense, once as a
  // sparse accessor without a buffer view (zeros, then the sparse values).
  Builder dense = morphTriangle();
  Builder sparse = morphTriangle();
  for (Builder* b : {&dense, &sparse}) b->doc["meshes"][0]["weights"] = {0.5};
  const size_t d = dense.addFloats({0, 0, 0, 4, 5, 6, 0, 0, 0}, "VEC3");
  dense.doc["meshes"][0]["primitives"][0]["targets"][0]["POSITION"] = d;
  const std::vector<uint16_t> indices = {1};
  const std::vector<float> values = {4, 5, 6};
  const size_t iv = sparse.addView(indices.data(), 2);
  const size_t vv = sparse.addView(values.data(), 12);
  sparse.doc["accessors"].push_back({{"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                                     {"sparse", {{"count", 1},
                                                 {"indices", {{"bufferView", iv}, {"componentType", 5123}}},
                                                 {"values", {{"bufferView", vv}}}}}});
  sparse.doc["meshes"][0]["primitives"][0]["targets"][0]["POSITION"] = sparse.doc["accessors"].size() - 1;
  auto a = load(dense), b = load(sparse);
  ASSERT_TRUE(a) << a.error();
  ASSERT_TRUE(b) << b.error();
  for (const float t : {0.0f, 0.3f, 1.0f}) {
    const std::vector<glm::vec3> pa = posedPositions(*a, 0, t), pb = posedPositions(*b, 0, t);
    EXPECT_EQ(pa, pb) << "t " << t;
  }
  EXPECT_EQ(a->morphs[0].targets[0].positions, b->morphs[0].targets[0].positions);
  EXPECT_LT(maxDiff(posedPositions(*a, 0, 0.5f)[1], {3, 2.5, 3}), 1e-6);
}

TEST(GltfFeatures, MorphsApplyBeforeTheSkinAndMoveNormals) {
  // A skinned triangle under one joint turned 90 degrees about z, weight 1;
  // its target adds (1, 0, 0) to every position and (0, 0, 1) to every
  // normal (file normals +y). Morph first: the joint turns p + (1, 0, 0), so
  // vertex 0 goes to R (1, 0, 0) = (0, 1, 0); skinning first would give (1, 0, 0).
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "joint"}, {"rotation", {0, 0, 0.70710678, 0.70710678}}}});
  b.doc["skins"] = Json::array({{{"joints", {0}}}});
  const size_t pos = b.addPositions(kTriangle);
  const size_t nrm = b.addFloats({0, 1, 0, 0, 1, 0, 0, 1, 0}, "VEC3");
  const size_t j = b.addUint8({0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0}, "VEC4");
  const size_t w = b.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  const size_t dp = b.addFloats({1, 0, 0, 1, 0, 0, 1, 0, 0}, "VEC3");
  const size_t dn = b.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1}, "VEC3");
  addMeshNode(b,
              {{"attributes", {{"POSITION", pos}, {"NORMAL", nrm}, {"JOINTS_0", j}, {"WEIGHTS_0", w}}},
               {"targets", Json::array({{{"POSITION", dp}, {"NORMAL", dn}}})}},
              {{"skin", 0}, {"weights", {1.0}}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  auto runtime = scene::buildSkinnedRuntime(*m);
  ASSERT_TRUE(runtime) << runtime.error();
  auto posed = scene::poseReference(*runtime, std::nullopt, 0.0f);
  ASSERT_TRUE(posed) << posed.error();
  EXPECT_LT(maxDiff(posed->positions[0], {0, 1, 0}), 1e-6);
  EXPECT_LT(maxDiff(posed->positions[1], {0, 2, 0}), 1e-6);
  EXPECT_LT(maxDiff(posed->positions[2], {-1, 1, 0}), 1e-6);
  // Normal (0, 1, 1) / sqrt 2 turned: (-1, 0, 1) / sqrt 2.
  EXPECT_LT(maxDiff(posed->normals[0], glm::dvec3(-1, 0, 1) / std::sqrt(2.0)), 1e-6);
  // The fast path morphs the same way.
  scene::MorphedBind bind(*runtime);
  ASSERT_TRUE(bind.apply({}));
  auto palette = scene::samplePalette(*runtime, std::nullopt, 0.0f);
  ASSERT_TRUE(palette);
  std::vector<glm::vec3> fast(3), fastNormals(3);
  ASSERT_TRUE(skin::skinFast(bind.skinningInput(), *palette, false, {fast, fastNormals}));
  for (size_t v = 0; v < 3; ++v) {
    EXPECT_LT(glm::length(fast[v] - posed->positions[v]), 1e-6f) << v;
    EXPECT_LT(glm::length(fastNormals[v] - posed->normals[v]), 1e-6f) << v;
  }
}

TEST(GltfFeatures, EachMeshInstanceGetsItsOwnMorphSetAndWeights) {
  // One morphed mesh used by two nodes with different weights.
  Builder b = morphTriangle();
  b.doc.erase("animations");
  b.doc["nodes"] = Json::array({{{"name", "left"}, {"mesh", 0}, {"weights", {0.5}}, {"translation", {-2, 0, 0}}},
                                {{"name", "right"}, {"mesh", 0}, {"weights", {1.0}}, {"translation", {2, 0, 0}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  ASSERT_EQ(m->morphs.size(), 2u);
  EXPECT_EQ(m->morphs[0].name, "left");
  EXPECT_EQ(m->morphs[1].firstVertex, 3u);
  const std::vector<glm::vec3> p = posedPositions(*m);
  ASSERT_EQ(p.size(), 6u);
  EXPECT_LT(maxDiff(p[0], {-2, 0, 0.5}), 1e-6);
  EXPECT_LT(maxDiff(p[3], {2, 0, 1}), 1e-6);
}

TEST(GltfFeatures, MorphTargetLimitAndStrayWeightsChannels) {
  // 1025 targets (all the same accessor) are over kMaxMorphTargets.
  Builder many = morphTriangle();
  many.doc.erase("animations");
  Json targets = Json::array();
  for (uint32_t t = 0; t <= scene::kMaxMorphTargets; ++t) targets.push_back(many.doc["meshes"][0]["primitives"][0]["targets"][0]);
  many.doc["meshes"][0]["primitives"][0]["targets"] = targets;
  many.doc["meshes"][0].erase("extras");
  auto refused = load(many);
  ASSERT_FALSE(refused);
  EXPECT_CONTAINS(refused.error(), "meshes[0]: 1025 morph targets is over the limit of 1024");
  // A weights channel on a node whose mesh has no targets is noted, not applied.
  Builder stray = morphTriangle();
  stray.doc["meshes"][0]["primitives"][0].erase("targets");
  auto noted = load(stray);
  ASSERT_TRUE(noted) << noted.error();
  EXPECT_TRUE(noted->morphs.empty());
  EXPECT_CONTAINS(allNotes(*noted), "node 0 has no morph targets in the scene; its weights channel is ignored");
}

TEST(GltfFeatures, TangentAndOtherMorphDeltasAreNoted) {
  Builder b = morphTriangle();
  const size_t tangent = b.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1}, "VEC4");
  b.doc["meshes"][0]["primitives"][0]["targets"][0]["TANGENT"] = tangent;
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  EXPECT_CONTAINS(allNotes(*m), "TANGENT morph deltas are not used: skinview draws no normal maps");
}


}  // namespace
}  // namespace skinview::testing::gltf
