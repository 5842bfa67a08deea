#include "engine/image/png_write_queue.hpp"

#include <atomic>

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

namespace skinview::image {
namespace {

TEST(PictureQueue, OneWorkerConsumesInOrderWithEachTag) {
  std::vector<std::string> seen;  // written by the one worker only
  {
    PictureQueue queue(1, 2, [&](const PictureQueue::Item& item) -> Result<void> {
      seen.push_back(std::to_string(item.index) + ":" + item.tag + ":" + std::to_string(item.picture.width));
      return {};
    });
    for (uint32_t i = 0; i < 5; ++i) ASSERT_TRUE(queue.submit(Rgba8Image(i + 1, 1), "t" + std::to_string(i)));
    ASSERT_TRUE(queue.finish());
    EXPECT_EQ(queue.consumed(), 5u);
  }
  EXPECT_EQ(seen, (std::vector<std::string>{"0:t0:1", "1:t1:2", "2:t2:3", "3:t3:4", "4:t4:5"}));
}

TEST(PictureQueue, AFailureDropsWhatWaitsAndIsReportedOnce) {
  std::atomic<int> calls{0};
  PictureQueue queue(1, 4, [&](const PictureQueue::Item& item) -> Result<void> {
    ++calls;
    if (item.index == 1) return makeError("picture 1 cannot go anywhere");
    return {};
  });
  for (int i = 0; i < 4; ++i) {
    Result<Rgba8Image> r = queue.submit(Rgba8Image(2, 2));
    if (!r) {
      EXPECT_EQ(r.error(), "picture 1 cannot go anywhere");
    }
  }
  Result<void> finished = queue.finish();
  ASSERT_FALSE(finished);
  EXPECT_EQ(finished.error(), "picture 1 cannot go anywhere");
  EXPECT_LE(calls.load(), 4);
  EXPECT_EQ(queue.consumed(), 1u) << "picture 0 only: the prefix stops at the failure";
}

}  // namespace
}  // namespace skinview::image
