#pragma once
// The golden-image check as the commands offer it (`diff`, `render
// --reference`): the metric's tolerances as options, and its figures as JSON
// (docs/json.md, "comparison").
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include "engine/image/image_compare.hpp"

namespace skinview::app {

// --tolerance, --radius and --max-differing, into `t` (defaults: the metric's).
void addThresholdOptions(CLI::App& cmd, image::CompareThresholds& t);

// One comparison's figures and the thresholds it used.
nlohmann::json compareJson(const image::CompareResult& r, const image::CompareThresholds& t);

}  // namespace skinview::app
