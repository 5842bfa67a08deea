// skinview diff ACTUAL.png EXPECTED.png: the golden-image metric the
// project's own tests use (engine/image/image_compare.hpp), offered to users,
// with its figures, a difference picture and a JSON report (docs/json.md).
#include <cmath>
#include <memory>
#include <string>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/image_check.hpp"
#include "app/json_report.hpp"
#include "engine/image/image_compare.hpp"
#include "engine/image/png_io.hpp"

namespace skinview::app {
namespace {

struct DiffArgs {
  std::string actual, expected;
  std::string out;  // the difference picture; empty: none
  bool json = false;
  image::CompareThresholds thresholds;
};

}  // namespace

CommandRunner addDiffCommand(CLI::App& app) {
  auto args = std::make_shared<DiffArgs>();
  CLI::App* cmd = app.add_subcommand(
      "diff",
      "Compare two PNG images with the golden-image metric of skinview's own tests (docs/golden-images.md): exit 0 "
      "within the tolerances, 1 beyond them");
  cmd->add_option("actual", args->actual, "The image to check (PNG)")->required()->type_name("ACTUAL.png");
  cmd->add_option("expected", args->expected, "The reference image (PNG)")->required()->type_name("EXPECTED.png");
  cmd->add_option("--out", args->out,
                  "Write a picture of the differences: unmatched pixels red, pixels that differ in place only "
                  "yellow, the rest the expected image dimmed")
      ->type_name("DIFF.png");
  cmd->add_flag("--json", args->json, "Print the report as JSON on standard output (docs/json.md) instead of text");
  addThresholdOptions(*cmd, args->thresholds);
  return [args]() -> Outcome {
    Result<image::PngFile> actual = image::readPng(args->actual);
    if (!actual) return Outcome::failure(actual.error());
    Result<image::PngFile> expected = image::readPng(args->expected);
    if (!expected) return Outcome::failure(expected.error());
    const image::CompareResult r = image::compareImages(actual->image, expected->image, args->thresholds);
    if (!args->out.empty()) {
      const image::Rgba8Image picture = image::makeDiffImage(actual->image, expected->image, args->thresholds);
      if (Result<void> written = image::writePng(args->out, picture); !written) return Outcome::failure(written.error());
    }
    if (args->json) {
      nlohmann::json report = jsonReport("diff");
      report["actual"] = args->actual;
      report["expected"] = args->expected;
      report["comparison"] = compareJson(r, args->thresholds);
      if (!args->out.empty()) report["diffImage"] = args->out;
      printJson(report);
    } else {
      fmt::print("{} vs {}\n{}\n", args->actual, args->expected, r.summary());
      if (r.sizeMismatch) {
        fmt::print("sizes differ: {}x{} against {}x{}\n", r.width, r.height, r.expectedWidth, r.expectedHeight);
      }
      if (!args->out.empty()) fmt::print("wrote {}\n", args->out);
    }
    return r.pass ? kExitOk : kExitFailure;
  };
}

}  // namespace skinview::app
