#pragma once
// Golden-image harness: compares a rendered frame with a committed baseline
// PNG, writes inspection artefacts when they differ, and rewrites the baseline
// on request. Test support (skinview_cpu_test_support), used by the image,
// render and CLI tests and never by the product; it keeps the namespace of the
// metric it applies (engine/image/image_compare.hpp, which `skinview compare`
// uses too). docs/golden-images.md describes the workflow.
#include <filesystem>
#include <string>

#include "engine/image/image.hpp"
#include "engine/image/image_compare.hpp"

namespace skinview::image {

// True when SKINVIEW_UPDATE_GOLDEN is "1", "true" or "yes" (any case).
bool updateRequestedFromEnvironment();

struct GoldenOptions {
  std::filesystem::path baselinePath;  // committed PNG under tests/golden/
  // Where failure artefacts go (under the build tree, never the source
  // tree). Empty means <system temp>/skinview-golden.
  std::filesystem::path outputDir;
  // Test/golden name used in artefact file names. Characters other than
  // [A-Za-z0-9._-] become '_' there; empty means the baseline's stem.
  std::string name;
  CompareThresholds thresholds;
  bool update = updateRequestedFromEnvironment();  // SKINVIEW_UPDATE_GOLDEN=1 (also "true"/"yes")
};

struct GoldenOutcome {
  bool pass = false;
  bool updated = false;  // the baseline was (re)written from `actual`
  CompareResult result;  // actual vs baseline; in update mode actual vs itself
  // Multi-line, human readable: the summary, baseline device/driver vs
  // actual, the paths of the artefacts, and what to do next.
  std::string message;
  // Set when the artefact was written; empty otherwise.
  std::filesystem::path actualPath, expectedPath, diffPath, summaryJsonPath;
};

// Checks `actual` against options.baselinePath. `metadata` is what the
// renderer records (keys "Renderer", "Driver", "Software", ...); it is stored
// in every PNG written here. Behaviour:
//  - update: writes `actual` with `metadata` as the baseline (creating
//    folders) and reports pass + updated; the message says how the previous
//    baseline, if any, compared.
//  - baseline missing: FAIL, never created silently; the message says how to
//    create it, and <outputDir>/<name>.actual.png is still written.
//  - baseline unreadable: FAIL with the reason; the actual image is written.
//  - otherwise compare. On failure write <outputDir>/<name>.actual.png,
//    .expected.png (a byte copy of the baseline), .diff.png (makeDiffImage)
//    and <name>.json (the figures, thresholds, renderer/driver of both sides
//    and the three image paths). On pass write nothing, and remove artefacts
//    of that name left by an earlier failing run so the folder never shows a
//    stale failure.
//  - when the baseline's "Renderer" or "Driver" text differs from
//    `metadata`'s, the message says so: a hint, not a failure by itself.
// Failing to write an artefact does not change the verdict; the message
// reports it.
GoldenOutcome checkGolden(const Rgba8Image& actual, const TextChunks& metadata, const GoldenOptions& options);

}  // namespace skinview::image
