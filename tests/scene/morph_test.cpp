// scene/morph.hpp: validation of morph sets (every fault named) and the two
// morph jobs, single precision against double, against values worked out here.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "engine/scene/morph.hpp"

using namespace skinview;
using namespace skinview::scene;

namespace {

// Two sets over a mesh of 6 vertices: vertices 1..2 and 4..5.
std::vector<MorphSet> twoSets() {
  MorphSet a{"a", 1, 2, {{"up", {{0, 1, 0}, {0, 2, 0}}, {}}, {"out", {{1, 0, 0}, {1, 0, 0}}, {{0, 0, 1}, {0, 0, 1}}}}, {0.5f, 0.0f}};
  MorphSet b{"b", 4, 2, {{"z", {{0, 0, 3}, {0, 0, -3}}, {}}}, {1.0f}};
  return {a, b};
}

void expectInvalid(std::vector<MorphSet> sets, const std::string& fragment) {
  Result<void> r = validateMorphSets(sets, 6);
  ASSERT_FALSE(r) << fragment;
  EXPECT_NE(r.error().find(fragment), std::string::npos) << r.error();
}

TEST(MorphValidation, AcceptsGoodSetsAndNamesEachFault) {
  EXPECT_TRUE(validateMorphSets(twoSets(), 6));
  std::vector<MorphSet> s = twoSets();
  s[1].firstVertex = 5;
  expectInvalid(s, "morph set 1 ('b'): vertices 5 to 7 are outside the mesh of 6");
  s = twoSets();
  s[1].firstVertex = 2;
  s[1].targets[0].positions = {{0, 0, 1}, {0, 0, 1}};
  expectInvalid(s, "morph sets overlap at vertex 2");
  s = twoSets();
  s[0].weights = {1.0f};
  expectInvalid(s, "morph set 0 ('a'): 1 default weights for 2 targets");
  s = twoSets();
  s[0].weights[1] = std::numeric_limits<float>::quiet_NaN();
  expectInvalid(s, "target 1 ('out'): the default weight is not finite");
  s = twoSets();
  s[0].targets[1].normals.pop_back();
  expectInvalid(s, "target 1 ('out'): 1 normal deltas for 2 vertices");
  s = twoSets();
  s[1].targets[0].positions[1].y = std::numeric_limits<float>::infinity();
  expectInvalid(s, "morph set 1 ('b'), target 0 ('z'): the position delta of vertex 1 is not finite");
  s = twoSets();
  s[1].targets.resize(kMaxMorphTargets + 1);
  s[1].weights.resize(kMaxMorphTargets + 1);
  expectInvalid(s, "1025 targets; at most 1024");
}

TEST(MorphJobs, MorphTheirRangesByTheWeightsAndCopyTheRest) {
  const std::vector<MorphSet> sets = twoSets();
  EXPECT_EQ(morphWeightOffsets(sets), (std::vector<uint32_t>{0, 2, 3}));
  EXPECT_EQ(defaultMorphWeights(sets), (std::vector<float>{0.5f, 0.0f, 1.0f}));
  std::vector<glm::vec3> bind(6, glm::vec3(1, 1, 1)), normals(6, glm::vec3(0, 1, 0));
  std::vector<glm::vec3> p(6), n(6), pr(6), nr(6);
  const std::vector<float> weights = {0.5f, 2.0f, -1.0f};
  ASSERT_TRUE(applyMorphs(sets, weights, bind, normals, p, n));
  ASSERT_TRUE(applyMorphsReference(sets, weights, bind, normals, pr, nr));
  const std::vector<glm::vec3> want = {{1, 1, 1}, {3, 1.5, 1}, {3, 2, 1}, {1, 1, 1}, {1, 1, -2}, {1, 1, 4}};
  const std::vector<glm::vec3> wantN = {{0, 1, 0}, {0, 1, 2}, {0, 1, 2}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
  EXPECT_EQ(p, want);
  EXPECT_EQ(pr, want);
  EXPECT_EQ(n, wantN);
  EXPECT_EQ(nr, wantN);
  // Without normals; and sizes that do not fit are refused.
  std::vector<glm::vec3> none;
  EXPECT_TRUE(applyMorphs(sets, weights, bind, {}, p, none));
  EXPECT_FALSE(applyMorphs(sets, std::vector<float>{1.0f}, bind, normals, p, n));
  std::vector<glm::vec3> shortOut(5);
  EXPECT_FALSE(applyMorphs(sets, weights, bind, normals, shortOut, n));
}

TEST(MorphJobs, SinglePrecisionStaysWithinRoundingOfTheDoubleSum) {
  // 200 targets of random deltas on 1000 vertices, random weights.
  std::mt19937 random(3);
  std::uniform_real_distribution<float> delta(-0.1f, 0.1f), weight(-1.0f, 1.0f);
  MorphSet set{"many", 0, 1000, {}, {}};
  for (int t = 0; t < 200; ++t) {
    MorphTarget target{"t" + std::to_string(t), std::vector<glm::vec3>(1000), {}};
    for (glm::vec3& d : target.positions) d = {delta(random), delta(random), delta(random)};
    set.targets.push_back(std::move(target));
    set.weights.push_back(weight(random));
  }
  const std::vector<MorphSet> sets = {set};
  ASSERT_TRUE(validateMorphSets(sets, 1000));
  const std::vector<glm::vec3> bind(1000, glm::vec3(0.5f));
  std::vector<glm::vec3> fast(1000), reference(1000), noNormals;
  ASSERT_TRUE(applyMorphs(sets, set.weights, bind, {}, fast, noNormals));
  ASSERT_TRUE(applyMorphsReference(sets, set.weights, bind, {}, reference, noNormals));
  double worst = 0.0;
  for (size_t v = 0; v < 1000; ++v) worst = std::max(worst, static_cast<double>(glm::length(fast[v] - reference[v])));
  EXPECT_LT(worst, 2e-6);
  EXPECT_GT(glm::length(reference[0] - bind[0]), 0.01f) << "the targets moved the vertex";
}

}  // namespace
