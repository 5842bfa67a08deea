#include <gtest/gtest.h>

#include <cmath>

#include "engine/anim/animation.hpp"
#include "tests/support/pose_jobs.hpp"

using namespace skinview::anim;
using skinview::Result;

namespace {

Skeleton twoBones() {
  RawSkeleton raw;
  raw.bones.push_back({"root", -1, {}, 1.0f});
  RawBone child{"child", 0, {}, 1.0f};
  child.bind.translation = {0.0f, 1.0f, 0.0f};
  raw.bones.push_back(child);
  return std::move(buildSkeleton(raw)).value();
}

RawTrack translationTrack(Interpolation mode, std::vector<float> times, std::vector<glm::vec3> values) {
  RawTrack t;
  t.bone = "child";
  t.translation.interpolation = mode;
  t.translation.times = std::move(times);
  t.translation.values = std::move(values);
  return t;
}

glm::vec3 sampleChildTranslation(const RawAnimation& raw, float time) {
  Skeleton s = twoBones();
  Result<Animation> a = buildAnimation(raw, s);
  EXPECT_TRUE(a) << a.error();
  std::vector<Transform> pose(2);
  SamplingCache cache;
  EXPECT_TRUE(sampleAnimation(*a, s, time, cache, pose));
  return pose[1].translation;
}

void expectBuildError(const RawAnimation& raw, const std::string& fragment) {
  Result<Animation> a = buildAnimation(raw, twoBones());
  ASSERT_FALSE(a) << "expected: " << fragment;
  EXPECT_NE(a.error().find(fragment), std::string::npos) << a.error();
}

}  // namespace

TEST(Sampling, LinearStepAndHeldEnds) {
  RawAnimation linear{"walk", 0.0f, {translationTrack(Interpolation::Linear, {1.0f, 3.0f}, {{0, 0, 0}, {4, 0, 0}})}, {}};
  EXPECT_NEAR(sampleChildTranslation(linear, 2.0f).x, 2.0f, 1e-6f);
  EXPECT_NEAR(sampleChildTranslation(linear, 0.0f).x, 0.0f, 1e-6f) << "before the first key it holds";
  EXPECT_NEAR(sampleChildTranslation(linear, 9.0f).x, 4.0f, 1e-6f) << "after the last key it holds, no wrap";
  RawAnimation step{"step", 0.0f, {translationTrack(Interpolation::Step, {1.0f, 3.0f}, {{0, 0, 0}, {4, 0, 0}})}, {}};
  EXPECT_NEAR(sampleChildTranslation(step, 2.9f).x, 0.0f, 1e-6f);
  EXPECT_NEAR(sampleChildTranslation(step, 3.0f).x, 4.0f, 1e-6f);
}

TEST(Sampling, CubicSplineUsesGltfHermiteWithTangentsScaledByTheInterval) {
  // Keys at t=0 (value 0, out-tangent 1) and t=2 (value 2, in-tangent 1):
  // with dt = 2 the spline is p(s) = s * 2 exactly (a straight line), s = t/2.
  RawAnimation cubic{"c", 0.0f,
                     {translationTrack(Interpolation::CubicSpline, {0.0f, 2.0f},
                                       {{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 0, 0}})}, {}};
  EXPECT_NEAR(sampleChildTranslation(cubic, 0.5f).x, 0.5f, 1e-5f);
  EXPECT_NEAR(sampleChildTranslation(cubic, 1.0f).x, 1.0f, 1e-5f);
  // Zero tangents: p(0.5) = 0.5 * v0 + 0.5 * v1 by symmetry, p(0.25) = (2*.015625 - 3*.0625 + 1)*0 + (-2*.015625+3*.0625)*2.
  RawAnimation flat{"f", 0.0f,
                    {translationTrack(Interpolation::CubicSpline, {0.0f, 1.0f},
                                      {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {0, 0, 0}, {2, 0, 0}, {0, 0, 0}})}, {}};
  EXPECT_NEAR(sampleChildTranslation(flat, 0.25f).x, 2.0f * (-2.0f * 0.015625f + 3.0f * 0.0625f), 1e-5f);
  EXPECT_NEAR(sampleChildTranslation(flat, 5.0f).x, 2.0f, 1e-6f);
}

