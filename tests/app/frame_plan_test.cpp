#include "app/frame_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace skinview::app {
namespace {

#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE(std::string(haystack).find(needle), std::string::npos) << "'" << (haystack) << "' lacks '" << (needle) << "'"

// The arm's flex: 2 s.
FrameRequest flex() {
  FrameRequest r;
  r.animationDuration = 2.0f;
  r.animationName = "flex";
  return r;
}

FramePlan plan(const FrameRequest& r) {
  Result<FramePlan> p = planFrames(r);
  EXPECT_TRUE(p.ok()) << p.error();
  return p.ok() ? *p : FramePlan{};
}

std::string planError(const FrameRequest& r) {
  Result<FramePlan> p = planFrames(r);
  EXPECT_FALSE(p.ok());
  return p.ok() ? std::string() : p.error();
}

std::vector<uint32_t> numbers(const FramePlan& p) {
  std::vector<uint32_t> n;
  for (const PlannedFrame& f : p.frames) n.push_back(f.number);
  return n;
}

TEST(FramePlan, NoOptionsIsAStillAtThirtyPercentOfTheAnimation) {
  const FramePlan p = plan(flex());
  EXPECT_EQ(p.kind, PlanKind::Still);
  ASSERT_EQ(p.frames.size(), 1u);
  EXPECT_FLOAT_EQ(p.frames[0].seconds, 0.6f);
  EXPECT_EQ(p.frames[0].number, 18u);  // 0.6 s at 30 frames/s
  EXPECT_EQ(p.totalFrames, 1u);
  EXPECT_TRUE(p.warnings.empty());
  EXPECT_FLOAT_EQ(defaultStillSeconds(std::nullopt), 0.0f);
  EXPECT_FLOAT_EQ(defaultStillSeconds(5.0f), 1.5f);
}

TEST(FramePlan, BindPoseStillIsAtZero) {
  const FramePlan p = plan(FrameRequest{});
  ASSERT_EQ(p.frames.size(), 1u);
  EXPECT_EQ(p.frames[0].seconds, 0.0f);
  EXPECT_EQ(p.frames[0].number, 0u);
}

TEST(FramePlan, TimeIsAStillAtThatTimeNumberedAtFps) {
  FrameRequest r = flex();
  r.time = 0.5f;
  const FramePlan p = plan(r);
  EXPECT_EQ(p.kind, PlanKind::Still);
  ASSERT_EQ(p.frames.size(), 1u);
  EXPECT_EQ(p.frames[0].seconds, 0.5f);
  EXPECT_EQ(p.frames[0].requestedSeconds, 0.5f);
  EXPECT_EQ(p.frames[0].number, 15u);
  EXPECT_EQ(p.frames[0].azimuthOffsetDegrees, 0.0f);
}

TEST(FramePlan, FramesWritesExactlyTheFramesAskedFor) {
  FrameRequest r = flex();
  r.frames = {{10, 14}};
  r.fps = 24.0f;
  const FramePlan p = plan(r);
  EXPECT_EQ(p.kind, PlanKind::Sequence);
  EXPECT_EQ(numbers(p), (std::vector<uint32_t>{10, 11, 12, 13, 14}));
  for (size_t i = 0; i < p.frames.size(); ++i) {
    EXPECT_FLOAT_EQ(p.frames[i].seconds, static_cast<float>(10 + i) / 24.0f);
    EXPECT_EQ(p.frames[i].index, i);
  }
  EXPECT_EQ(p.totalFrames, 5u);
  EXPECT_EQ(p.largestFrameNumber, 14u);
  EXPECT_TRUE(p.warnings.empty());
}

TEST(FramePlan, DurationIsALoopOfExactlyThatLength) {
  FrameRequest r = flex();
  r.duration = 1.0f;
  const FramePlan p = plan(r);
  ASSERT_EQ(p.frames.size(), 30u);  // 0 .. 29: frame 30 would repeat frame 0 of the loop
  EXPECT_EQ(p.frames.front().number, 0u);
  EXPECT_EQ(p.frames.back().number, 29u);
  EXPECT_FLOAT_EQ(p.frames.back().seconds, 29.0f / 30.0f);
  r.duration = 0.05f;  // 1.5 frames rounds to 2
  EXPECT_EQ(plan(r).frames.size(), 2u);
}

TEST(FramePlan, WholeAnimationByDefaultIncludesBothEnds) {
  FrameRequest r = flex();
  r.wholeAnimationByDefault = true;
  const FramePlan p = plan(r);
  EXPECT_EQ(p.kind, PlanKind::Sequence);
  ASSERT_EQ(p.frames.size(), 61u);
  EXPECT_EQ(p.frames.back().number, 60u);
  EXPECT_FLOAT_EQ(p.frames.back().seconds, 2.0f);
  EXPECT_TRUE(p.warnings.empty());
  // A duration a hair below a whole frame still reaches it (floor(d * fps + 1e-4)).
  r.animationDuration = 59.99999f / 30.0f;
  EXPECT_EQ(plan(r).frames.size(), 61u);
  EXPECT_TRUE(plan(r).warnings.empty());
  // The bind pose: one frame.
  FrameRequest bind;
  bind.wholeAnimationByDefault = true;
  EXPECT_EQ(plan(bind).kind, PlanKind::Still);
  EXPECT_EQ(plan(bind).frames.size(), 1u);
}

TEST(FramePlan, TimeWinsOverWholeAnimationByDefault) {
  FrameRequest r = flex();
  r.wholeAnimationByDefault = true;
  r.time = 1.0f;
  EXPECT_EQ(plan(r).frames.size(), 1u);
}

TEST(FramePlan, TurntableWithoutRangeOrbitsAtOneTime) {
  FrameRequest r = flex();
  r.turntable = 8;
  r.wholeAnimationByDefault = true;  // {frame} in --out: the turntable still decides
  const FramePlan p = plan(r);
  EXPECT_EQ(p.kind, PlanKind::Sequence);
  ASSERT_EQ(p.frames.size(), 8u);
  for (uint32_t i = 0; i < 8; ++i) {
    EXPECT_EQ(p.frames[i].number, i);
    EXPECT_FLOAT_EQ(p.frames[i].seconds, 0.6f);
    EXPECT_FLOAT_EQ(p.frames[i].azimuthOffsetDegrees, 45.0f * static_cast<float>(i));
  }
  r.time = 0.25f;
  EXPECT_FLOAT_EQ(plan(r).frames[3].seconds, 0.25f);
}

TEST(FramePlan, TurntableWithARangeAdvancesPerFrameAndWraps) {
  FrameRequest r = flex();
  r.frames = {{5, 14}};
  r.turntable = 4;
  const FramePlan p = plan(r);
  ASSERT_EQ(p.frames.size(), 10u);
  const float expected[] = {0, 90, 180, 270, 0, 90, 180, 270, 0, 90};
  for (size_t i = 0; i < 10; ++i) {
    EXPECT_FLOAT_EQ(p.frames[i].azimuthOffsetDegrees, expected[i]) << i;
    EXPECT_EQ(p.frames[i].number, 5 + i);
  }
  for (const PlannedFrame& f : p.frames) EXPECT_LT(f.azimuthOffsetDegrees, 360.0f);
}

TEST(FramePlan, ShardsCoverEveryFrameExactlyOnce) {
  for (uint32_t total : {1u, 2u, 3u, 7u, 10u, 61u, 100u, 997u}) {
    for (uint32_t shards : {1u, 2u, 3u, 4u, 7u, 8u, 16u, 61u, 150u, 1000u}) {
      FrameRequest r = flex();
      r.frames = {{100, 100 + total - 1}};
      std::vector<int> seen(total, 0);
      uint32_t expectedFirst = 0;
      for (uint32_t k = 1; k <= shards; ++k) {
        r.shard = {{k, shards}};
        const FramePlan p = plan(r);
        EXPECT_EQ(p.totalFrames, total);
        EXPECT_EQ(p.largestFrameNumber, 100 + total - 1);  // the same width for every shard
        EXPECT_EQ(p.firstIndexInSequence, expectedFirst) << total << " " << k << "/" << shards;
        // Balanced: sizes differ by at most one.
        EXPECT_GE(p.frames.size(), total / shards);
        EXPECT_LE(p.frames.size(), total / shards + 1);
        EXPECT_EQ(p.emptyShard(), p.frames.empty());
        for (const PlannedFrame& f : p.frames) {
          ASSERT_LT(f.index, total);
          EXPECT_EQ(f.number, 100 + f.index);
          ++seen[f.index];
        }
        expectedFirst += static_cast<uint32_t>(p.frames.size());
      }
      for (uint32_t i = 0; i < total; ++i) EXPECT_EQ(seen[i], 1) << "frame " << i << " of " << total << ", " << shards;
    }
  }
}

TEST(FramePlan, ShardsOfMoreThanTheFramesLeaveSomeEmpty) {
  FrameRequest r = flex();
  r.frames = {{0, 2}};
  r.shard = {{1, 5}};
  EXPECT_TRUE(plan(r).emptyShard());
  r.shard = {{2, 5}};
  EXPECT_EQ(numbers(plan(r)), std::vector<uint32_t>{0});
}

TEST(FramePlan, ContactSheetSpreadsCellsOverTheWholeAnimation) {
  FrameRequest r = flex();
  r.contactSheet = {{3, 2}};
  const FramePlan p = plan(r);
  EXPECT_EQ(p.kind, PlanKind::ContactSheet);
  EXPECT_EQ(p.sheetColumns, 3u);
  EXPECT_EQ(p.sheetRows, 2u);
  ASSERT_EQ(p.frames.size(), 6u);
  for (uint32_t i = 0; i < 6; ++i) {
    EXPECT_FLOAT_EQ(p.frames[i].seconds, 0.4f * static_cast<float>(i));
    EXPECT_EQ(p.frames[i].index, i);
    EXPECT_EQ(p.frames[i].number, 12 * i);
  }
  // The last cell is the animation's end even when it falls between frames.
  r.animationDuration = 2.05f;
  EXPECT_FLOAT_EQ(plan(r).frames.back().seconds, 2.05f);
  EXPECT_TRUE(plan(r).warnings.empty());
}

TEST(FramePlan, ContactSheetOverARangeIncludesBothEnds) {
  FrameRequest r = flex();
  r.frames = {{30, 60}};
  r.contactSheet = {{2, 2}};
  const FramePlan p = plan(r);
  ASSERT_EQ(p.frames.size(), 4u);
  EXPECT_FLOAT_EQ(p.frames.front().seconds, 1.0f);
  EXPECT_FLOAT_EQ(p.frames[1].seconds, 1.0f + 1.0f / 3.0f);  // evenly, between whole frames
  EXPECT_FLOAT_EQ(p.frames.back().seconds, 2.0f);
  EXPECT_EQ(p.frames.back().number, 60u);
  // A turntable sheet: the azimuth spreads over the orbit's frames.
  FrameRequest t = flex();
  t.turntable = 9;
  t.contactSheet = {{3, 1}};
  const FramePlan orbit = plan(t);
  ASSERT_EQ(orbit.frames.size(), 3u);
  EXPECT_FLOAT_EQ(orbit.frames[1].azimuthOffsetDegrees, 160.0f);  // position 4 of 0..8
  EXPECT_FLOAT_EQ(orbit.frames[2].azimuthOffsetDegrees, 320.0f);
  // One cell is the first frame.
  r.contactSheet = {{1, 1}};
  EXPECT_EQ(numbers(plan(r)), std::vector<uint32_t>{30});
}

TEST(FramePlan, PastTheEndWarnsOnceAndClamps) {
  FrameRequest r = flex();
  r.time = 5.0f;
  FramePlan p = plan(r);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings[0], "--time 5 is past the end of 'flex' (2 s): the last pose is shown");
  EXPECT_EQ(p.frames[0].seconds, 2.0f);
  EXPECT_EQ(p.frames[0].requestedSeconds, 5.0f);

