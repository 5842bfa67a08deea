#include "engine/util/worker_pool.hpp"

#include <sched.h>

#include <algorithm>

namespace skinview {

RangeSplit splitRange(size_t count, size_t threads, size_t grain, size_t align) {
  constexpr size_t kPartsPerThread = 4;
  RangeSplit split;
  const size_t parts = std::min(count / std::max<size_t>(grain, 1), threads * kPartsPerThread);
  if (threads < 2 || parts < 2) {
    split.step = count;
    return split;
  }
  align = std::max<size_t>(align, 1);
  const size_t perPart = (count + parts - 1) / parts;
  split.step = (perPart + align - 1) / align * align;
  split.parts = (count + split.step - 1) / split.step;
  return split;
}

WorkerPool::WorkerPool(unsigned threads) {
  for (unsigned i = 1; i < threads; ++i) workers_.emplace_back([this] { workerLoop(); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  for (std::thread& t : workers_) t.join();
}

unsigned WorkerPool::availableCores() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (sched_getaffinity(0, sizeof set, &set) == 0) return static_cast<unsigned>(std::max(1, CPU_COUNT(&set)));
  return std::max(1u, std::thread::hardware_concurrency());
}

size_t WorkerPool::takeParts() {
  size_t ran = 0;
  std::unique_lock lock(mutex_);
  while (fn_ != nullptr && next_ < parts_) {
    const size_t part = next_++;
    const std::function<void(size_t)>* fn = fn_;
    lock.unlock();
    (*fn)(part);
    ++ran;
    lock.lock();
    if (++finished_ == parts_) done_.notify_all();
  }
  return ran;
}

void WorkerPool::workerLoop() {
  unsigned seen = 0;
  for (;;) {
    {
      std::unique_lock lock(mutex_);
      wake_.wait(lock, [&] { return stopping_ || generation_ != seen; });
      if (stopping_) return;
      seen = generation_;
    }
    takeParts();
  }
}

void runParts(WorkerPool* pool, size_t parts, const std::function<void(size_t)>& fn) {
  if (pool != nullptr) {
    pool->run(parts, fn);
    return;
  }
  for (size_t i = 0; i < parts; ++i) fn(i);
}

void WorkerPool::run(size_t parts, const std::function<void(size_t)>& fn) {
  if (parts == 0) return;
  if (workers_.empty() || parts == 1) {
    for (size_t i = 0; i < parts; ++i) fn(i);
    return;
  }
  std::lock_guard turn(runMutex_);
  {
    std::lock_guard lock(mutex_);
    fn_ = &fn;
    parts_ = parts;
    next_ = 0;
    finished_ = 0;
    ++generation_;
  }
  wake_.notify_all();
  takeParts();
  std::unique_lock lock(mutex_);
  done_.wait(lock, [&] { return finished_ == parts_; });
  fn_ = nullptr;
}

}  // namespace skinview
