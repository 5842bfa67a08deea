#include <gtest/gtest.h>

#include <vector>

#include "engine/anim/animation.hpp"

using namespace skinview::anim;

namespace {
KeyInterval find(const std::vector<float>& times, float t) {
  size_t cursor = 0;
  return findInterval(times, t, cursor);
}
}  // namespace

TEST(FindInterval, AtAndBetweenKeys) {
  const std::vector<float> times = {0.0f, 1.0f, 2.0f, 4.0f};
  KeyInterval k = find(times, 1.0f);
  EXPECT_EQ(k.index, 1u);
  EXPECT_EQ(k.next, 2u);
  EXPECT_FLOAT_EQ(k.alpha, 0.0f);
  k = find(times, 3.0f);
  EXPECT_EQ(k.index, 2u);
  EXPECT_FLOAT_EQ(k.alpha, 0.5f);
  k = find(times, 0.25f);
  EXPECT_EQ(k.index, 0u);
  EXPECT_FLOAT_EQ(k.alpha, 0.25f);
}

TEST(FindInterval, BeforeTheFirstAndAfterTheLastTheEndKeyHolds) {
  const std::vector<float> times = {1.0f, 2.0f, 3.0f};
  KeyInterval before = find(times, -5.0f);
  EXPECT_EQ(before.index, 0u);
  EXPECT_EQ(before.next, 0u);
  KeyInterval after = find(times, 99.0f);
  EXPECT_EQ(after.index, 2u);
  EXPECT_EQ(after.next, 2u);
  KeyInterval last = find(times, 3.0f);
  EXPECT_EQ(last.index, 2u);
  EXPECT_EQ(last.next, 2u);
}

TEST(FindInterval, OneKey) {
  const std::vector<float> times = {0.5f};
  for (float t : {-1.0f, 0.5f, 7.0f}) {
    KeyInterval k = find(times, t);
    EXPECT_EQ(k.index, 0u);
    EXPECT_EQ(k.next, 0u);
  }
}

TEST(FindInterval, RepeatedTimesAreAJumpToTheLaterKey) {
  const std::vector<float> times = {0.0f, 1.0f, 1.0f, 2.0f};
  KeyInterval k = find(times, 1.0f);
  EXPECT_EQ(k.index, 2u) << "at the jump the later key holds";
  EXPECT_FLOAT_EQ(k.alpha, 0.0f);
  k = find(times, 0.999f);
  EXPECT_EQ(k.index, 0u);
  EXPECT_EQ(k.next, 1u);
}

TEST(FindInterval, TheCursorNeverChangesTheResult) {
  std::vector<float> times;
  for (int i = 0; i < 200; ++i) times.push_back(static_cast<float>(i) * 0.1f);
  size_t forward = 0;
  for (int step = 0; step < 2500; ++step) {
    const float t = static_cast<float>(step) * 0.0083f - 0.5f;
    KeyInterval incremental = findInterval(times, t, forward);
    size_t fresh = 0, stale = 150;
    KeyInterval a = findInterval(times, t, fresh);
    KeyInterval b = findInterval(times, t, stale);
    ASSERT_EQ(incremental.index, a.index) << t;
    ASSERT_EQ(incremental.index, b.index) << t;
    ASSERT_FLOAT_EQ(incremental.alpha, a.alpha);
  }
  // Backwards, and jumping around.
  size_t cursor = 199;
  for (float t : {19.0f, 3.05f, 18.7f, 0.01f, 10.0f}) {
    size_t fresh = 0;
    EXPECT_EQ(findInterval(times, t, cursor).index, findInterval(times, t, fresh).index) << t;
  }
}