  r = flex();
  r.frames = {{0, 90}};
  p = plan(r);
  ASSERT_EQ(p.warnings.size(), 1u);
  EXPECT_EQ(p.warnings[0],
            "--frames 0:90: frames 61..90 (2.033..3 s) are past the end of 'flex' (2 s): the last pose is shown");
  EXPECT_EQ(p.frames[60].seconds, 2.0f);
  EXPECT_EQ(p.frames[61].seconds, 2.0f);
  EXPECT_EQ(p.frames[90].seconds, 2.0f);
  EXPECT_FLOAT_EQ(p.frames[90].requestedSeconds, 3.0f);

  r.frames = {{0, 61}};
  EXPECT_EQ(plan(r).warnings.at(0),
            "--frames 0:61: frame 61 (2.033 s) is past the end of 'flex' (2 s): the last pose is shown");

  r = flex();
  r.duration = 3.0f;
  EXPECT_CONTAINS(plan(r).warnings.at(0), "--duration 3: frames 61..89");

  // A shard warns about its own frames only.
  r = flex();
  r.frames = {{0, 90}};
  r.shard = {{1, 2}};
  EXPECT_TRUE(plan(r).warnings.empty());
  r.shard = {{2, 2}};
  EXPECT_CONTAINS(plan(r).warnings.at(0), "frames 61..90");

