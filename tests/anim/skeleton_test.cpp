#include <gtest/gtest.h>

#include <functional>
#include <random>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/matrix_transform.hpp>

#include "engine/anim/pose.hpp"
#include "engine/anim/skeleton.hpp"
#include "tests/support/pose_jobs.hpp"

using namespace skinview::anim;
using skinview::Result;

namespace {

RawSkeleton chain(int n) {
  RawSkeleton s;
  for (int i = 0; i < n; ++i) {
    RawBone b;
    b.name = "b" + std::to_string(i);
    b.parent = i - 1;
    b.length = 1.0f;
    b.bind.translation = nativeChildTranslation(i == 0 ? 0.0f : 1.0f, glm::vec3(0.0f));
    s.bones.push_back(b);
  }
  return s;
}

void expectError(const RawSkeleton& s, const std::string& fragment) {
  Result<void> r = validateSkeleton(s);
  ASSERT_FALSE(r) << "expected an error containing: " << fragment;
  EXPECT_NE(r.error().find(fragment), std::string::npos) << r.error();
}

float maxDifference(const glm::mat4& a, const glm::mat4& b) {
  float d = 0.0f;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) d = std::max(d, std::abs(a[c][r] - b[c][r]));
  }
  return d;
}

}  // namespace

TEST(SkeletonValidation, AcceptsAChain) { EXPECT_TRUE(validateSkeleton(chain(5))); }

TEST(SkeletonValidation, ParentListedAfterChild) {
  RawSkeleton s = chain(3);
  s.bones[1].parent = 2;
  s.bones[2].parent = 0;  // a tree, but stored child before parent
  expectError(s, "bone 1 'b1': its parent bone 2 'b2' is listed after it");
}

TEST(SkeletonValidation, Cycle) {
  RawSkeleton s = chain(3);
  s.bones[1].parent = 2;
  s.bones[2].parent = 1;
  expectError(s, "a cycle");
  RawSkeleton self = chain(2);
  self.bones[1].parent = 1;
  expectError(self, "is its own parent");
}

TEST(SkeletonValidation, ParentOutOfRange) {
  RawSkeleton s = chain(3);
  s.bones[2].parent = 7;
  expectError(s, "bone 2 'b2': parent index 7 is out of range");
  s.bones[2].parent = -2;
  expectError(s, "parent index -2 is out of range");
}

TEST(SkeletonValidation, NamesAndValues) {
  RawSkeleton s = chain(2);
  s.bones[1].name = "b0";
  expectError(s, "the name is used by an earlier bone");
  s = chain(2);
  s.bones[1].name.clear();
  expectError(s, "bone 1 has no name");
  s = chain(2);
  s.bones[1].bind.translation.x = std::nanf("");
  expectError(s, "non-finite");
  s = chain(2);
  s.bones[0].bind.rotation = glm::quat(2.0f, 0.0f, 0.0f, 0.0f);
  expectError(s, "not a unit quaternion");
  s = chain(2);
  s.inverseBind.resize(1);
  expectError(s, "2 bones but 1 inverse bind matrices");
  expectError(RawSkeleton{}, "no bones");
}

TEST(Skeleton, NativeChildrenSitAtTheParentsLengthAlongY) {
  Result<Skeleton> s = buildSkeleton(chain(3));
  ASSERT_TRUE(s) << s.error();
  std::vector<glm::mat4> model(3);
  ASSERT_TRUE(localToModel(s->parents, s->bindPose, model));
  EXPECT_NEAR(model[2][3].y, 2.0f, 1e-6f);
  // Inverse binds undo the bind pose.
  for (size_t i = 0; i < 3; ++i) EXPECT_LT(maxDifference(model[i] * s->inverseBind[i], glm::mat4(1.0f)), 1e-6f);
  EXPECT_EQ(s->findBone("b1"), 1u);
  EXPECT_FALSE(s->findBone("nope"));
}

