#include "tests/support/golden.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <string>

#include "engine/image/png_io.hpp"
#include "tests/image/test_support.hpp"

namespace skinview::image {
namespace {

using test::freshDir;
using test::readBytes;

// A smooth picture with a bright square, like a small render.
Rgba8Image picture() {
  Rgba8Image image(64, 48);
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      uint8_t* p = image.at(x, y);
      const bool square = x >= 20 && x < 40 && y >= 10 && y < 30;
      p[0] = static_cast<uint8_t>(square ? 220 : 3 * x);
      p[1] = static_cast<uint8_t>(square ? 200 : 4 * y);
      p[2] = 90;
      p[3] = 255;
    }
  }
  return image;
}

const TextChunks kLlvm15 = {{"Renderer", "llvmpipe (LLVM 15.0.6, 256 bits)"},
                            {"Driver", "Mesa 22.3.6"},
                            {"Software", "skinview 0.1.0"}};

GoldenOptions optionsFor(const std::filesystem::path& dir, const std::string& name) {
  GoldenOptions o;
  o.baselinePath = dir / "golden" / (name + ".png");
  o.outputDir = dir / "out";
  o.name = name;
  o.update = false;  // independent of the environment the tests run in
  return o;
}

bool contains(const std::string& haystack, const std::string& needle) {
  return haystack.find(needle) != std::string::npos;
}

std::string readText(const std::filesystem::path& path) {
  const auto bytes = readBytes(path);
  return {bytes.begin(), bytes.end()};
}

// Restores SKINVIEW_UPDATE_GOLDEN on scope exit.
class ScopedUpdateVariable {
 public:
  ScopedUpdateVariable() {
    if (const char* v = std::getenv(kName)) saved_ = v;
  }
  ScopedUpdateVariable(const ScopedUpdateVariable&) = delete;
  ScopedUpdateVariable& operator=(const ScopedUpdateVariable&) = delete;
  ~ScopedUpdateVariable() {
    if (saved_) {
      setenv(kName, saved_->c_str(), 1);
    } else {
      unsetenv(kName);
    }
  }
  void set(const char* value) { setenv(kName, value, 1); }
  void clear() { unsetenv(kName); }

 private:
  static constexpr const char* kName = "SKINVIEW_UPDATE_GOLDEN";
  std::optional<std::string> saved_;
};

TEST(Golden, MissingBaselineFailsAndStillWritesTheActualImage) {
  const auto dir = freshDir();
  const GoldenOptions o = optionsFor(dir, "missing");
  const GoldenOutcome out = checkGolden(picture(), kLlvm15, o);
  EXPECT_FALSE(out.pass);
  EXPECT_FALSE(out.updated);
  EXPECT_FALSE(std::filesystem::exists(o.baselinePath)) << "a baseline must never be created silently";

  ASSERT_FALSE(out.actualPath.empty()) << out.message;
  EXPECT_EQ(out.actualPath, o.outputDir / "missing.actual.png");
  const Result<PngFile> written = readPng(out.actualPath);
  ASSERT_TRUE(written.ok()) << written.error();
  EXPECT_TRUE(written->image == picture());
  EXPECT_EQ(written->text, kLlvm15);

  EXPECT_TRUE(contains(out.message, o.baselinePath.string())) << out.message;
  EXPECT_TRUE(contains(out.message, out.actualPath.string())) << out.message;
  EXPECT_TRUE(contains(out.message, "scripts/update-goldens")) << out.message;
  EXPECT_TRUE(contains(out.message, "SKINVIEW_UPDATE_GOLDEN=1")) << out.message;
}

TEST(Golden, UpdateWritesTheBaselineWithMetadataAndThenPassesExactly) {
  const auto dir = freshDir();
  GoldenOptions o = optionsFor(dir, "update");
  o.update = true;
  const GoldenOutcome updated = checkGolden(picture(), kLlvm15, o);
  EXPECT_TRUE(updated.pass) << updated.message;
  EXPECT_TRUE(updated.updated);
  const Result<PngFile> baseline = readPng(o.baselinePath);  // folder "golden" did not exist
  ASSERT_TRUE(baseline.ok()) << baseline.error();
  EXPECT_TRUE(baseline->image == picture());
  EXPECT_EQ(findText(baseline->text, "Renderer"), findText(kLlvm15, "Renderer"));
  EXPECT_EQ(findText(baseline->text, "Driver"), findText(kLlvm15, "Driver"));

  o.update = false;
  const GoldenOutcome checked = checkGolden(picture(), kLlvm15, o);
  EXPECT_TRUE(checked.pass) << checked.message;
  EXPECT_FALSE(checked.updated);
  EXPECT_TRUE(checked.result.exact);
  EXPECT_TRUE(checked.actualPath.empty());
  EXPECT_TRUE(checked.summaryJsonPath.empty());
  EXPECT_FALSE(std::filesystem::exists(o.outputDir / "update.actual.png")) << "a pass writes nothing";
}