  r = flex();
  r.frames = {{30, 90}};
  r.contactSheet = {{2, 2}};
  EXPECT_CONTAINS(plan(r).warnings.at(0), "--frames 30:90: cells 3..4 of 4 (2.333..3 s) are past the end of 'flex'");

  // The bind pose has no end.
  FrameRequest bind;
  bind.time = 100.0f;
  EXPECT_TRUE(plan(bind).warnings.empty());
  EXPECT_EQ(plan(bind).frames[0].seconds, 100.0f);
}

TEST(FramePlan, ExclusiveOptionsAreErrorsNamingBoth) {
  FrameRequest r = flex();
  r.time = 1.0f;
  r.frames = {{0, 3}};
  std::string e = planError(r);
  EXPECT_CONTAINS(e, "--time");
  EXPECT_CONTAINS(e, "--frames");
  r.frames.reset();
  r.duration = 1.0f;
  e = planError(r);
  EXPECT_CONTAINS(e, "--time");
  EXPECT_CONTAINS(e, "--duration");
  r.time.reset();
  r.frames = {{0, 3}};
  e = planError(r);
  EXPECT_CONTAINS(e, "--frames");
  EXPECT_CONTAINS(e, "--duration");

  r = flex();
  r.contactSheet = {{2, 2}};
  r.shard = {{1, 1}};
  e = planError(r);
  EXPECT_CONTAINS(e, "--contact-sheet");
  EXPECT_CONTAINS(e, "--shard");
  r.shard.reset();
  r.time = 1.0f;
  e = planError(r);
  EXPECT_CONTAINS(e, "--contact-sheet");
  EXPECT_CONTAINS(e, "--time 1");
  r.turntable = 12;  // an orbit around that moment is fine
  EXPECT_TRUE(planFrames(r).ok());
}

