#pragma once
// A fixed set of threads for data-parallel work: run(parts, fn) calls
// fn(0) .. fn(parts - 1) spread over the pool's workers and the calling
// thread, and returns when every call has. Meant for splitting one job over
// the cores (a frame's CPU skinning: skin::skinFast's `pool`), in the spirit
// of ozz-animation's jobs: the work function knows nothing of threads, only
// of the part it is given.
//
// A pool of size 1 has no workers and runs everything on the caller. One run
// at a time: concurrent callers of run() take turns. fn must not throw (the
// engine reports errors as Results, and a part's failure is the caller's to
// record).
#include <algorithm>
#include <condition_variable>
#include <cstddef>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace skinview {

// How `count` items split over `threads` threads: parts of at least `grain`
// items, a few per thread (so that a thread the machine slows down does not
// hold up the rest), each `step` items long (a multiple of `align`) but the
// last. One part (parts <= 1): run it on the caller.
struct RangeSplit {
  size_t parts = 1;
  size_t step = 0;
  size_t first(size_t part) const { return part * step; }
  size_t size(size_t part, size_t count) const { return std::min(step, count - part * step); }
};
RangeSplit splitRange(size_t count, size_t threads, size_t grain, size_t align = 1);

class WorkerPool {
 public:
  // `threads` counts the caller: threads - 1 workers are started (0 and 1
  // alike mean none).
  explicit WorkerPool(unsigned threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  // Threads that take part in a run, the caller included.
  unsigned size() const { return static_cast<unsigned>(workers_.size()) + 1; }

  void run(size_t parts, const std::function<void(size_t)>& fn);

  // The cores this process may use (the affinity mask, which a batch
  // scheduler or taskset narrows; hardware_concurrency otherwise), at least 1.
  static unsigned availableCores();

 private:
  void workerLoop();
  // Takes parts of the current run until none is left; returns how many it ran.
  size_t takeParts();

  std::mutex runMutex_;  // one run at a time
  std::mutex mutex_;
  std::condition_variable wake_;
  std::condition_variable done_;
  std::vector<std::thread> workers_;
  const std::function<void(size_t)>* fn_ = nullptr;  // the current run's, while one is going
  size_t parts_ = 0;
  size_t next_ = 0;      // the next part to hand out
  size_t finished_ = 0;  // parts that have returned
  unsigned generation_ = 0;  // bumped by every run, so that a worker takes part once
  bool stopping_ = false;
};

// pool->run(parts, fn), or every part on the caller when `pool` is null: for
// the engine's functions that take an optional pool.
void runParts(WorkerPool* pool, size_t parts, const std::function<void(size_t)>& fn);

}  // namespace skinview
