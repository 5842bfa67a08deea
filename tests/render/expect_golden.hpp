#pragma once
// The golden-image check every render test makes: `picture` against
// tests/golden/<name>.png with the project's metric (tests/support/golden.hpp),
// actual and diff images written under this executable's test output, the
// device recorded beside the baseline. Header-only because it uses the test
// executable's SKINVIEW_SOURCE_DIR and SKINVIEW_TEST_OUTPUT_DIR.
#include <gtest/gtest.h>

#include <cctype>
#include <filesystem>
#include <string>

#include "engine/gpu/device.hpp"
#include "engine/render/offscreen_render.hpp"
#include "tests/support/golden.hpp"

namespace skinview::testing {

inline void expectMatchesGolden(const image::Rgba8Image& picture, const gpu::Device& device, const std::string& name) {
  image::GoldenOptions golden;
  golden.baselinePath = std::filesystem::path(SKINVIEW_SOURCE_DIR) / ("tests/golden/" + name + ".png");
  golden.outputDir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / "golden";
  golden.name = name;
  const image::GoldenOutcome outcome = image::checkGolden(picture, render::rendererMetadata(device), golden);
  EXPECT_TRUE(outcome.pass) << outcome.message;
}

// A golden's file stem as a GoogleTest parameter name ("arm_t0.8" -> "arm_t0_8").
inline std::string goldenTestName(std::string name) {
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

}  // namespace skinview::testing
