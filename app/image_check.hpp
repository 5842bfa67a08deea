#pragma once
// The golden-image check as the commands offer it (`diff`, `render
// --reference`): the metric's tolerances as options, and its figures as JSON
// (docs/json.md, "comparison").
#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <string>

#include "engine/image/image.hpp"
#include "engine/image/image_compare.hpp"
#include "engine/util/result.hpp"

namespace skinview::app {

// --tolerance, --radius and --max-differing, into `t` (defaults: the metric's).
void addThresholdOptions(CLI::App& cmd, image::CompareThresholds& t);

// One comparison's figures and the thresholds it used.
nlohmann::json compareJson(const image::CompareResult& r, const image::CompareThresholds& t);

// One picture checked against its reference (render --reference).
struct ReferenceCheck {
  std::string output;     // the picture's file
  std::string reference;  // the reference PNG
  image::CompareResult result;
  std::string actualImage, diffImage;  // written beside `output` when it fails; empty otherwise
};

// Compares `picture` (written at `output`) with the PNG `reference`; when it
// fails, writes OUTPUT-STEM-actual.png and -diff.png beside `output`. Errors:
// a reference that cannot be read, a picture that cannot be written.
Result<ReferenceCheck> checkAgainstReference(const image::Rgba8Image& picture, const std::string& output,
                                             const std::string& reference, const image::CompareThresholds& t);

// The check as JSON: output, reference, comparison, and the images written.
nlohmann::json referenceJson(const ReferenceCheck& c, const image::CompareThresholds& t);

}  // namespace skinview::app