TEST(FramePlan, BadValuesAreErrorsNamingTheOption) {
  const auto errorOf = [](auto change) {
    FrameRequest r = flex();
    change(r);
    return planError(r);
  };
  for (float fps : {0.0f, -1.0f, 1000.5f, INFINITY, NAN}) {
    EXPECT_CONTAINS(errorOf([&](FrameRequest& r) { r.fps = fps; }), "--fps");
  }
  EXPECT_TRUE(planFrames([] { FrameRequest r = flex(); r.fps = 1000.0f; return r; }()).ok());
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.time = -1.0f; }), "--time -1 is negative");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.time = INFINITY; }), "--time inf is not finite");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.time = NAN; }), "--time");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.time = 1e20f; }), "--time 1e+20 is too large");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.duration = 0.0f; }), "--duration 0 must be above 0 s");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.duration = -2.0f; }), "--duration -2");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.duration = NAN; }), "--duration");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.duration = 0.01f; }), "--duration 0.01 is shorter than half a frame");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.duration = 5000.0f; }),
                  "--duration 5000 at 30 frames/s is 150000 frames: at most 100000");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.frames = {{0, 100000}}; }),
                  "--frames 0:100000 is 100001 frames: at most 100000");
  EXPECT_TRUE(planFrames([] { FrameRequest r = flex(); r.frames = {{0, 99999}}; return r; }()).ok());
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.frames = {{9, 3}}; }), "--frames 9:3");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.turntable = 0u; }), "--turntable 0 is out of range");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.turntable = 100001u; }), "--turntable 100001");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.contactSheet = {{0, 3}}; }), "--contact-sheet 0x3 is out of range");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.contactSheet = {{65, 1}}; }), "--contact-sheet 65x1");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.shard = {{0, 3}}; }), "--shard 0/3 is out of range");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) { r.shard = {{4, 3}}; }), "--shard 4/3");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) {
                    r.animationDuration = 4000.0f;
                    r.wholeAnimationByDefault = true;
                  }),
                  "the whole animation 'flex' (4000 s) at 30 frames/s is 120001 frames: at most 100000");
  EXPECT_CONTAINS(errorOf([](FrameRequest& r) {
                    r.frames = {{3, 3}};
                    r.contactSheet = {{2, 1}};
                  }),
                  "--contact-sheet 2x1 spreads 2 cells over a range, but --frames 3:3 is a single frame");
  FrameRequest bind;
  bind.contactSheet = {{2, 2}};
  EXPECT_CONTAINS(planError(bind), "the bind pose is a single frame");
}

