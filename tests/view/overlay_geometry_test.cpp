// The overlay lines built on the CPU: the ground grid's placement and
// spacing, the skeleton's layout (joints only, nearest joint ancestors, bones
// of known length to their tips) and the octahedral lines of a pose.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>
#include <stdexcept>
#include <vector>

#include "engine/scene/arm.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/view/overlay_geometry.hpp"
#include "tests/support/arm_runtime.hpp"

using namespace skinview;

namespace {

using skinview::testing::armRuntime;

bool isNiceSpacing(float s) {
  const float mantissa = s / std::pow(10.0f, std::floor(std::log10(s) + 1e-6f));
  return std::abs(mantissa - 1.0f) < 1e-3f || std::abs(mantissa - 2.0f) < 1e-3f || std::abs(mantissa - 5.0f) < 1e-3f;
}

}  // namespace

TEST(GroundGrid, LiesUnderTheBoundsAndReachesPastThem) {
  for (const scene::Bounds& b : {scene::Bounds{{-1.0f, 0.2f, -0.5f}, {2.0f, 3.0f, 0.5f}},
                                 scene::Bounds{{-0.01f, -5.0f, -0.01f}, {0.01f, 5.0f, 0.01f}},  // a thin pole
                                 scene::Bounds{{100.0f, 1.0f, 100.0f}, {140.0f, 2.0f, 180.0f}}}) {
    const view::GroundGrid grid = view::groundGrid(b);
    ASSERT_FALSE(grid.lines.empty());
    ASSERT_EQ(grid.lines.size() % 2, 0u);
    EXPECT_TRUE(isNiceSpacing(grid.spacing)) << grid.spacing;
    for (const view::OverlayVertex& v : grid.lines) {
      EXPECT_EQ(v.position.y, b.min.y);
      // Every line sits on a multiple of the spacing along one axis.
      const float onX = std::abs(v.position.x / grid.spacing - std::round(v.position.x / grid.spacing));
      const float onZ = std::abs(v.position.z / grid.spacing - std::round(v.position.z / grid.spacing));
      EXPECT_TRUE(onX < 1e-3f || onZ < 1e-3f);
    }
    const glm::vec3 c = b.center();
    const float half = 1.5f * 0.5f * std::max(b.max.x - b.min.x, b.max.z - b.min.z);
    EXPECT_LE(grid.extent.min.x, c.x - half + 1e-4f);
    EXPECT_GE(grid.extent.max.x, c.x + half - 1e-4f);
    EXPECT_LE(grid.extent.min.z, c.z - half + 1e-4f);
    EXPECT_GE(grid.extent.max.z, c.z + half - 1e-4f);
    EXPECT_LE(grid.extent.min.x, b.min.x);
    EXPECT_GE(grid.extent.max.z, b.max.z);
    const size_t linesPerSide = grid.lines.size() / 4;
    EXPECT_GE(linesPerSide, 10u);
    EXPECT_LE(linesPerSide, 60u);
  }
}

TEST(GroundGrid, ColoursTheAxesWhereTheyCrossIt) {
  const view::GroundGrid around = view::groundGrid({{-1.0f, 0.0f, -1.0f}, {1.0f, 2.0f, 1.0f}});
  std::set<uint32_t> colours;
  for (const view::OverlayVertex& v : around.lines) colours.insert(v.rgba);
  EXPECT_GE(colours.size(), 3u);  // lines, x axis, z axis (and major lines)
  const view::GroundGrid away = view::groundGrid({{100.0f, 0.0f, 100.0f}, {101.0f, 1.0f, 101.0f}});
  const uint32_t xAxis = view::packRgba8({0.78f, 0.30f, 0.30f, 1.0f});
  EXPECT_TRUE(std::none_of(away.lines.begin(), away.lines.end(), [&](const auto& v) { return v.rgba == xAxis; }));
  EXPECT_TRUE(std::any_of(around.lines.begin(), around.lines.end(), [&](const auto& v) { return v.rgba == xAxis; }));
}

TEST(SkeletonLayout, DrawsEveryJointOfTheArmToItsTip) {
  const scene::SkinnedRuntime arm = armRuntime();
  const view::SkeletonLayout layout = view::skeletonLayout(arm, std::nullopt, 0.01f);
  EXPECT_EQ(layout.joints.size(), arm.paletteBones.size());
  // Native bones have lengths: one segment each, to its own tip.
  size_t withLength = 0;
  for (uint32_t b : arm.paletteBones) withLength += arm.skeleton.lengths[b] > 0.0f;
  EXPECT_EQ(layout.segments.size(), withLength);
  for (const auto& s : layout.segments) EXPECT_FALSE(s.childBone);
  EXPECT_EQ(layout.vertexCount(), layout.segments.size() * 24 + layout.joints.size() * 6);
}

