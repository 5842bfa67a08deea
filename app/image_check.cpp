// The image check shared by `diff` and `render --reference`.
#include "app/image_check.hpp"

#include <filesystem>

#include "engine/image/png_io.hpp"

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
  // render shows them with --reference; diff with its two images.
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

Result<ReferenceCheck> checkAgainstReference(const image::Rgba8Image& picture, const std::string& output,
                                             const std::string& reference, const image::CompareThresholds& t) {
  Result<image::PngFile> expected = image::readPng(reference);
  if (!expected) return makeError("--reference: " + expected.error());
  ReferenceCheck c;
  c.output = output;
  c.reference = reference;
  c.result = image::compareImages(picture, expected->image, t);
  if (c.result.pass) return c;
  const std::filesystem::path out(output);
  const std::string stem = (out.parent_path() / out.stem()).string();
  c.actualImage = stem + "-actual.png";
  c.diffImage = stem + "-diff.png";
  if (Result<void> w = image::writePng(c.actualImage, picture); !w) return w.failure();
  if (Result<void> w = image::writePng(c.diffImage, image::makeDiffImage(picture, expected->image, t)); !w) return w.failure();
  return c;
}

nlohmann::json referenceJson(const ReferenceCheck& c, const image::CompareThresholds& t) {
  nlohmann::json j = {{"output", c.output}, {"reference", c.reference}, {"comparison", compareJson(c.result, t)}};
  j["actualImage"] = c.actualImage.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.actualImage);
  j["diffImage"] = c.diffImage.empty() ? nlohmann::json(nullptr) : nlohmann::json(c.diffImage);
  return j;
}

}  // namespace skinview::app
