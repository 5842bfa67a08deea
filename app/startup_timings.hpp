#pragma once
// The breakdown `skinview render --timings` prints: where the command's time
// went, stage by stage, up to its first picture (with when
// each started, so that stages that overlap, Vulkan starting while the model
// loads, show as such), and the peak memory of the process.
#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/util/stage_times.hpp"

namespace skinview::app {

// The process's peak resident memory so far (getrusage), in bytes.
uint64_t peakResidentBytes();

// "where the time went (ms from the start of the command):" then one line per
// stage, "   at   12.3  +  45.6  model load and image decode", then the total
// and the peak memory.
std::string formatTimings(const StageTimes& times, double totalMs);

// {"stages": [{"name", "startMs", "ms"}...], "totalMs", "peakMemoryBytes"}.
nlohmann::json timingsJson(const StageTimes& times, double totalMs);

}  // namespace skinview::app