TEST(LocalToModel, OnePassEqualsRecursionOnRandomTrees) {
  std::mt19937 rng(1234);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int tree = 0; tree < 5; ++tree) {
    const int n = 100 + tree * 37;
    std::vector<int32_t> parents(static_cast<size_t>(n));
    std::vector<Transform> local(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
      parents[static_cast<size_t>(i)] =
          i == 0 ? -1 : static_cast<int32_t>(std::uniform_int_distribution<int>(0, i - 1)(rng));
      Transform& t = local[static_cast<size_t>(i)];
      t.rotation = glm::normalize(glm::quat(u(rng), u(rng), u(rng), u(rng)));
      t.translation = {u(rng), u(rng), u(rng)};
      t.scale = glm::vec3(1.0f) + 0.2f * glm::vec3(u(rng), u(rng), u(rng));
    }
    std::vector<glm::mat4> model(static_cast<size_t>(n));
    const glm::mat4 root = glm::translate(glm::mat4(1.0f), glm::vec3(3.0f, 0.0f, 0.0f));
    ASSERT_TRUE(localToModel(parents, local, model, root));
    std::function<glm::mat4(int)> brute = [&](int i) -> glm::mat4 {
      const glm::mat4 m = local[static_cast<size_t>(i)].matrix();
      const int32_t p = parents[static_cast<size_t>(i)];
      return p < 0 ? root * m : brute(p) * m;
    };
    for (int i = 0; i < n; ++i) {
      const glm::mat4 expected = brute(i);
      const float scale = std::max(1.0f, glm::length(glm::vec3(expected[3])));
      ASSERT_LT(maxDifference(model[static_cast<size_t>(i)], expected) / scale, 1e-4f) << "bone " << i;
    }
  }
}

TEST(PoseJobs, CheckSpanSizes) {
  std::vector<int32_t> parents = {-1, 0};
  std::vector<Transform> local(2);
  std::vector<glm::mat4> model(3);
  EXPECT_FALSE(localToModel(parents, local, model));
  std::vector<glm::mat4> two(2), palette(1);
  EXPECT_FALSE(buildPalette(two, two, palette));
  std::vector<PaletteRows> rows(1);
  EXPECT_FALSE(toPaletteRows(two, rows));
  std::vector<int32_t> unordered = {1, -1};
  std::vector<glm::mat4> out(2);
  EXPECT_FALSE(localToModel(unordered, local, out));
}

TEST(PoseJobs, PaletteRowsAreTheTopThreeRows) {
  glm::mat4 m(1.0f);
  m = glm::translate(m, glm::vec3(5.0f, 6.0f, 7.0f));
  m = glm::rotate(m, 0.3f, glm::vec3(0, 1, 0));
  std::vector<glm::mat4> palette = {m};
  std::vector<PaletteRows> rows(1);
  ASSERT_TRUE(toPaletteRows(palette, rows));
  const glm::vec4 p(0.5f, -1.0f, 2.0f, 1.0f);
  const glm::vec4 expected = m * p;
  for (int r = 0; r < 3; ++r) EXPECT_NEAR(glm::dot(rows[0].rows[r], p), expected[r], 1e-5f);  // what m4x3 computes
}

TEST(PoseJobs, BlendPosesInterpolatesEachPart) {
  std::vector<Transform> a(1), b(1), out(1);
  b[0].rotation = glm::angleAxis(glm::radians(90.0f), glm::vec3(0, 0, 1));
  b[0].translation = {2.0f, 0.0f, 0.0f};
  ASSERT_TRUE(blendPoses(a, b, 0.5f, out));
  EXPECT_NEAR(out[0].translation.x, 1.0f, 1e-6f);
  EXPECT_NEAR(angleBetween(out[0].rotation, glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 0, 1))), 0.0f, 1e-3f);
  b[0].rotation = -b[0].rotation;  // the same rotation: the blend must not take the long way
  ASSERT_TRUE(blendPoses(a, b, 0.5f, out));
  EXPECT_NEAR(angleBetween(out[0].rotation, glm::angleAxis(glm::radians(45.0f), glm::vec3(0, 0, 1))), 0.0f, 1e-3f);
}
