#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <utility>

#include "tests/support/procedural_mesh.hpp"

using namespace skinview;

TEST(StaticArmMesh, IsAClosedManifoldWithOutwardNormals) {
  scene::Mesh mesh = scene::makeStaticArmMesh();
  ASSERT_GT(mesh.vertices.size(), 100u);
  ASSERT_EQ(mesh.indices.size() % 3, 0u);
  // Closed and consistently wound: every directed edge appears once, and its
  // reverse appears once.
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    for (int k = 0; k < 3; ++k) {
      uint32_t a = mesh.indices[t + static_cast<size_t>(k)], b = mesh.indices[t + static_cast<size_t>((k + 1) % 3)];
      ASSERT_LT(a, mesh.vertices.size());
      ++edges[{a, b}];
    }
  }
  for (const auto& [edge, count] : edges) {
    ASSERT_EQ(count, 1) << edge.first << "->" << edge.second;
    ASSERT_EQ(edges.count({edge.second, edge.first}), 1u) << "open edge " << edge.first << "->" << edge.second;
  }
  // Face normals agree with the vertex normals (counter-clockwise = outward).
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    const auto& a = mesh.vertices[mesh.indices[t]];
    const auto& b = mesh.vertices[mesh.indices[t + 1]];
    const auto& c = mesh.vertices[mesh.indices[t + 2]];
    glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    if (glm::length(face) < 1e-9f) continue;
    EXPECT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f) << "triangle " << t / 3;
  }
  for (const auto& v : mesh.vertices) EXPECT_NEAR(glm::length(v.normal), 1.0f, 1e-4f);
}

TEST(StaticArmMesh, IsDeterministicAndHasTheDocumentedShape) {
  scene::Mesh a = scene::makeStaticArmMesh();
  scene::Mesh b = scene::makeStaticArmMesh();
  ASSERT_EQ(a.vertices.size(), b.vertices.size());
  EXPECT_EQ(0, std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(scene::MeshVertex)));
  scene::Bounds bounds = a.bounds();
  // Upper arm along +x to about 1, forearm up +y to about 0.9, radius about 0.15.
  EXPECT_NEAR(bounds.max.x, 1.12f, 0.05f);
  EXPECT_NEAR(bounds.max.y, 0.9f + 0.08f, 0.05f);
  EXPECT_NEAR(bounds.min.x, -0.15f, 0.02f);
}

TEST(SweptTube, RejectsDegenerateInputWithAnEmptyMesh) {
  scene::TubeSample one[] = {{{0, 0, 0}, 1.0f}};
  EXPECT_TRUE(scene::makeSweptTube(one, 8, 2).vertices.empty());
  scene::TubeSample two[] = {{{0, 0, 0}, 1.0f}, {{0, 1, 0}, 1.0f}};
  EXPECT_TRUE(scene::makeSweptTube(two, 2, 2).vertices.empty());
  EXPECT_EQ(scene::makeSweptTube(two, 8, 0).vertices.size(), 2u + 2u * 8u);
}
