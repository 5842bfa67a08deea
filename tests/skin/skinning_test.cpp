#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/skin/skinning.hpp"

using namespace skinview::skin;
using skinview::Result;

namespace {

struct Rig {
  uint32_t influences = 4;
  std::vector<glm::vec3> positions, normals;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  SkinningInput input() const { return {influences, joints, weights, positions, normals}; }
};

Rig randomRig(std::mt19937& rng, size_t vertices, uint32_t influences, uint16_t bones) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  Rig r;
  r.influences = influences;
  for (size_t v = 0; v < vertices; ++v) {
    r.positions.push_back({u(rng) * 2.0f, u(rng) * 2.0f, u(rng) * 2.0f});
    r.normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.0f, 0.0f, 1.5f)));
    float sum = 0.0f;
    std::vector<float> w(influences);
    for (float& x : w) sum += (x = u(rng) + 1.0f);
    for (uint32_t i = 0; i < influences; ++i) {
      r.joints.push_back(static_cast<uint16_t>(std::uniform_int_distribution<int>(0, bones - 1)(rng)));
      r.weights.push_back(w[i] / sum);
    }
  }
  return r;
}

std::vector<glm::mat4> randomPalette(std::mt19937& rng, uint16_t bones, bool scale) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<glm::mat4> p;
  for (uint16_t b = 0; b < bones; ++b) {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng)));
    m = glm::rotate(m, u(rng) * 3.0f, glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.01f)));
    if (scale) m = glm::scale(m, glm::vec3(1.0f) + 0.4f * glm::vec3(u(rng), u(rng), u(rng)));
    p.push_back(m);
  }
  return p;
}

}  // namespace

TEST(Skinning, IdentityPaletteReproducesTheInput) {
  std::mt19937 rng(7);
  Rig r = randomRig(rng, 100, 4, 5);
  std::vector<glm::mat4> palette(5, glm::mat4(1.0f));
  std::vector<glm::vec3> p(100), n(100);
  ASSERT_TRUE(skinReference(r.input(), palette, false, {p, n}));
  for (size_t v = 0; v < 100; ++v) {
    EXPECT_NEAR(glm::length(p[v] - r.positions[v]), 0.0f, 1e-6f);
    EXPECT_NEAR(glm::length(n[v] - r.normals[v]), 0.0f, 1e-6f);
  }
}

TEST(Skinning, ARigidVertexFollowsItsBoneExactly) {
  Rig r;
  r.influences = 1;
  r.positions = {{1.0f, 2.0f, 3.0f}};
  r.normals = {{0.0f, 0.0f, 1.0f}};
  r.joints = {1};
  r.weights = {1.0f};
  std::vector<glm::mat4> palette = {glm::mat4(1.0f), glm::rotate(glm::translate(glm::mat4(1.0f), {5, 0, 0}), glm::radians(90.0f), {1, 0, 0})};
  std::vector<glm::vec3> p(1), n(1);
  for (auto run : {skinReference, skinFast}) {
    ASSERT_TRUE(run(r.input(), palette, false, {p, n}));
    const glm::vec3 expected = glm::vec3(palette[1] * glm::vec4(1, 2, 3, 1));
    EXPECT_NEAR(glm::length(p[0] - expected), 0.0f, 1e-6f);
    EXPECT_NEAR(n[0].y, -1.0f, 1e-6f);  // +z rotated 90 degrees about x
  }
}

TEST(Skinning, AnElbowVertexHalfwayBetweenTwoBonesAtNinetyDegrees) {
  // Upper arm along +x from the origin to the elbow at (1,0,0); the forearm
  // turns 90 degrees about z at the elbow. A vertex on the elbow's surface at
  // (1, r, 0) weighted 0.5/0.5: the upper arm keeps it at (1, r, 0); the
  // forearm takes it to (1 - r, 0, 0) (rotating (0, r) by 90 degrees about the
  // elbow). The blend is the midpoint (1 - r/2, r/2, 0).
  const float r = 0.2f;
  glm::mat4 forearm = glm::translate(glm::mat4(1.0f), {1, 0, 0}) * glm::rotate(glm::mat4(1.0f), glm::radians(90.0f), {0, 0, 1}) *
                      glm::translate(glm::mat4(1.0f), {-1, 0, 0});
  std::vector<glm::mat4> palette = {glm::mat4(1.0f), forearm};
  Rig v;
  v.influences = 2;
  v.positions = {{1.0f, r, 0.0f}};
  v.joints = {0, 1};
  v.weights = {0.5f, 0.5f};
  std::vector<glm::vec3> p(1), none;
  for (auto run : {skinReference, skinFast}) {
    ASSERT_TRUE(run(v.input(), palette, false, {p, none}));
    EXPECT_NEAR(p[0].x, 1.0f - r / 2.0f, 1e-6f);
    EXPECT_NEAR(p[0].y, r / 2.0f, 1e-6f);
    EXPECT_NEAR(p[0].z, 0.0f, 1e-6f);
  }
}

