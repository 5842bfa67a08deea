#include "engine/util/stage_times.hpp"

#include <algorithm>

namespace skinview {

void StageTimes::add(std::string name, Clock::time_point start) {
  const Clock::time_point end = Clock::now();
  Stage stage;
  stage.name = std::move(name);
  stage.startMs = std::chrono::duration<double, std::milli>(start - origin_).count();
  stage.ms = std::chrono::duration<double, std::milli>(end - start).count();
  std::lock_guard lock(mutex_);
  stages_.push_back(std::move(stage));
}

std::vector<StageTimes::Stage> StageTimes::stages() const {
  std::vector<Stage> sorted;
  {
    std::lock_guard lock(mutex_);
    sorted = stages_;
  }
  std::stable_sort(sorted.begin(), sorted.end(), [](const Stage& a, const Stage& b) { return a.startMs < b.startMs; });
  return sorted;
}

}  // namespace skinview
