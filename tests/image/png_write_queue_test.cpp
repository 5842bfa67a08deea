#include "engine/image/png_write_queue.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "engine/image/png_io.hpp"
#include "tests/image/test_support.hpp"

namespace skinview::image {
namespace {

const TextChunks kText = {{"Software", "skinview test"}, {"Title", "Bräu"}};

TEST(PngWriteQueue, WritesTheBytesOfTheSerialWriter) {
  const std::filesystem::path dir = test::freshDir();
  std::vector<Rgba8Image> pictures;
  for (uint32_t i = 0; i < 12; ++i) pictures.push_back(test::noiseImage(64 + i * 13, 48 + i * 7, i));
  {
    PngWriteQueue queue(3, 4, kText);
    size_t lastWritten = 0;
    for (size_t i = 0; i < pictures.size(); ++i) {
      Result<Rgba8Image> spare = queue.submit(pictures[i], dir / ("q" + std::to_string(i) + ".png"));
      ASSERT_TRUE(spare) << spare.error();
      const size_t written = queue.written();
      EXPECT_GE(written, lastWritten);
      EXPECT_LE(written, i + 1);
      lastWritten = written;
    }
    ASSERT_TRUE(queue.finish());
    EXPECT_EQ(queue.written(), pictures.size());
  }
  for (size_t i = 0; i < pictures.size(); ++i) {
    const std::filesystem::path serial = dir / ("s" + std::to_string(i) + ".png");
    ASSERT_TRUE(writePng(serial, pictures[i], kText));
    EXPECT_EQ(test::readBytes(dir / ("q" + std::to_string(i) + ".png")), test::readBytes(serial)) << "picture " << i;
  }
}

TEST(PngWriteQueue, HandsBackTheBuffersOfWrittenPictures) {
  const std::filesystem::path dir = test::freshDir();
  PngWriteQueue queue(1, 1, {});
  size_t reused = 0;
  for (int i = 0; i < 6; ++i) {
    // With one slot, each submission waits for the previous picture, whose
    // buffer then comes back.
    Result<Rgba8Image> spare = queue.submit(test::noiseImage(32, 32, 9), dir / ("f" + std::to_string(i) + ".png"));
    ASSERT_TRUE(spare) << spare.error();
    if (spare->pixels.size() == 32u * 32u * 4u) ++reused;
  }
  ASSERT_TRUE(queue.finish());
  EXPECT_EQ(reused, 5u);
}

TEST(PngWriteQueue, TheFirstFailureIsReportedAndStopsTheQueue) {
  const std::filesystem::path dir = test::freshDir();
  test::writeBytes(dir / "file", {1, 2, 3});
  PngWriteQueue queue(2, 2, {});
  ASSERT_TRUE(queue.submit(test::noiseImage(8, 8, 1), dir / "file" / "below.png"));
  Result<void> finished = queue.finish();
  ASSERT_FALSE(finished);
  EXPECT_NE(finished.error().find("cannot create folder '" + (dir / "file").string() + "'"), std::string::npos)
      << finished.error();
  Result<Rgba8Image> after = queue.submit(test::noiseImage(8, 8, 2), dir / "fine.png");
  ASSERT_FALSE(after);
  EXPECT_EQ(after.error(), finished.error());
  EXPECT_FALSE(std::filesystem::exists(dir / "fine.png"));
}

TEST(PngWriteQueue, DestroyingItWaitsForThePicturesHandedOver) {
  const std::filesystem::path dir = test::freshDir();
  {
    PngWriteQueue queue(2, 8, {});
    for (int i = 0; i < 8; ++i) ASSERT_TRUE(queue.submit(test::noiseImage(200, 100, 3), dir / (std::to_string(i) + ".png")));
  }
  for (int i = 0; i < 8; ++i) {
    Result<PngFile> file = readPng(dir / (std::to_string(i) + ".png"));
    ASSERT_TRUE(file) << file.error();
    EXPECT_EQ(file->image.pixels, test::noiseImage(200, 100, 3).pixels);
  }
}

}  // namespace
}  // namespace skinview::image
