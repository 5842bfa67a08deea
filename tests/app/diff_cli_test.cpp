// skinview diff as a user runs it: the golden metric's verdict as the exit
// status, its figures in text and JSON, the difference picture, settable
// tolerances, and bad input named.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "engine/image/png_io.hpp"
#include "tests/app/cli_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runSkinview;

namespace {

// A w x h picture: a grey background with a darker square in the middle.
skinview::image::Rgba8Image squarePicture(uint32_t w, uint32_t h) {
  skinview::image::Rgba8Image img(w, h);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      const bool inside = x >= w / 4 && x < 3 * w / 4 && y >= h / 4 && y < 3 * h / 4;
      uint8_t* p = img.pixels.data() + (size_t{y} * w + x) * 4;
      p[0] = p[1] = p[2] = inside ? 60 : 200;
      p[3] = 255;
    }
  }
  return img;
}

void write(const std::string& path, const skinview::image::Rgba8Image& img) {
  ASSERT_TRUE(skinview::image::writePng(path, img));
}

}  // namespace

TEST(DiffCli, IdenticalPicturesPassInTextAndJson) {
  const std::string dir = freshOutputDir("diff-identical");
  write(dir + "/a.png", squarePicture(64, 48));
  write(dir + "/b.png", squarePicture(64, 48));
  const ProcessResult text = runSkinview({"diff", dir + "/a.png", dir + "/b.png"});
  EXPECT_EQ(text.exitCode, 0) << text.err;
  EXPECT_CONTAINS(text.out, "PASS");
  const ProcessResult json = runSkinview({"diff", dir + "/a.png", dir + "/b.png", "--json"});
  ASSERT_EQ(json.exitCode, 0) << json.err;
  const nlohmann::json report = nlohmann::json::parse(json.out);
  EXPECT_EQ(report.at("schema"), "skinview.diff/1");
  EXPECT_EQ(report.at("comparison").at("pass"), true);
  EXPECT_EQ(report.at("comparison").at("exact"), true);
  EXPECT_EQ(report.at("comparison").at("unmatchedPixels"), 0);
  EXPECT_EQ(report.at("comparison").at("width"), 64);
}

// One pixel off by 40: unmatched at the default tolerance (8), forgiven at
// --tolerance 50; the JSON figures say where and by how much, and --out
// writes the picture of the differences, the expected image's size.
TEST(DiffCli, ADifferenceFailsWithItsFiguresAndAPictureAndTolerancesAreSettable) {
  const std::string dir = freshOutputDir("diff-one-pixel");
  skinview::image::Rgba8Image changed = squarePicture(64, 48);
  changed.pixels[(size_t{5} * 64 + 3) * 4] = static_cast<uint8_t>(changed.pixels[(size_t{5} * 64 + 3) * 4] + 40);
  write(dir + "/a.png", changed);
  write(dir + "/b.png", squarePicture(64, 48));
  const ProcessResult fail = runSkinview({"diff", dir + "/a.png", dir + "/b.png", "--out", dir + "/d.png", "--json"});
  EXPECT_EQ(fail.exitCode, 1) << fail.err;
  const nlohmann::json report = nlohmann::json::parse(fail.out);
  const nlohmann::json& c = report.at("comparison");
  EXPECT_EQ(c.at("pass"), false);
  EXPECT_EQ(c.at("unmatchedPixels"), 1);
  EXPECT_EQ(c.at("differingPixels"), 1);
  EXPECT_EQ(c.at("maxChannelDifference"), 40);
  EXPECT_EQ(c.at("firstDifference"), nlohmann::json::array({3, 5}));
  EXPECT_EQ(c.at("thresholds").at("channelTolerance"), 8);
  EXPECT_EQ(report.at("diffImage"), dir + "/d.png");
  auto picture = skinview::image::readPng(dir + "/d.png");
  ASSERT_TRUE(picture) << picture.error();
  EXPECT_EQ(picture->image.width, 64u);
  const uint8_t* mark = picture->image.pixels.data() + (size_t{5} * 64 + 3) * 4;
  EXPECT_EQ(mark[0], 255) << "the unmatched pixel is red";
  const ProcessResult text = runSkinview({"diff", dir + "/a.png", dir + "/b.png"});
  EXPECT_EQ(text.exitCode, 1);
  EXPECT_CONTAINS(text.out, "FAIL: 1 unmatched pixel");
  const ProcessResult tolerant = runSkinview({"diff", dir + "/a.png", dir + "/b.png", "--tolerance", "50"});
  EXPECT_EQ(tolerant.exitCode, 0) << tolerant.out;
  // A shifted square: every pixel finds its match a step away (rule A), but
  // its edges differ in place, past a budget of 0.
  const std::string shifted = dir + "/shifted.png";
  skinview::image::Rgba8Image moved = squarePicture(64, 48);
  for (uint32_t y = 0; y < 48; ++y) {
    for (uint32_t x = 63; x > 0; --x) {
      for (size_t k = 0; k < 4; ++k) moved.pixels[(size_t{y} * 64 + x) * 4 + k] = moved.pixels[(size_t{y} * 64 + x - 1) * 4 + k];
    }
  }
  write(shifted, moved);
  EXPECT_EQ(runSkinview({"diff", shifted, dir + "/b.png", "--max-differing", "0.5"}).exitCode, 0);
  EXPECT_EQ(runSkinview({"diff", shifted, dir + "/b.png", "--max-differing", "0"}).exitCode, 1);
  EXPECT_EQ(runSkinview({"diff", shifted, dir + "/b.png", "--radius", "0", "--max-differing", "0.5"}).exitCode, 1);
}