TEST(FramePattern, FrameIsZeroPaddedToTheGivenDigits) {
  EXPECT_EQ(*frameFileName("out/f{frame}.png", 12, 4), "out/f0012.png");
  EXPECT_EQ(*frameFileName("f{frame}.png", 123456, 4), "f123456.png");  // never cut
  EXPECT_EQ(*frameFileName("f{frame:2}_{frame}_{frame:6}.png", 7, 5), "f07_00007_000007.png");
  EXPECT_EQ(*frameFileName("{x}/{}/{frame}{", 3, 4), "{x}/{}/0003{");
  EXPECT_EQ(*frameFileName("plain.png", 3, 4), "plain.png");
}

TEST(FramePattern, MalformedPlaceholdersAreErrorsNamingThePattern) {
  for (const char* bad : {"f{frame.png", "f{frame", "f{frame:x}.png", "f{frame:0}.png", "f{frame:10}.png",
                          "f{frame:}.png", "f{frames}.png"}) {
    Result<std::string> r = frameFileName(bad, 1, 4);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_CONTAINS(r.error(), std::string("--out '") + bad + "'");
    EXPECT_CONTAINS(r.error(), "{frame:W}");
    EXPECT_FALSE(checkFramePattern(bad, false).ok()) << bad;
  }
}

TEST(FramePattern, SequencesNeedFrameInTheName) {
  EXPECT_TRUE(checkFramePattern("one.png", false).ok());
  EXPECT_TRUE(checkFramePattern("f_{frame}.png", false).ok());
  EXPECT_TRUE(checkFramePattern("f_{frame:3}.png", true).ok());
  Result<void> r = checkFramePattern("arm.png", true);
  ASSERT_FALSE(r.ok());
  EXPECT_CONTAINS(r.error(), "--out 'arm.png' has no {frame}");
  EXPECT_CONTAINS(r.error(), "--out frames/arm_{frame}.png");
  EXPECT_TRUE(hasFramePlaceholder("a{frame}"));
  EXPECT_TRUE(hasFramePlaceholder("a{frame:3}"));
  EXPECT_FALSE(hasFramePlaceholder("a{Frame}"));
}

TEST(FramePattern, DigitsAreAtLeastFourAndFitTheWholeSequence) {
  FramePlan p;
  p.largestFrameNumber = 60;
  EXPECT_EQ(frameNumberDigits(p), 4u);
  p.largestFrameNumber = 12345;
  EXPECT_EQ(frameNumberDigits(p), 5u);
  FrameRequest r = flex();
  r.frames = {{0, 10000}};
  r.shard = {{1, 100}};  // this shard's frames are all below 1000
  EXPECT_EQ(frameNumberDigits(plan(r)), 5u);
}

