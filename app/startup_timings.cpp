#include "app/startup_timings.hpp"

#include <sys/resource.h>

#include <fmt/format.h>

namespace skinview::app {

uint64_t peakResidentBytes() {
  rusage usage{};
  if (getrusage(RUSAGE_SELF, &usage) != 0) return 0;
  return static_cast<uint64_t>(usage.ru_maxrss) * 1024u;  // Linux: kibibytes
}

std::string formatTimings(const StageTimes& times, double totalMs) {
  std::string text = "where the time went (ms from the start of the command; stages may overlap):\n";
  for (const StageTimes::Stage& s : times.stages()) {
    text += fmt::format("  at {:7.1f}  {:7.1f} ms  {}\n", s.startMs, s.ms, s.name);
  }
  text += fmt::format("  total {:.1f} ms, peak memory {:.1f} MiB\n", totalMs,
                      static_cast<double>(peakResidentBytes()) / (1024.0 * 1024.0));
  return text;
}

nlohmann::json timingsJson(const StageTimes& times, double totalMs) {
  nlohmann::json stages = nlohmann::json::array();
  for (const StageTimes::Stage& s : times.stages()) {
    stages.push_back({{"name", s.name}, {"startMs", s.startMs}, {"ms", s.ms}});
  }
  return {{"stages", stages}, {"totalMs", totalMs}, {"peakMemoryBytes", peakResidentBytes()}};
}

}  // namespace skinview::app