TEST(DiffCli, SizesFilesAndOptionsAreCheckedWithMessages) {
  const std::string dir = freshOutputDir("diff-bad");
  write(dir + "/a.png", squarePicture(64, 48));
  write(dir + "/small.png", squarePicture(32, 24));
  const ProcessResult sizes = runSkinview({"diff", dir + "/a.png", dir + "/small.png"});
  EXPECT_EQ(sizes.exitCode, 1);
  EXPECT_CONTAINS(sizes.out, "sizes differ: 64x48 against 32x24");
  const ProcessResult missing = runSkinview({"diff", dir + "/a.png", dir + "/absent.png"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_CONTAINS(missing.err, "absent.png");
  const ProcessResult badTolerance = runSkinview({"diff", dir + "/a.png", dir + "/a.png", "--tolerance", "300"});
  EXPECT_EQ(badTolerance.exitCode, 2);
  EXPECT_CONTAINS(badTolerance.err, "--tolerance");
  EXPECT_EQ(runSkinview({"diff", dir + "/a.png"}).exitCode, 2);
}

// render --reference: the same check in one go. A baseline render passes
// against itself; after --camera changes it fails (exit 1) with an -actual
// and a -diff picture beside the output; a sequence is checked frame by frame
// against a folder; what cannot be checked is refused before any work.
TEST(ReferenceCli, PassesOnItsBaselineAndFailsWithADiffAfterTheCameraMoves) {
  const std::string dir = freshOutputDir("reference-still");
  ASSERT_EQ(runSkinview({"render", "--size", "160x120", "--out", dir + "/base.png"}).exitCode, 0);
  const ProcessResult same = runSkinview({"render", "--size", "160x120", "--out", dir + "/again.png", "--reference", dir + "/base.png"});
  EXPECT_EQ(same.exitCode, 0) << same.out << same.err;
  EXPECT_CONTAINS(same.out, "reference " + dir + "/base.png: PASS, 1 of 1 picture matches");
  EXPECT_FALSE(std::filesystem::exists(dir + "/again-diff.png"));
  const ProcessResult moved = runSkinview({"render", "--size", "160x120", "--camera", "60,20", "--out", dir + "/moved.png",
                                           "--reference", dir + "/base.png", "--json"});
  EXPECT_EQ(moved.exitCode, 1) << moved.err;
  const nlohmann::json report = nlohmann::json::parse(moved.out);
  const nlohmann::json& ref = report.at("reference");
  EXPECT_EQ(ref.at("pass"), false);
  EXPECT_EQ(ref.at("matching"), 0);
  const nlohmann::json& result = ref.at("results").at(0);
  EXPECT_EQ(result.at("diffImage"), dir + "/moved-diff.png");
  EXPECT_GT(result.at("comparison").at("unmatchedPixels").get<int>(), 100);
  auto diff = skinview::image::readPng(dir + "/moved-diff.png");
  ASSERT_TRUE(diff) << diff.error();
  size_t red = 0;
  for (size_t i = 0; i < diff->image.pixels.size(); i += 4) red += diff->image.pixels[i] == 255 && diff->image.pixels[i + 1] == 0;
  EXPECT_GT(red, 100u);
  auto actual = skinview::image::readPng(dir + "/moved-actual.png");
  auto out = skinview::image::readPng(dir + "/moved.png");
  ASSERT_TRUE(actual && out);
  EXPECT_EQ(actual->image.pixels, out->image.pixels);
  // Looser tolerances forgive it.
  EXPECT_EQ(runSkinview({"render", "--size", "160x120", "--camera", "60,20", "--out", dir + "/loose.png", "--reference",
                         dir + "/base.png", "--tolerance", "255", "--max-differing", "1"})
                .exitCode,
            0);
  // Another size fails, saying so.
  const ProcessResult small = runSkinview({"render", "--size", "80x60", "--out", dir + "/small.png", "--reference", dir + "/base.png"});
  EXPECT_EQ(small.exitCode, 1);
  EXPECT_CONTAINS(small.out, "FAIL");
}

TEST(ReferenceCli, SequencesAreCheckedAgainstAFolderAndBadReferencesAreRefused) {
  const std::string dir = freshOutputDir("reference-sequence");
  ASSERT_EQ(runSkinview({"render", "--frames", "0:3", "--size", "96x72", "--out", dir + "/base/{frame}.png"}).exitCode, 0);
  const ProcessResult same = runSkinview({"render", "--frames", "0:3", "--size", "96x72", "--out", dir + "/now/{frame}.png",
                                          "--reference", dir + "/base"});
  EXPECT_EQ(same.exitCode, 0) << same.out << same.err;
  EXPECT_CONTAINS(same.out, "PASS, 4 of 4 pictures match");
  const ProcessResult longer = runSkinview({"render", "--frames", "0:4", "--size", "96x72", "--out", dir + "/more/{frame}.png",
                                            "--reference", dir + "/base"});
  EXPECT_EQ(longer.exitCode, 1);
  EXPECT_CONTAINS(longer.err, "--reference: " + dir + "/base/0004.png does not exist");
  EXPECT_FALSE(std::filesystem::exists(dir + "/more")) << "refused before any frame";
  const ProcessResult file = runSkinview({"render", "--frames", "0:3", "--size", "96x72", "--out", dir + "/f/{frame}.png",
                                          "--reference", dir + "/base/0000.png"});
  EXPECT_EQ(file.exitCode, 2);
  EXPECT_CONTAINS(file.err, "a sequence is checked against a folder of PNGs named as its frames");
  const ProcessResult video = runSkinview({"render", "--frames", "0:3", "--size", "96x72", "--out", dir + "/v.mp4",
                                           "--reference", dir + "/base"});
  EXPECT_EQ(video.exitCode, 2);
  EXPECT_CONTAINS(video.err, "--reference checks PNG pictures, not a video");
}