TEST(FrameOptionParsing, FrameRanges) {
  EXPECT_EQ(*parseFrameRange("3:9"), (std::pair<uint32_t, uint32_t>{3, 9}));
  EXPECT_EQ(*parseFrameRange("0:0"), (std::pair<uint32_t, uint32_t>{0, 0}));
  for (const char* bad : {"9:3", "x", "", ":", "1:", ":2", "-1:3", "1:2:3", "1.5:3", "1234567890:1234567891", " 1:2"}) {
    Result<std::pair<uint32_t, uint32_t>> r = parseFrameRange(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_CONTAINS(r.error(), std::string("--frames '") + bad + "': expected FIRST:LAST");
  }
}

TEST(FrameOptionParsing, ContactSheetGrids) {
  EXPECT_EQ(*parseContactSheet("4x3"), (std::pair<uint32_t, uint32_t>{4, 3}));
  EXPECT_EQ(*parseContactSheet("64X64"), (std::pair<uint32_t, uint32_t>{64, 64}));
  for (const char* bad : {"4", "x3", "4x", "4*3", "a x b", ""}) {
    Result<std::pair<uint32_t, uint32_t>> r = parseContactSheet(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_CONTAINS(r.error(), std::string("--contact-sheet '") + bad + "' is not COLSxROWS");
  }
  for (const char* range : {"0x3", "3x0", "65x2", "2x65"}) {
    Result<std::pair<uint32_t, uint32_t>> r = parseContactSheet(range);
    ASSERT_FALSE(r.ok()) << range;
    EXPECT_CONTAINS(r.error(), std::string("--contact-sheet ") + range + " is out of range: columns and rows from 1 to 64");
  }
}

TEST(FrameOptionParsing, Shards) {
  EXPECT_EQ(*parseShard("2/8"), (std::pair<uint32_t, uint32_t>{2, 8}));
  EXPECT_EQ(*parseShard("1/1"), (std::pair<uint32_t, uint32_t>{1, 1}));
  for (const char* bad : {"2", "/8", "2/", "2-8", "a/b", ""}) {
    Result<std::pair<uint32_t, uint32_t>> r = parseShard(bad);
    ASSERT_FALSE(r.ok()) << bad;
    EXPECT_CONTAINS(r.error(), std::string("--shard '") + bad + "' is not K/N");
  }
  for (const char* range : {"0/3", "4/3", "1/0"}) {
    Result<std::pair<uint32_t, uint32_t>> r = parseShard(range);
    ASSERT_FALSE(r.ok()) << range;
    EXPECT_CONTAINS(r.error(), std::string("--shard ") + range + " is out of range: K/N needs 1 <= K <= N");
  }
}

}  // namespace
}  // namespace skinview::app

// --shard auto: K/N from a batch scheduler's variables, in the order
// Slurm, Kubernetes, GNU parallel; every bad or missing value named.
namespace {
skinview::app::EnvironmentLookup environmentOf(std::map<std::string, std::string> vars) {
  return [vars = std::move(vars)](const char* name) -> std::optional<std::string> {
    const auto it = vars.find(name);
    return it == vars.end() ? std::nullopt : std::optional<std::string>(it->second);
  };
}
}  // namespace

