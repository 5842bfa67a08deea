// Skins as glTF 2.0 defines them (3.7.3), each on a document the test writes
// with positions derived by hand: the skinned mesh node's own transform and
// its parents are ignored; skin.skeleton changes nothing; joints may lie
// outside the scene; a node that is not a joint may sit inside the joint
// hierarchy; one mesh may be drawn by many nodes, each with its own skin;
// rigid meshes under joints follow them; CUBICSPLINE rotations are
// normalised after interpolation. (No inverse binds, and joints shared by two
// skins: gltf_features_test.cpp.)
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/scene/skinned_runtime.hpp"
#include "tests/model/gltf_small_documents.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::testing::gltf {
namespace {

// The triangle skinned to one joint, weight 1: JOINTS_0 and WEIGHTS_0 of
// three vertices, all joint `joint` of the skin.
Json skinnedTriangle(Builder& b, uint8_t joint = 0) {
  const size_t pos = b.addPositions(kTriangle);
  const size_t j = b.addUint8({joint, 0, 0, 0, joint, 0, 0, 0, joint, 0, 0, 0}, "VEC4");
  const size_t w = b.addFloats({1, 0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0}, "VEC4");
  return {{"attributes", {{"POSITION", pos}, {"JOINTS_0", j}, {"WEIGHTS_0", w}}}};
}

TEST(GltfSkins, TheSkinnedMeshNodesOwnTransformAndParentsAreIgnored) {
  // joint (translated (0, 3, 0)) and a parent node turned 90 degrees about z
  // and translated (10, 0, 0) holding the mesh node, itself translated
  // (5, 0, 0): only the joint moves the vertices (glTF 2.0, 3.7.3.1).
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "joint"}, {"translation", {0, 3, 0}}},
                                {{"name", "holder"}, {"translation", {10, 0, 0}},
                                 {"rotation", {0, 0, 0.70710678, 0.70710678}}, {"children", {2}}}});
  b.doc["skins"] = Json::array({{{"joints", {0}}}});
  addMeshNode(b, skinnedTriangle(b), {{"skin", 0}, {"translation", {5, 0, 0}}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<glm::vec3> p = posedPositions(*m);
  ASSERT_EQ(p.size(), 3u);
  for (size_t v = 0; v < 3; ++v) EXPECT_LT(maxDiff(p[v], glm::dvec3(kTriangle[v]) + glm::dvec3(0, 3, 0)), 1e-6) << v;
}

TEST(GltfSkins, SkinSkeletonChangesNoJointTransform) {
  // skin.skeleton names a node translated (7, 7, 7) that is not an ancestor
  // of anything: the positions are the joint's alone, with or without it.
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "joint"}, {"translation", {1, 0, 0}}}, {{"name", "elsewhere"}, {"translation", {7, 7, 7}}}});
  b.doc["skins"] = Json::array({{{"joints", {0}}}});
  addMeshNode(b, skinnedTriangle(b), {{"skin", 0}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1, 2}}}});
  auto without = load(b);
  b.doc["skins"][0]["skeleton"] = 1;
  auto with = load(b);
  ASSERT_TRUE(without && with);
  EXPECT_EQ(posedPositions(*with), posedPositions(*without));
  EXPECT_LT(maxDiff(posedPositions(*with)[2], {1, 1, 0}), 1e-6);
}

TEST(GltfSkins, JointsOutsideTheSceneSkinButAreNotDrawn) {
  // The scene holds the mesh node alone; its skin's joint is a child of a
  // root translated (0, 0, 2) that the scene does not list, and carries a
  // rigid mesh of its own that must not be drawn.
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "outside root"}, {"translation", {0, 0, 2}}, {"children", {1}}},
                                {{"name", "joint"}, {"translation", {1, 0, 0}}, {"mesh", 1}}});
  b.doc["skins"] = Json::array({{{"joints", {1}}}});
  addMeshNode(b, skinnedTriangle(b), {{"skin", 0}});                // mesh 0, node 2
  b.doc["meshes"].push_back({{"primitives", Json::array({{{"attributes", {{"POSITION", b.addPositions(kTriangle)}}}}})}});
  b.doc["scenes"] = Json::array({{{"nodes", {2}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  EXPECT_EQ(m->mesh.vertices.size(), 3u) << "the joint's own mesh is outside the scene";
  const std::vector<glm::vec3> p = posedPositions(*m);
  for (size_t v = 0; v < 3; ++v) EXPECT_LT(maxDiff(p[v], glm::dvec3(kTriangle[v]) + glm::dvec3(1, 0, 2)), 1e-6) << v;
  EXPECT_CONTAINS(allNotes(*m), "skins[0]: joints outside the scene (nodes 1) are imported to skin with, not drawn");
}

TEST(GltfSkins, ANonJointNodeInsideTheJointHierarchyMovesTheJointsBelowIt) {
  // j0 (origin) -> plain (translated (0, 2, 0), turned 90 degrees about z,
  // not a joint) -> j1 (translated (1, 0, 0)). j1's world matrix is
  // T(0, 2, 0) R90 T(1, 0, 0): it sits at (0, 3, 0), turned; with an
  // identity inverse bind, vertex (1, 0, 0) goes to (0, 3, 0) + R90 (1, 0, 0)
  // = (0, 4, 0).
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "j0"}, {"children", {1}}},
                                {{"name", "plain"}, {"translation", {0, 2, 0}}, {"rotation", {0, 0, 0.70710678, 0.70710678}},
                                 {"children", {2}}},
                                {{"name", "j1"}, {"translation", {1, 0, 0}}}});
  b.doc["skins"] = Json::array({{{"joints", {0, 2}}}});
  addMeshNode(b, skinnedTriangle(b, 1), {{"skin", 0}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 3}}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<glm::vec3> p = posedPositions(*m);
  EXPECT_LT(maxDiff(p[0], {0, 3, 0}), 1e-6);
  EXPECT_LT(maxDiff(p[1], {0, 4, 0}), 1e-6);
  EXPECT_LT(maxDiff(p[2], {-1, 3, 0}), 1e-6);
}