TEST(Sampling, RotationsSlerpAndBonesWithoutTracksKeepTheBindPose) {
  Skeleton s = twoBones();
  RawTrack t;
  t.bone = "root";
  t.rotation.times = {0.0f, 1.0f};
  t.rotation.values = {glm::quat(1, 0, 0, 0), glm::angleAxis(glm::radians(90.0f), glm::vec3(1, 0, 0))};
  Result<Animation> a = buildAnimation({"r", 0.0f, {t}, {}}, s);
  ASSERT_TRUE(a) << a.error();
  EXPECT_FLOAT_EQ(a->duration, 1.0f);
  std::vector<Transform> pose(2);
  SamplingCache cache;
  ASSERT_TRUE(sampleAnimation(*a, s, 0.5f, cache, pose));
  EXPECT_NEAR(angleBetween(pose[0].rotation, glm::angleAxis(glm::radians(45.0f), glm::vec3(1, 0, 0))), 0.0f, 1e-3f);
  EXPECT_NEAR(pose[1].translation.y, 1.0f, 1e-6f);
  std::vector<Transform> wrongSize(3);
  EXPECT_FALSE(sampleAnimation(*a, s, 0.5f, cache, wrongSize));
}

TEST(AnimationValidation, EachFaultIsNamed) {
  expectBuildError({"a", 0.0f, {translationTrack(Interpolation::Linear, {0.0f, 2.0f, 1.0f}, {{}, {}, {}})}, {}},
                   "animation 'a', track 0 (bone 'child'), translation key 2: time 1.000000 is before the previous");
  RawTrack ghost = translationTrack(Interpolation::Linear, {0.0f}, {{}});
  ghost.bone = "tail";
  expectBuildError({"a", 0.0f, {ghost}, {}}, "(bone 'tail'): the skeleton has no bone of that name");
  expectBuildError({"a", 0.0f, {translationTrack(Interpolation::Linear, {0.0f, 1.0f}, {{}})}, {}},
                   "2 key times but 1 values");
  expectBuildError({"a", 0.0f, {translationTrack(Interpolation::CubicSpline, {0.0f}, {{}})}, {}},
                   "in-tangent, value, out-tangent");
  expectBuildError({"a", 0.0f, {translationTrack(Interpolation::Linear, {std::nanf("")}, {{}})}, {}},
                   "the time is not finite");
  expectBuildError({"a", 0.0f, {translationTrack(Interpolation::Linear, {0.0f}, {{std::nanf(""), 0, 0}})}, {}},
                   "a value is not finite");
  expectBuildError({"a", -1.0f, {}, {}}, "duration");
  RawTrack twice = translationTrack(Interpolation::Linear, {0.0f}, {{}});
  expectBuildError({"a", 0.0f, {twice, twice}, {}}, "a second track for the same bone");
  RawTrack zero;
  zero.bone = "root";
  zero.rotation.times = {0.0f};
  zero.rotation.values = {glm::quat(0, 0, 0, 0)};
  expectBuildError({"a", 0.0f, {zero}, {}}, "a zero quaternion");
}

TEST(Playback, LoopClampAndPingPong) {
  EXPECT_DOUBLE_EQ(playbackTime(5.0, 2.0, PlaybackMode::Loop), 1.0);
  EXPECT_DOUBLE_EQ(playbackTime(-0.5, 2.0, PlaybackMode::Loop), 1.5);
  EXPECT_DOUBLE_EQ(playbackTime(5.0, 2.0, PlaybackMode::Clamp), 2.0);
  EXPECT_DOUBLE_EQ(playbackTime(-1.0, 2.0, PlaybackMode::Clamp), 0.0);
  EXPECT_DOUBLE_EQ(playbackTime(2.5, 2.0, PlaybackMode::PingPong), 1.5);
  EXPECT_DOUBLE_EQ(playbackTime(4.5, 2.0, PlaybackMode::PingPong), 0.5);
  EXPECT_DOUBLE_EQ(playbackTime(1.0, 0.0, PlaybackMode::Loop), 0.0);
  EXPECT_DOUBLE_EQ(playbackTime(std::nan(""), 2.0, PlaybackMode::Loop), 0.0);
}

TEST(Playback, LoopStepsThatAddUpToTheEndAreTheStart) {
  // 4 s of 1/60 s steps: the sum lands a rounding error away from 4.
  double clock = 0.0;
  for (int i = 0; i < 240; ++i) clock = playbackTime(clock + 1.0 / 60.0, 4.0, PlaybackMode::Loop);
  EXPECT_LT(clock, 1e-6);
  EXPECT_GE(clock, 0.0);
}