TEST(ShardFromScheduler, SlurmArraysWithCountMaxAndStep) {
  using skinview::app::shardFromScheduler;
  using Shard = std::pair<uint32_t, uint32_t>;
  auto r = shardFromScheduler(environmentOf({{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "0"},
                                             {"SLURM_ARRAY_TASK_MAX", "3"}}),
                              std::nullopt);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(*r, (Shard{3, 4}));
  // --array=10-40:10: tasks 10, 20, 30, 40.
  r = shardFromScheduler(environmentOf({{"SLURM_ARRAY_TASK_ID", "30"}, {"SLURM_ARRAY_TASK_MIN", "10"},
                                        {"SLURM_ARRAY_TASK_MAX", "40"}, {"SLURM_ARRAY_TASK_STEP", "10"}}),
                         4u);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(*r, (Shard{3, 4}));
  r = shardFromScheduler(environmentOf({{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_COUNT", "8"}}), std::nullopt);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(*r, (Shard{2, 8}));
  // Slurm wins over the others when several are set.
  r = shardFromScheduler(environmentOf({{"SLURM_ARRAY_TASK_ID", "0"}, {"SLURM_ARRAY_TASK_COUNT", "2"},
                                        {"JOB_COMPLETION_INDEX", "1"}, {"PARALLEL_SEQ", "2"}}),
                         2u);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(*r, (Shard{1, 2}));
}

TEST(ShardFromScheduler, KubernetesAndParallelNeedTheCount) {
  using skinview::app::shardFromScheduler;
  using Shard = std::pair<uint32_t, uint32_t>;
  auto r = shardFromScheduler(environmentOf({{"JOB_COMPLETION_INDEX", "0"}}), 4u);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(*r, (Shard{1, 4}));
  r = shardFromScheduler(environmentOf({{"PARALLEL_SEQ", "4"}}), 4u);
  ASSERT_TRUE(r) << r.error();
  EXPECT_EQ(*r, (Shard{4, 4}));
  r = shardFromScheduler(environmentOf({{"JOB_COMPLETION_INDEX", "0"}}), std::nullopt);
  ASSERT_FALSE(r);
  EXPECT_CONTAINS(r.error(), "JOB_COMPLETION_INDEX (a Kubernetes Indexed Job) is set; give the job's completions with --shard-count N");
  r = shardFromScheduler(environmentOf({{"PARALLEL_SEQ", "1"}}), std::nullopt);
  ASSERT_FALSE(r);
  EXPECT_CONTAINS(r.error(), "PARALLEL_SEQ (GNU parallel) is set; give the job count with --shard-count N");
}

TEST(ShardFromScheduler, MissingOrInconsistentVariablesAreNamed) {
  using skinview::app::shardFromScheduler;
  const struct {
    std::map<std::string, std::string> vars;
    std::optional<uint32_t> count;
    const char* message;
  } cases[] = {
      {{}, std::nullopt, "none of SLURM_ARRAY_TASK_ID (a Slurm job array), JOB_COMPLETION_INDEX (a Kubernetes Indexed Job) or PARALLEL_SEQ (GNU parallel) is set"},
      {{{"SLURM_ARRAY_TASK_ID", "x1"}}, std::nullopt, "SLURM_ARRAY_TASK_ID='x1' is not a whole number"},
      {{{"SLURM_ARRAY_TASK_ID", "3"}}, std::nullopt, "neither SLURM_ARRAY_TASK_COUNT nor SLURM_ARRAY_TASK_MAX"},
      {{{"SLURM_ARRAY_TASK_ID", "5"}, {"SLURM_ARRAY_TASK_COUNT", "4"}}, std::nullopt, "gives task 5 of 4 (counting from 0): past the last"},
      {{{"SLURM_ARRAY_TASK_ID", "1"}, {"SLURM_ARRAY_TASK_MAX", "3"}}, 8u, "the Slurm array has 4 tasks but --shard-count says 8"},
      {{{"SLURM_ARRAY_TASK_ID", "15"}, {"SLURM_ARRAY_TASK_MIN", "10"}, {"SLURM_ARRAY_TASK_STEP", "10"}, {"SLURM_ARRAY_TASK_MAX", "40"}},
       std::nullopt, "SLURM_ARRAY_TASK_ID=15 is not MIN 10 plus a multiple of STEP 10"},
      {{{"SLURM_ARRAY_TASK_ID", "2"}, {"SLURM_ARRAY_TASK_MIN", "5"}}, std::nullopt, "SLURM_ARRAY_TASK_MIN='5' is not a whole number from 0 to 2"},
      {{{"JOB_COMPLETION_INDEX", "4"}}, 4u, "JOB_COMPLETION_INDEX=4 with --shard-count 4 gives task 4 of 4"},
      {{{"PARALLEL_SEQ", "0"}}, 4u, "PARALLEL_SEQ='0' is not a whole number from 1"},
  };
  for (const auto& c : cases) {
    auto r = shardFromScheduler(environmentOf(c.vars), c.count);
    ASSERT_FALSE(r) << c.message;
    EXPECT_CONTAINS(r.error(), "--shard auto: ");
    EXPECT_CONTAINS(r.error(), c.message);
  }
}
