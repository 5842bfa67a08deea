#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "engine/anim/pose.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/support/pose_jobs.hpp"
#include "tests/support/arm_runtime.hpp"

using namespace skinview;

namespace {

using skinview::testing::armRuntime;

// The forearm's rotation angle relative to the upper arm at time t, degrees.
float elbowAngle(const scene::SkinnedRuntime& arm, float t) {
  std::vector<anim::Transform> local(arm.skeleton.boneCount());
  anim::SamplingCache cache;
  EXPECT_TRUE(anim::sampleAnimation(arm.animations[0], arm.skeleton, t, cache, local));
  return glm::degrees(anim::angleBetween(local[1].rotation, glm::quat(1, 0, 0, 0)));
}

}  // namespace

TEST(Arm, HasTheBonesOfAnArmWithFingers) {
  scene::SkinnedModel model = scene::makeArmModel();
  const auto& bones = model.skeleton.bones;
  ASSERT_GE(bones.size(), 3u + 3u * 3u);
  EXPECT_EQ(bones[0].name, "upper_arm");
  EXPECT_EQ(bones[1].name, "forearm");
  EXPECT_EQ(bones[2].name, "hand");
  int fingerSegments = 0;
  for (const auto& b : bones) fingerSegments += (b.parent >= 2 && b.name != "hand") ? 1 : 0;
  EXPECT_GE(fingerSegments, 9) << "at least three fingers of three segments";
  ASSERT_EQ(model.animations.size(), 1u);
  EXPECT_EQ(model.animations[0].name, "bicep_flex");
}

TEST(Arm, IsDeterministic) {
  scene::SkinnedModel a = scene::makeArmModel(), b = scene::makeArmModel();
  ASSERT_EQ(a.mesh.vertices.size(), b.mesh.vertices.size());
  EXPECT_EQ(0, std::memcmp(a.mesh.vertices.data(), b.mesh.vertices.data(),
                           a.mesh.vertices.size() * sizeof(scene::SkinnedVertex)));
  EXPECT_EQ(a.mesh.indices, b.mesh.indices);
}

TEST(Arm, EveryPartIsClosedAndFacesOutward) {
  scene::SkinnedModel model = scene::makeArmModel();
  const auto& m = model.mesh;
  std::map<std::pair<uint32_t, uint32_t>, int> edges;
  for (size_t t = 0; t < m.indices.size(); t += 3) {
    for (size_t k = 0; k < 3; ++k) ++edges[{m.indices[t + k], m.indices[t + (k + 1) % 3]}];
    const auto& a = m.vertices[m.indices[t]];
    const auto& b = m.vertices[m.indices[t + 1]];
    const auto& c = m.vertices[m.indices[t + 2]];
    const glm::vec3 face = glm::cross(b.position - a.position, c.position - a.position);
    if (glm::length(face) > 1e-10f) {
      ASSERT_GT(glm::dot(face, a.normal + b.normal + c.normal), 0.0f) << "triangle " << t / 3 << " faces inward";
    }
  }
  for (const auto& [e, count] : edges) {
    ASSERT_EQ(count, 1);
    ASSERT_EQ(edges.count({e.second, e.first}), 1u) << "open edge";
  }
}

TEST(Arm, WeightsSumToOneAndTheElbowRingIsHalfAndHalf) {
  scene::SkinnedModel model = scene::makeArmModel();
  int elbowVertices = 0;
  ASSERT_EQ(model.mesh.influences, 4u);
  for (size_t i = 0; i < model.mesh.vertices.size(); ++i) {
    const auto& v = model.mesh.vertices[i];
    const std::span<const float> weights = model.mesh.weightsOf(i);
    const std::span<const uint16_t> joints = model.mesh.jointsOf(i);
    float sum = weights[0] + weights[1] + weights[2] + weights[3];
    ASSERT_NEAR(sum, 1.0f, 1e-6f);
    if (std::abs(v.position.x - 1.0f) < 1e-6f) {
      ++elbowVertices;
      EXPECT_EQ(joints[0], 0);
      EXPECT_EQ(joints[1], 1);
      EXPECT_NEAR(weights[0], 0.5f, 1e-6f);
      EXPECT_NEAR(weights[1], 0.5f, 1e-6f);
    }
  }
  EXPECT_GT(elbowVertices, 0);
  EXPECT_TRUE(scene::buildSkinnedRuntime(model));
}