namespace skinview::anim {
namespace {

TEST(MorphWeights, BuildChecksEachTrackAndSamplingInterpolatesEveryWeight) {
  const Skeleton s = twoBones();
  // Set 1 has two targets; keys at 0 and 2.
  MorphTrack linear{1, 2, Interpolation::Linear, {0.0f, 2.0f}, {0.0f, 1.0f, 1.0f, -1.0f}};
  Result<Animation> a = buildAnimation({"m", 0.0f, {}, {linear}}, s, std::vector<uint32_t>{3, 2});
  ASSERT_TRUE(a) << a.error();
  EXPECT_FLOAT_EQ(a->duration, 2.0f);
  EXPECT_EQ(a->keyCount(), 2u);
  std::vector<float> weights = {9, 9, 9, 7, 7};  // set 0's three, then set 1's two
  const std::vector<uint32_t> first = {0, 3, 5};
  SamplingCache cache;
  ASSERT_TRUE(sampleMorphWeights(*a, 0.5f, cache, first, weights));
  EXPECT_EQ(weights, (std::vector<float>{9, 9, 9, 0.25f, 0.5f})) << "set 0 has no track and keeps its weights";
  ASSERT_TRUE(sampleMorphWeights(*a, 5.0f, cache, first, weights));
  EXPECT_EQ(weights[3], 1.0f);
  EXPECT_EQ(weights[4], -1.0f);
  // STEP holds the earlier key; CUBICSPLINE is the glTF Hermite per weight.
  MorphTrack step = linear;
  step.interpolation = Interpolation::Step;
  Result<Animation> b = buildAnimation({"s", 0.0f, {}, {step}}, s, std::vector<uint32_t>{3, 2});
  ASSERT_TRUE(b) << b.error();
  SamplingCache stepCache;
  ASSERT_TRUE(sampleMorphWeights(*b, 1.9f, stepCache, first, weights));
  EXPECT_EQ(weights[3], 0.0f);
  // Keys (in, value, out) per target: target 0 goes 0 -> 2 with tangents 1
  // (a straight line over dt = 2: w = t), target 1 stays 5 with flat tangents.
  MorphTrack cubic{1, 2, Interpolation::CubicSpline, {0.0f, 2.0f},
                   {0, 0, 0, 5, 1, 0, 1, 0, 2, 5, 0, 0}};
  Result<Animation> c = buildAnimation({"c", 0.0f, {}, {cubic}}, s, std::vector<uint32_t>{3, 2});
  ASSERT_TRUE(c) << c.error();
  SamplingCache cubicCache;
  ASSERT_TRUE(sampleMorphWeights(*c, 0.5f, cubicCache, first, weights));
  EXPECT_NEAR(weights[3], 0.5f, 1e-6f);
  EXPECT_NEAR(weights[4], 5.0f, 1e-6f);
}

TEST(MorphWeights, EachFaultIsNamed) {
  const Skeleton s = twoBones();
  const std::vector<uint32_t> targets = {2};
  auto expectFault = [&](MorphTrack track, const std::string& fragment) {
    Result<Animation> a = buildAnimation({"a", 0.0f, {}, {track}}, s, targets);
    ASSERT_FALSE(a) << fragment;
    EXPECT_NE(a.error().find(fragment), std::string::npos) << a.error();
  };
  const MorphTrack good{0, 2, Interpolation::Linear, {0.0f, 1.0f}, {0, 0, 1, 1}};
  MorphTrack t = good;
  t.set = 3;
  expectFault(t, "animation 'a', morph weights track 0: morph set 3 does not exist (the model has 1)");
  t = good;
  t.targets = 3;
  expectFault(t, "3 weights per key; morph set 0 has 2 targets");
  t = good;
  t.values.pop_back();
  expectFault(t, "2 key times but 3 values (expected 4)");
  t = good;
  t.times = {1.0f, 0.0f};
  expectFault(t, "key 1: time 0.000000 is before the previous key's 1.000000");
  t = good;
  t.values[2] = std::nanf("");
  expectFault(t, "key 1: a weight is not finite");
  Result<Animation> twice = buildAnimation({"a", 0.0f, {}, {good, good}}, s, targets);
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error().find("a second track for morph set 0"), std::string::npos) << twice.error();
}

}  // namespace
}  // namespace skinview::anim