TEST(Golden, MismatchWritesFourArtefactsAndListsThem) {
  const auto dir = freshDir();
  const GoldenOptions o = optionsFor(dir, "mismatch");
  ASSERT_TRUE(writePng(o.baselinePath, picture(), kLlvm15).ok());
  Rgba8Image actual = picture();
  actual.at(12, 7)[0] = static_cast<uint8_t>(actual.at(12, 7)[0] + 200);

  const GoldenOutcome out = checkGolden(actual, kLlvm15, o);
  EXPECT_FALSE(out.pass);
  EXPECT_EQ(out.result.unmatchedPixels, 1u);
  for (const auto* path : {&out.actualPath, &out.expectedPath, &out.diffPath, &out.summaryJsonPath}) {
    ASSERT_FALSE(path->empty()) << out.message;
    EXPECT_TRUE(std::filesystem::exists(*path)) << path->string();
    EXPECT_EQ(path->parent_path(), o.outputDir);
    EXPECT_TRUE(contains(out.message, path->string())) << out.message;
  }
  EXPECT_EQ(out.summaryJsonPath, o.outputDir / "mismatch.json");
  EXPECT_TRUE(contains(out.message, out.result.summary())) << out.message;

  EXPECT_EQ(readBytes(out.expectedPath), readBytes(o.baselinePath));
  const Result<PngFile> actualArtefact = readPng(out.actualPath);
  ASSERT_TRUE(actualArtefact.ok());
  EXPECT_TRUE(actualArtefact->image == actual);
  const Result<PngFile> diff = readPng(out.diffPath);
  ASSERT_TRUE(diff.ok());
  const uint8_t* marked = diff->image.at(12, 7);
  EXPECT_TRUE(marked[0] == 255 && marked[1] == 0 && marked[2] == 0);

  const std::string json = readText(out.summaryJsonPath);
  EXPECT_EQ(json.front(), '{');
  EXPECT_EQ(std::count(json.begin(), json.end(), '{'), std::count(json.begin(), json.end(), '}'));
  EXPECT_TRUE(contains(json, "\"name\": \"mismatch\"")) << json;
  EXPECT_TRUE(contains(json, "\"pass\": false")) << json;
  EXPECT_TRUE(contains(json, "\"exact\": false")) << json;
  EXPECT_TRUE(contains(json, "\"size_mismatch\": false")) << json;
  EXPECT_TRUE(contains(json, "\"width\": 64")) << json;
  EXPECT_TRUE(contains(json, "\"differing_pixels\": " + std::to_string(out.result.differingPixels))) << json;
  EXPECT_TRUE(contains(json, "\"unmatched_pixels\": " + std::to_string(out.result.unmatchedPixels))) << json;
  EXPECT_TRUE(contains(json, "\"max_channel_difference\": 200")) << json;
  EXPECT_TRUE(contains(json, "\"first_difference\": [12, 7]")) << json;
  EXPECT_TRUE(contains(json, "\"channel_tolerance\": 8")) << json;
  EXPECT_TRUE(contains(json, "\"baseline_renderer\": \"llvmpipe (LLVM 15.0.6, 256 bits)\"")) << json;
  EXPECT_TRUE(contains(json, "\"actual_driver\": \"Mesa 22.3.6\"")) << json;
  EXPECT_TRUE(contains(json, "\"diff_path\": \"" + out.diffPath.string() + "\"")) << json;

  // Once the image is right again the check passes and the stale artefacts go.
  const GoldenOutcome fixed = checkGolden(picture(), kLlvm15, o);
  EXPECT_TRUE(fixed.pass) << fixed.message;
  for (const auto* path : {&out.actualPath, &out.expectedPath, &out.diffPath, &out.summaryJsonPath}) {
    EXPECT_FALSE(std::filesystem::exists(*path)) << path->string();
  }
}

