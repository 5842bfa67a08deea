#pragma once
// Checks on PNG files the skinview executable wrote, shared by the CLI tests:
// the same pixels as another file, or a golden image (tests/golden/NAME.png)
// with the project's metric. Header-only: it uses the test executable's
// SKINVIEW_SOURCE_DIR and SKINVIEW_TEST_OUTPUT_DIR.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "engine/image/png_io.hpp"
#include "tests/support/golden.hpp"

namespace skinview::testing {

// Two PNG files hold the same RGBA pixels; a failure says how many differ.
inline ::testing::AssertionResult samePicture(const std::string& a, const std::string& b) {
  Result<image::PngFile> x = image::readPng(a), y = image::readPng(b);
  if (!x || !y) return ::testing::AssertionFailure() << (x ? y.error() : x.error());
  if (x->image == y->image) return ::testing::AssertionSuccess() << a << " and " << b << " are the same picture";
  size_t differing = 0;
  if (x->image.width == y->image.width && x->image.height == y->image.height) {
    for (size_t p = 0; p < x->image.pixelCount(); ++p) {
      differing += std::memcmp(&x->image.pixels[p * 4], &y->image.pixels[p * 4], 4) != 0;
    }
  }
  return ::testing::AssertionFailure() << a << " (" << x->image.width << "x" << x->image.height << ") and " << b
                                       << " (" << y->image.width << "x" << y->image.height << ") differ in "
                                       << differing << " pixels";
}

// `file` against tests/golden/<name>.png (SKINVIEW_UPDATE_GOLDEN=1 rewrites it).
inline void expectFileMatchesGolden(const std::string& file, const std::string& name) {
  Result<image::PngFile> png = image::readPng(file);
  ASSERT_TRUE(png) << png.error();
  image::GoldenOptions golden;
  golden.baselinePath = std::filesystem::path(SKINVIEW_SOURCE_DIR) / ("tests/golden/" + name + ".png");
  golden.outputDir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / "golden";
  golden.name = name;
  const image::GoldenOutcome outcome = image::checkGolden(png->image, png->text, golden);
  EXPECT_TRUE(outcome.pass) << outcome.message;
}

}  // namespace skinview::testing