TEST(Arm, BindPoseReproducesTheMesh) {
  scene::SkinnedRuntime arm = armRuntime();
  Result<scene::PosedMesh> posed = scene::poseReference(arm, std::nullopt, 0.0f);
  ASSERT_TRUE(posed) << posed.error();
  for (size_t v = 0; v < arm.vertexCount(); ++v) {
    ASSERT_LT(glm::length(posed->positions[v] - arm.positions[v]), 1e-5f);
    ASSERT_LT(glm::length(posed->normals[v] - arm.normals[v]), 1e-5f);
  }
}

TEST(Arm, TheFlexGoesSlightlyPastARightAngleAndBack) {
  scene::SkinnedRuntime arm = armRuntime();
  EXPECT_NEAR(elbowAngle(arm, 0.0f), 0.0f, 0.01f);
  EXPECT_NEAR(elbowAngle(arm, 2.0f), 100.0f, 0.5f);
  EXPECT_NEAR(elbowAngle(arm, 4.0f), 0.0f, 0.01f);
  EXPECT_GT(elbowAngle(arm, 1.0f), 20.0f);
  EXPECT_LT(elbowAngle(arm, 1.0f), 95.0f);
}

TEST(Arm, AtTheFlexAnElbowVertexLandsWhereTheGeometrySays) {
  scene::SkinnedRuntime arm = armRuntime();
  const float theta = glm::radians(elbowAngle(arm, 2.0f));
  Result<scene::PosedMesh> posed = scene::poseReference(arm, size_t{0}, 2.0f);
  ASSERT_TRUE(posed);
  int checked = 0;
  for (size_t v = 0; v < arm.vertexCount(); ++v) {
    const glm::vec3 p = arm.positions[v];
    if (std::abs(p.x - 1.0f) > 1e-6f || std::abs(p.z) > 1e-6f || p.y <= 0.0f) continue;
    // Upper arm keeps (1, r, 0); the forearm turns it about the elbow (1, 0, 0)
    // by theta about +z to (1 - r sin, r cos, 0); the 0.5/0.5 blend is the midpoint.
    const float r = p.y;
    const glm::vec3 expected{(1.0f + 1.0f - r * std::sin(theta)) / 2.0f, (r + r * std::cos(theta)) / 2.0f, 0.0f};
    EXPECT_LT(glm::length(posed->positions[v] - expected), 1e-5f) << "r = " << r;
    ++checked;
  }
  EXPECT_EQ(checked, 1);
}

TEST(Arm, TheUpperArmStaysAndTheFingersCurl) {
  scene::SkinnedRuntime arm = armRuntime();
  Result<scene::PosedMesh> flexed = scene::poseReference(arm, size_t{0}, 2.0f);
  ASSERT_TRUE(flexed);
  size_t upperOnly = 0;
  for (size_t v = 0; v < arm.vertexCount(); ++v) {
    if (arm.joints[v * 4] == 0 && arm.weights[v * 4] == 1.0f) {
      ASSERT_LT(glm::length(flexed->positions[v] - arm.positions[v]), 1e-6f);
      ++upperOnly;
    }
  }
  EXPECT_GT(upperOnly, 100u);
  // Fist: each finger's last segment has turned about 75 + 90 + 70 degrees
  // relative to the hand.
  Result<std::vector<glm::mat4>> palette = scene::samplePalette(arm, size_t{0}, 2.0f);
  ASSERT_TRUE(palette);
  const auto tip = arm.skeleton.findBone("middle_3");
  const auto hand = arm.skeleton.findBone("hand");
  ASSERT_TRUE(tip && hand);
  const glm::vec3 handAxis = glm::normalize(glm::vec3((*palette)[*hand] * glm::vec4(1, 0, 0, 0)));
  const glm::vec3 tipAxis = glm::normalize(glm::vec3((*palette)[*tip] * glm::vec4(1, 0, 0, 0)));
  EXPECT_NEAR(glm::degrees(std::acos(glm::dot(handAxis, tipAxis))), 360.0f - 235.0f, 1.0f);
}

TEST(Arm, BoundsOverTheAnimationContainEveryPose) {
  scene::SkinnedRuntime arm = armRuntime();
  Result<scene::Bounds> b = scene::animationBounds(arm, size_t{0});
  ASSERT_TRUE(b);
  Result<scene::PosedMesh> flexed = scene::poseReference(arm, size_t{0}, 2.0f);
  for (const glm::vec3& p : flexed->positions) {
    for (int k = 0; k < 3; ++k) {
      EXPECT_GE(p[k], b->min[k] - 1e-5f);
      EXPECT_LE(p[k], b->max[k] + 1e-5f);
    }
  }
  EXPECT_GT(b->max.y, 1.0f) << "the raised forearm is inside the bounds";
}
