// The image check shared by `diff` and `render --reference`.
#include "app/image_check.hpp"

namespace skinview::app {

nlohmann::json compareJson(const image::CompareResult& r, const image::CompareThresholds& t) {
  nlohmann::json j;
  j["pass"] = r.pass;
  j["exact"] = r.exact;
  j["sizeMismatch"] = r.sizeMismatch;
  j["width"] = r.width;
  j["height"] = r.height;
  j["expectedWidth"] = r.expectedWidth;
  j["expectedHeight"] = r.expectedHeight;
  j["unmatchedPixels"] = r.unmatchedPixels;
  j["differingPixels"] = r.differingPixels;
  j["differingFraction"] = r.differingFraction;
  j["maxChannelDifference"] = r.maxChannelDifference;
  j["meanAbsoluteDifference"] = r.meanAbsoluteDifference;
  j["firstDifference"] = r.firstDifferenceX < 0 ? nlohmann::json(nullptr) : nlohmann::json::array({r.firstDifferenceX, r.firstDifferenceY});
  j["thresholds"] = {{"channelTolerance", t.channelTolerance},
                     {"neighbourhoodRadius", t.neighbourhoodRadius},
                     {"maxDifferingFraction", t.maxDifferingFraction}};
  return j;
}

void addThresholdOptions(CLI::App& cmd, image::CompareThresholds& t) {
  cmd.add_option("--tolerance", t.channelTolerance,
                 "A channel differs when the two values are more than this apart (0 to 255)")
      ->check(CLI::Range(0, 255))
      ->capture_default_str()
      ->group("Tolerances");
  cmd.add_option("--radius", t.neighbourhoodRadius,
                 "A pixel is matched when a pixel within this many pixels of it in the other image is within "
                 "--tolerance (0 to 8)")
      ->check(CLI::Range(0, 8))
      ->capture_default_str()
      ->group("Tolerances");
  cmd.add_option("--max-differing", t.maxDifferingFraction,
                 "Largest share of pixels (0 to 1) that may differ at their own position")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str()
      ->group("Tolerances");
}

}  // namespace skinview::app
