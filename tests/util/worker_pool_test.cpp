#include "engine/util/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <set>
#include <thread>
#include <vector>

namespace skinview {
namespace {

TEST(WorkerPool, RunsEveryPartOnceAndReturnsWhenAllHave) {
  for (unsigned threads : {0u, 1u, 2u, 7u}) {
    WorkerPool pool(threads);
    EXPECT_EQ(pool.size(), std::max(1u, threads));
    for (size_t parts : {size_t{0}, size_t{1}, size_t{2}, size_t{13}, size_t{1000}}) {
      std::vector<std::atomic<int>> calls(parts);
      pool.run(parts, [&](size_t i) { calls[i].fetch_add(1); });
      for (size_t i = 0; i < parts; ++i) ASSERT_EQ(calls[i].load(), 1) << "part " << i << " of " << parts;
    }
  }
}

TEST(WorkerPool, SpreadsPartsOverItsThreads) {
  WorkerPool pool(3);
  std::mutex m;
  std::set<std::thread::id> seen;
  std::atomic<int> waiting{0};
  // Three parts that each wait until all three have started: they can only
  // finish when three threads run them at once.
  pool.run(3, [&](size_t) {
    {
      std::lock_guard lock(m);
      seen.insert(std::this_thread::get_id());
    }
    waiting.fetch_add(1);
    while (waiting.load() < 3) std::this_thread::yield();
  });
  EXPECT_EQ(seen.size(), 3u);
}

TEST(WorkerPool, ConcurrentCallersTakeTurns) {
  WorkerPool pool(2);
  std::atomic<long> sum{0};
  std::vector<std::thread> callers;
  for (int c = 0; c < 4; ++c) {
    callers.emplace_back([&] {
      for (int k = 0; k < 50; ++k) pool.run(10, [&](size_t i) { sum.fetch_add(static_cast<long>(i)); });
    });
  }
  for (std::thread& t : callers) t.join();
  EXPECT_EQ(sum.load(), 4L * 50L * 45L);
}

TEST(WorkerPool, AvailableCoresIsAtLeastOne) { EXPECT_GE(WorkerPool::availableCores(), 1u); }

}  // namespace
}  // namespace skinview

namespace skinview {
namespace {

TEST(SplitRange, CoversTheRangeInAlignedPartsOfAtLeastTheGrain) {
  for (size_t count : {size_t{0}, size_t{10}, size_t{1000}, size_t{100003}, size_t{1u << 20}}) {
    for (size_t threads : {size_t{1}, size_t{2}, size_t{3}, size_t{8}}) {
      const RangeSplit split = splitRange(count, threads, 1000, 16);
      if (threads == 1 || count < 2000) {
        EXPECT_EQ(split.parts, 1u) << count << " items, " << threads << " threads";
        continue;
      }
      EXPECT_GE(split.parts, 2u);
      EXPECT_LE(split.parts, threads * 4);
      EXPECT_EQ(split.step % 16, 0u);
      size_t covered = 0;
      for (size_t p = 0; p < split.parts; ++p) {
        EXPECT_EQ(split.first(p), covered);
        EXPECT_GT(split.size(p, count), 0u);
        covered += split.size(p, count);
      }
      EXPECT_EQ(covered, count) << count << " items, " << threads << " threads";
    }
  }
}

}  // namespace
}  // namespace skinview