TEST(SkeletonLayout, LinksImportedJointsToTheirNearestJointAncestor) {
  scene::SkinnedRuntime r = armRuntime();
  ASSERT_GE(r.skeleton.boneCount(), 4u);
  // As imported from glTF: no lengths, and bone 1 a helper node (not a joint).
  std::fill(r.skeleton.lengths.begin(), r.skeleton.lengths.end(), 0.0f);
  r.paletteBones.erase(std::remove(r.paletteBones.begin(), r.paletteBones.end(), 1u), r.paletteBones.end());
  const view::SkeletonLayout layout = view::skeletonLayout(r, 2u, 0.01f);
  for (const auto& s : layout.segments) {
    ASSERT_TRUE(s.childBone);
    EXPECT_NE(s.bone, 1u);
    EXPECT_NE(*s.childBone, 1u);
    // The head is the nearest joint ancestor of the child.
    int32_t p = r.skeleton.parents[*s.childBone];
    while (p == 1) p = r.skeleton.parents[static_cast<size_t>(p)];
    EXPECT_EQ(static_cast<int32_t>(s.bone), p);
  }
  EXPECT_EQ(layout.joints.size(), r.paletteBones.size());
  EXPECT_EQ(layout.highlight, std::optional<uint32_t>(2u));
}

TEST(SkeletonLines, PutsHeadsAtJointsAndTipsAtTheBoneEnds) {
  const scene::SkinnedRuntime arm = armRuntime();
  const view::SkeletonLayout layout = view::skeletonLayout(arm, std::nullopt, 0.02f);
  Result<std::vector<glm::mat4>> pose = scene::sampleModelPose(arm, size_t{0}, 1.0f);
  ASSERT_TRUE(pose) << pose.error();
  std::vector<view::OverlayVertex> lines(layout.vertexCount());
  view::skeletonLines(layout, *pose, arm.skeleton.lengths, lines);
  for (size_t s = 0; s < layout.segments.size(); ++s) {
    const uint32_t bone = layout.segments[s].bone;
    const glm::vec3 head = glm::vec3((*pose)[bone][3]);
    const glm::vec3 tip = glm::vec3((*pose)[bone] * glm::vec4(0.0f, arm.skeleton.lengths[bone], 0.0f, 1.0f));
    const view::OverlayVertex* v = &lines[s * 24];
    for (int i = 0; i < 4; ++i) {
      EXPECT_LT(glm::distance(v[i * 6 + 0].position, head), 1e-5f);  // head -> ring
      EXPECT_LT(glm::distance(v[i * 6 + 5].position, tip), 1e-5f);   // ring -> tip
      // Ring points at a fifth of the bone, a tenth of its length off the axis.
      const glm::vec3 ring = v[i * 6 + 1].position;
      const float length = glm::distance(head, tip);
      const glm::vec3 axis = (tip - head) / length;
      EXPECT_NEAR(glm::dot(ring - head, axis), 0.2f * length, 1e-4f);
      EXPECT_NEAR(glm::length(ring - head - glm::dot(ring - head, axis) * axis), 0.1f * length, 1e-4f);
    }
  }
  // Joint crosses: centred on the joint, markerSize each way.
  const size_t crosses = layout.segments.size() * 24;
  for (size_t j = 0; j < layout.joints.size(); ++j) {
    const glm::vec3 o = glm::vec3((*pose)[layout.joints[j]][3]);
    for (size_t axis = 0; axis < 3; ++axis) {
      const glm::vec3 a = lines[crosses + j * 6 + axis * 2].position;
      const glm::vec3 b = lines[crosses + j * 6 + axis * 2 + 1].position;
      EXPECT_LT(glm::distance(0.5f * (a + b), o), 1e-5f);
      EXPECT_NEAR(glm::distance(a, b), 0.04f, 1e-5f);
    }
  }
  std::vector<view::OverlayVertex> small(layout.vertexCount() - 1);
  EXPECT_THROW(view::skeletonLines(layout, *pose, arm.skeleton.lengths, small), std::invalid_argument);
}

TEST(PackRgba8, RoundsAndClampsEachChannel) {
  EXPECT_EQ(view::packRgba8({1.0f, 0.0f, 0.0f, 1.0f}), 0xff0000ffu);
  EXPECT_EQ(view::packRgba8({0.0f, 0.5f, 2.0f, -1.0f}), 0x00ff8000u);
}