TEST(GltfSkins, OneMeshDrawnByManyNodesEachSkinnedByItsOwnSkin) {
  // As RecursiveSkeletons does: 24 nodes draw mesh 0, node k with skin k,
  // whose one joint is translated (k, 2k, 0). Each copy follows its own joint.
  constexpr int kCopies = 24;
  Builder b;
  Json roots = Json::array();
  for (int k = 0; k < kCopies; ++k) {
    b.doc["nodes"].push_back({{"name", "joint" + std::to_string(k)}, {"translation", {k, 2 * k, 0}}});
    roots.push_back(k);
  }
  const Json primitive = skinnedTriangle(b);
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({primitive})}}});
  for (int k = 0; k < kCopies; ++k) {
    b.doc["skins"].push_back({{"joints", {k}}});
    b.doc["nodes"].push_back({{"name", "copy" + std::to_string(k)}, {"mesh", 0}, {"skin", k}});
    roots.push_back(kCopies + k);
  }
  b.doc["scenes"] = Json::array({{{"nodes", roots}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<glm::vec3> p = posedPositions(*m);
  ASSERT_EQ(p.size(), 3u * kCopies);
  for (int k = 0; k < kCopies; ++k) {
    for (size_t v = 0; v < 3; ++v) {
      EXPECT_LT(maxDiff(p[3 * static_cast<size_t>(k) + v], glm::dvec3(kTriangle[v]) + glm::dvec3(k, 2 * k, 0)), 1e-6)
          << "copy " << k << " vertex " << v;
    }
  }
}

TEST(GltfSkins, ARigidMeshUnderAJointFollowsItsAnimation) {
  // An unskinned mesh node, child of a joint animated from (0, 0, 0) to
  // (0, 4, 0) over 2 s: at t = 0.5 the mesh is up by 1, as the joint.
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "joint"}, {"children", {1}}}});
  addMeshNode(b, {{"attributes", {{"POSITION", b.addPositions(kTriangle)}}}}, {{"name", "prop"}, {"translation", {0, 0, 1}}});
  b.doc["scenes"] = Json::array({{{"nodes", {0}}}});
  const size_t times = b.addFloats({0, 2}, "SCALAR");
  const size_t values = b.addFloats({0, 0, 0, 0, 4, 0}, "VEC3");
  b.doc["animations"] = Json::array({{{"samplers", Json::array({{{"input", times}, {"output", values}}})},
                                      {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<glm::vec3> p = posedPositions(*m, 0, 0.5f);
  for (size_t v = 0; v < 3; ++v) EXPECT_LT(maxDiff(p[v], glm::dvec3(kTriangle[v]) + glm::dvec3(0, 1, 1)), 1e-6) << v;
}

TEST(GltfSkins, CubicSplineRotationsAreNormalisedAfterInterpolation) {
  // Two keys, identity and 90 degrees about z, with zero tangents: halfway
  // the Hermite blend of the two quaternions has length about 0.92, not 1.
  // Normalised, it is a rotation: the skinned triangle keeps its shape.
  Builder b;
  b.doc["nodes"] = Json::array({{{"name", "joint"}}});
  b.doc["skins"] = Json::array({{{"joints", {0}}}});
  addMeshNode(b, skinnedTriangle(b), {{"skin", 0}});
  b.doc["scenes"] = Json::array({{{"nodes", {0, 1}}}});
  const float s = 0.70710678f;
  const size_t times = b.addFloats({0, 1}, "SCALAR");
  const size_t values = b.addFloats({0, 0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0,    // key 0: in, value, out
                                     0, 0, 0, 0, 0, 0, s, s, 0, 0, 0, 0},   // key 1
                                    "VEC4");
  b.doc["animations"] = Json::array(
      {{{"samplers", Json::array({{{"input", times}, {"output", values}, {"interpolation", "CUBICSPLINE"}}})},
        {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "rotation"}}}}})}}});
  auto m = load(b);
  ASSERT_TRUE(m) << m.error();
  const std::vector<glm::vec3> p = posedPositions(*m, 0, 0.5f);
  ASSERT_EQ(p.size(), 3u);
  EXPECT_NEAR(glm::length(p[1] - p[0]), 1.0, 1e-6);
  EXPECT_NEAR(glm::length(p[2] - p[0]), 1.0, 1e-6);
  EXPECT_NEAR(glm::length(p[1] - p[2]), std::sqrt(2.0), 1e-6);
  // Halfway between 0 and 90 degrees by the symmetric spline: 45 degrees.
  EXPECT_LT(maxDiff(p[1], {std::cos(glm::radians(45.0)), std::sin(glm::radians(45.0)), 0}), 1e-5);
}

}  // namespace
}  // namespace skinview::testing::gltf