TEST(Golden, RendererMismatchIsAHintNotAFailure) {
  const auto dir = freshDir();
  const GoldenOptions o = optionsFor(dir, "device");
  ASSERT_TRUE(writePng(o.baselinePath, picture(), kLlvm15).ok());
  const TextChunks llvm16 = {{"Renderer", "llvmpipe (LLVM 16.0.6, 256 bits)"},
                             {"Driver", "Mesa 22.3.6"},
                             {"Software", "skinview 0.1.0"}};
  const GoldenOutcome out = checkGolden(picture(), llvm16, o);
  EXPECT_TRUE(out.pass) << out.message;
  EXPECT_TRUE(contains(out.message, "Renderer differs")) << out.message;
  EXPECT_TRUE(contains(out.message, "LLVM 15.0.6")) << out.message;
  EXPECT_TRUE(contains(out.message, "LLVM 16.0.6")) << out.message;
  EXPECT_FALSE(contains(out.message, "Driver differs")) << out.message;

  // Metadata agreeing: no note at all.
  EXPECT_FALSE(contains(checkGolden(picture(), kLlvm15, o).message, "differs"));
}

TEST(Golden, ArtefactNamesAreSanitisedAndJsonIsEscaped) {
  const auto dir = freshDir();
  GoldenOptions o = optionsFor(dir, "plain");
  o.name = "render/odd \"name\"";
  ASSERT_TRUE(writePng(o.baselinePath, picture(), kLlvm15).ok());
  const TextChunks odd = {{"Renderer", "quote \" backslash \\ newline \n tab \t end"}};
  const GoldenOutcome out = checkGolden(Rgba8Image(64, 48), odd, o);
  EXPECT_FALSE(out.pass);
  EXPECT_EQ(out.summaryJsonPath, o.outputDir / "render_odd__name_.json");
  const std::string json = readText(out.summaryJsonPath);
  EXPECT_TRUE(contains(json, "\"name\": \"render/odd \\\"name\\\"\"")) << json;
  EXPECT_TRUE(contains(json, "\"actual_renderer\": \"quote \\\" backslash \\\\ newline \\n tab \\t end\"")) << json;
  EXPECT_TRUE(contains(json, "\"actual_driver\": null")) << json;
  EXPECT_TRUE(contains(out.message, "Driver differs")) << out.message;
}

TEST(Golden, SizeMismatchFailsWithADiffCoveringBoth) {
  const auto dir = freshDir();
  const GoldenOptions o = optionsFor(dir, "size");
  ASSERT_TRUE(writePng(o.baselinePath, picture(), kLlvm15).ok());
  const GoldenOutcome out = checkGolden(Rgba8Image(80, 20), kLlvm15, o);
  EXPECT_FALSE(out.pass);
  EXPECT_TRUE(out.result.sizeMismatch);
  const Result<PngFile> diff = readPng(out.diffPath);
  ASSERT_TRUE(diff.ok()) << out.message;
  EXPECT_EQ(diff->image.width, 80u);
  EXPECT_EQ(diff->image.height, 48u);
  EXPECT_TRUE(contains(readText(out.summaryJsonPath), "\"size_mismatch\": true"));
}

TEST(Golden, UnreadableBaselineFailsWithTheReason) {
  const auto dir = freshDir();
  const GoldenOptions o = optionsFor(dir, "broken");
  std::filesystem::create_directories(o.baselinePath.parent_path());
  test::writeBytes(o.baselinePath, {'n', 'o', 'p', 'e'});
  const GoldenOutcome out = checkGolden(picture(), kLlvm15, o);
  EXPECT_FALSE(out.pass);
  EXPECT_TRUE(contains(out.message, "not a PNG")) << out.message;
  EXPECT_TRUE(std::filesystem::exists(out.actualPath)) << out.message;
}

TEST(Golden, UpdateRequestComesFromTheEnvironment) {
  ScopedUpdateVariable variable;
  variable.clear();
  EXPECT_FALSE(updateRequestedFromEnvironment());
  EXPECT_FALSE(GoldenOptions{}.update);
  for (const char* yes : {"1", "true", "TRUE", "yes", "Yes"}) {
    variable.set(yes);
    EXPECT_TRUE(updateRequestedFromEnvironment()) << yes;
  }
  EXPECT_TRUE(GoldenOptions{}.update);
  for (const char* no : {"0", "", "no", "false", "2"}) {
    variable.set(no);
    EXPECT_FALSE(updateRequestedFromEnvironment()) << no;
  }
}

}  // namespace
}  // namespace skinview::image
