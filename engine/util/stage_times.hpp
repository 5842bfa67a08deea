#pragma once
// Wall-clock times of the named stages of one piece of work (a render from
// process start to its first picture), for the breakdown that `skinview
// render --timings` prints (scripts/bench shows it). Stages may run on several
// threads at once (the model loads while Vulkan starts): add() is
// thread-safe, and each stage keeps its start so that overlap shows.
#include <chrono>
#include <mutex>
#include <string>
#include <vector>

namespace skinview {

class StageTimes {
 public:
  using Clock = std::chrono::steady_clock;
  struct Stage {
    std::string name;
    double startMs = 0.0;  // from the origin
    double ms = 0.0;
  };

  explicit StageTimes(Clock::time_point origin = Clock::now()) : origin_(origin) {}

  // Records stage `name`, which ran from `start` until now.
  void add(std::string name, Clock::time_point start);
  // In the order they started.
  std::vector<Stage> stages() const;
  Clock::time_point origin() const { return origin_; }

 private:
  Clock::time_point origin_;
  mutable std::mutex mutex_;
  std::vector<Stage> stages_;
};

// Times its own scope as one stage; does nothing when `times` is null (the
// engine's callers that ask for no breakdown, every frame after the first).
// `name` is a string literal: nothing is allocated unless the stage is kept.
class StageTimer {
 public:
  StageTimer(StageTimes* times, const char* name) : times_(times), name_(name) {}
  ~StageTimer() { stop(); }
  StageTimer(const StageTimer&) = delete;
  StageTimer& operator=(const StageTimer&) = delete;
  // Ends the stage before the scope does; idempotent.
  void stop() {
    if (times_ != nullptr) times_->add(name_, start_);
    times_ = nullptr;
  }

 private:
  StageTimes* times_;
  const char* name_;
  StageTimes::Clock::time_point start_ = StageTimes::Clock::now();
};

}  // namespace skinview
