// The weights heat map's data: bones by name or index, per-vertex weights of
// one bone, the colour ramp, and the heat-map variant of a runtime.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "engine/scene/arm.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/scene/weight_heat_map.hpp"
#include "tests/support/arm_runtime.hpp"

using namespace skinview;

namespace {

using skinview::testing::armRuntime;

}  // namespace

TEST(FindBoneArgument, TakesANameOrAnIndexAndListsTheBonesOtherwise) {
  const scene::SkinnedRuntime arm = armRuntime();
  const anim::Skeleton& s = arm.skeleton;
  ASSERT_GE(s.boneCount(), 3u);
  Result<uint32_t> byName = scene::findBoneArgument(s, s.names[2]);
  ASSERT_TRUE(byName) << byName.error();
  EXPECT_EQ(*byName, 2u);
  Result<uint32_t> byIndex = scene::findBoneArgument(s, "1");
  ASSERT_TRUE(byIndex);
  EXPECT_EQ(*byIndex, 1u);
  Result<uint32_t> outOfRange = scene::findBoneArgument(s, std::to_string(s.boneCount()));
  ASSERT_FALSE(outOfRange);
  EXPECT_NE(outOfRange.error().find("the skeleton has " + std::to_string(s.boneCount()) + " bones"), std::string::npos);
  Result<uint32_t> unknown = scene::findBoneArgument(s, "no_such_bone");
  ASSERT_FALSE(unknown);
  EXPECT_NE(unknown.error().find("no bone named 'no_such_bone'"), std::string::npos);
  EXPECT_NE(unknown.error().find("'" + s.names[0] + "'"), std::string::npos);
  EXPECT_FALSE(scene::findBoneArgument(s, ""));
  EXPECT_FALSE(scene::findBoneArgument(s, "-1"));
  EXPECT_FALSE(scene::findBoneArgument(s, "1x"));
}

TEST(BoneWeights, SumToTheVertexTotalOverAllBones) {
  const scene::SkinnedRuntime arm = armRuntime();
  std::vector<float> total(arm.vertexCount(), 0.0f);
  bool someoneHasPartialWeight = false;
  for (uint32_t b = 0; b < arm.skeleton.boneCount(); ++b) {
    const std::vector<float> w = scene::boneWeights(arm, b);
    ASSERT_EQ(w.size(), arm.vertexCount());
    for (size_t v = 0; v < w.size(); ++v) {
      EXPECT_GE(w[v], 0.0f);
      total[v] += w[v];
      someoneHasPartialWeight |= w[v] > 0.05f && w[v] < 0.95f;
    }
  }
  for (size_t v = 0; v < total.size(); ++v) EXPECT_NEAR(total[v], 1.0f, 1e-5f) << "vertex " << v;
  EXPECT_TRUE(someoneHasPartialWeight);  // the arm blends at its joints
}

TEST(HeatColor, RunsFromBlueToRed) {
  const glm::vec3 cold = scene::heatColor(0.0f), hot = scene::heatColor(1.0f);
  EXPECT_GT(cold.b, cold.r);
  EXPECT_GT(hot.r, hot.b);
  EXPECT_EQ(scene::heatColor(-1.0f), cold);
  EXPECT_EQ(scene::heatColor(2.0f), hot);
  EXPECT_GT(scene::heatColor(0.5f).g, 0.5f);  // green in the middle
}

TEST(WeightHeatMapRuntime, CarriesTheWeightInTheTexcoordOverOneRampMaterial) {
  const scene::SkinnedRuntime arm = armRuntime();
  const uint32_t bone = 1;
  const std::vector<float> w = scene::boneWeights(arm, bone);
  const scene::SkinnedRuntime heat = scene::weightHeatMapRuntime(arm, bone);
  ASSERT_EQ(heat.texcoords.size(), arm.vertexCount());
  for (size_t v = 0; v < w.size(); ++v) {
    EXPECT_FLOAT_EQ(heat.texcoords[v].x, w[v]);
    EXPECT_FLOAT_EQ(heat.texcoords[v].y, 0.5f);
    EXPECT_EQ(heat.colors[v], glm::vec4(1.0f));
  }
  ASSERT_EQ(heat.materials->materials.size(), 1u);
  ASSERT_EQ(heat.materials->textures.size(), 1u);
  const scene::Texture& ramp = heat.materials->textures[0];
  EXPECT_EQ(ramp.width, 256u);
  EXPECT_EQ(ramp.height, 1u);
  EXPECT_EQ(ramp.rgba.size(), 256u * 4);
  EXPECT_FALSE(ramp.sampler.mipmapFilter);
  EXPECT_EQ(ramp.sampler.wrapS, scene::TextureWrap::ClampToEdge);
  // The ramp's ends decode (sRGB) to the heat colours of 0 and 1.
  const auto decode = [](uint8_t byte) {
    const float s = static_cast<float>(byte) / 255.0f;
    return s <= 0.04045f ? s / 12.92f : std::pow((s + 0.055f) / 1.055f, 2.4f);
  };
  EXPECT_NEAR(decode(ramp.rgba[255 * 4 + 0]), scene::heatColor(1.0f).r, 0.01f);
  EXPECT_NEAR(decode(ramp.rgba[2]), scene::heatColor(0.0f).b, 0.01f);
  ASSERT_FALSE(heat.submeshes.empty());
  uint64_t covered = 0;
  for (const scene::Submesh& s : heat.submeshes) {
    EXPECT_EQ(s.material, std::optional<uint32_t>(0u));
    covered += s.indexCount;
  }
  EXPECT_EQ(covered, heat.indices.size());
  // The geometry and skinning are untouched.
  EXPECT_EQ(heat.positions, arm.positions);
  EXPECT_EQ(heat.weights, arm.weights);
  EXPECT_EQ(heat.joints, arm.joints);
}