TEST(Skinning, FastPathEqualsTheDoubleReferenceOnRandomRigs) {
  std::mt19937 rng(42);
  for (uint32_t influences : {1u, 2u, 3u, 4u, 6u}) {
    for (bool scale : {false, true}) {
      Rig r = randomRig(rng, 2000, influences, 40);
      std::vector<glm::mat4> palette = randomPalette(rng, 40, scale);
      ASSERT_EQ(paletteHasScale(palette), scale);
      std::vector<glm::vec3> pr(2000), nr(2000), pf(2000), nf(2000);
      ASSERT_TRUE(skinReference(r.input(), palette, scale, {pr, nr}));
      ASSERT_TRUE(skinFast(r.input(), palette, scale, {pf, nf}));
      const float size = 4.0f;  // the rig spans about [-2, 2]
      for (size_t v = 0; v < pr.size(); ++v) {
        ASSERT_LT(glm::length(pf[v] - pr[v]), 1e-5f * size) << "vertex " << v << " influences " << influences;
        ASSERT_LT(glm::length(nf[v] - nr[v]), 1e-5f) << "normal " << v;
      }
    }
  }
}

TEST(Skinning, NormalsUseTheInverseTransposeUnderScale) {
  // Scale x by 4: a surface x + y = 0 becomes 4x' ... its normal (1,1,0)/sqrt2
  // must become proportional to (1/4, 1, 0), not (4, 1, 0).
  std::vector<glm::mat4> palette = {glm::scale(glm::mat4(1.0f), {4.0f, 1.0f, 1.0f})};
  Rig r;
  r.influences = 1;
  r.positions = {{0, 0, 0}};
  r.normals = {glm::normalize(glm::vec3(1, 1, 0))};
  r.joints = {0};
  r.weights = {1.0f};
  std::vector<glm::vec3> p(1), n(1);
  ASSERT_TRUE(paletteHasScale(palette));
  ASSERT_TRUE(skinReference(r.input(), palette, true, {p, n}));
  const glm::vec3 expected = glm::normalize(glm::vec3(0.25f, 1.0f, 0.0f));
  EXPECT_NEAR(glm::length(n[0] - expected), 0.0f, 1e-6f);
}

TEST(SkinningValidation, BadInfluencesAreNamed) {
  Rig r;
  r.influences = 2;
  r.positions = {{0, 0, 0}, {1, 0, 0}};
  r.joints = {0, 1, 0, 9};
  r.weights = {0.5f, 0.5f, 0.5f, 0.5f};
  Result<void> range = validateInfluences(r.input(), 2);
  ASSERT_FALSE(range);
  EXPECT_NE(range.error().find("vertex 1, influence 1: bone index 9 is out of range"), std::string::npos)
      << range.error();
  r.joints = {0, 1, 0, 1};
  r.weights[2] = std::nanf("");
  Result<void> nan = validateInfluences(r.input(), 2);
  ASSERT_FALSE(nan);
  EXPECT_NE(nan.error().find("vertex 1, influence 0: the weight is not a finite number"), std::string::npos);
  r.weights[2] = -0.25f;
  Result<void> negative = validateInfluences(r.input(), 2);
  ASSERT_FALSE(negative);
  EXPECT_NE(negative.error().find("is negative"), std::string::npos);
  r.weights[2] = 0.5f;
  EXPECT_TRUE(validateInfluences(r.input(), 2));
}

TEST(SkinningValidation, SizeMismatchesAreRefusedNotRead) {
  Rig r;
  r.influences = 4;
  r.positions = {{0, 0, 0}};
  r.joints = {0, 0, 0};
  r.weights = {1, 0, 0};
  std::vector<glm::vec3> p(1), none;
  std::vector<glm::mat4> palette(1, glm::mat4(1.0f));
  EXPECT_FALSE(skinFast(r.input(), palette, false, {p, none}));
  EXPECT_FALSE(skinReference(r.input(), palette, false, {p, none}));
  r.joints = {0, 0, 0, 0};
  r.weights = {1, 0, 0, 0};
  std::vector<glm::vec3> tooSmall;
  EXPECT_FALSE(skinFast(r.input(), palette, false, {tooSmall, none}));
  EXPECT_FALSE(skinFast(r.input(), {}, false, {p, none}));
}
