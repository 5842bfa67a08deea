#include <gtest/gtest.h>

#include <cmath>

#include <glm/gtc/constants.hpp>

#include "engine/anim/transform.hpp"
#include "tests/support/pose_jobs.hpp"

using namespace skinview::anim;

namespace {
const glm::vec3 kAxis = glm::normalize(glm::vec3(0.3f, 1.0f, -0.2f));
glm::quat rot(float degrees) { return glm::angleAxis(glm::radians(degrees), kAxis); }
}  // namespace

TEST(Slerp, EndpointsAreTheInputs) {
  const glm::quat a = rot(10.0f), b = rot(130.0f);
  EXPECT_LT(angleBetween(slerpShortest(a, b, 0.0f), a), 1e-3f);
  EXPECT_LT(angleBetween(slerpShortest(a, b, 1.0f), b), 1e-3f);
}

TEST(Slerp, TakesTheShortestPathForNegatedQuaternions) {
  const glm::quat a = rot(0.0f), b = rot(60.0f);
  const glm::quat viaNegative = slerpShortest(a, -b, 0.5f);
  EXPECT_LT(angleBetween(viaNegative, rot(30.0f)), 1e-3f) << "q and -q are the same rotation";
  // 350 degrees is -10 degrees: halfway is -5, not 175.
  EXPECT_LT(angleBetween(slerpShortest(a, rot(350.0f), 0.5f), rot(-5.0f)), 1e-3f);
}

TEST(Slerp, StaysUnitLengthAndHasConstantAngularSpeed) {
  const glm::quat a = rot(-40.0f), b = rot(100.0f);
  float previous = 0.0f;
  for (int i = 0; i <= 20; ++i) {
    const float t = static_cast<float>(i) / 20.0f;
    const glm::quat q = slerpShortest(a, b, t);
    EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
    const float angle = angleBetween(a, q);
    EXPECT_NEAR(angle, t * glm::radians(140.0f), 2e-3f) << "t = " << t;
    EXPECT_GE(angle + 1e-4f, previous);
    previous = angle;
  }
}

TEST(Slerp, NearlyEqualInputsDoNotDivideByZero) {
  const glm::quat a = rot(20.0f), b = rot(20.001f);
  const glm::quat q = slerpShortest(a, b, 0.5f);
  EXPECT_TRUE(std::isfinite(q.w));
  EXPECT_NEAR(glm::length(q), 1.0f, 1e-6f);
  EXPECT_LT(angleBetween(q, a), 1e-3f);
}

TEST(TransformMatrix, AppliesScaleThenRotationThenTranslation) {
  Transform t;
  t.rotation = glm::angleAxis(glm::half_pi<float>(), glm::vec3(0, 0, 1));
  t.translation = {1.0f, 2.0f, 3.0f};
  t.scale = {2.0f, 1.0f, 1.0f};
  const glm::vec4 p = t.matrix() * glm::vec4(1.0f, 0.0f, 0.0f, 1.0f);
  // scale x2 -> (2,0,0); rotate 90 about z -> (0,2,0); translate -> (1,4,3)
  EXPECT_NEAR(p.x, 1.0f, 1e-6f);
  EXPECT_NEAR(p.y, 4.0f, 1e-6f);
  EXPECT_NEAR(p.z, 3.0f, 1e-6f);
  EXPECT_TRUE(t.hasScale());
  EXPECT_FALSE(Transform{}.hasScale());
}
