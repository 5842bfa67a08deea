// app/video_output's choices that a CLI run cannot show: how many frames may
// wait for the encoder at a size, and the bytes app/pipe_feed puts on the
// pipe from pixels with padded rows (a mapped readback). (The videos
// themselves: video_cli_test.)
#include <fcntl.h>
#include <signal.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <thread>
#include <vector>

#include "app/pipe_feed.hpp"
#include "app/video_output.hpp"
#include "engine/image/yuv420.hpp"

namespace skinview::app {
namespace {

TEST(VideoFeed, FramesWaitingForTheEncoderFit32MiBFromTwoToSixtyFour) {
  EXPECT_EQ(videoFeedFrames(pipeFrameBytes(PipeLayout::Yuv420, 1280, 720)), 24u);  // 1.3 MiB a frame
  EXPECT_EQ(videoFeedFrames(pipeFrameBytes(PipeLayout::Rgba, 1280, 720)), 9u);     // 3.5 MiB
  EXPECT_EQ(videoFeedFrames(pipeFrameBytes(PipeLayout::Rgba, 1920, 1080)), 4u);    // 7.9 MiB
  EXPECT_EQ(videoFeedFrames(pipeFrameBytes(PipeLayout::Rgba, 3840, 2160)), 2u);    // 31.6 MiB: the floor
  EXPECT_EQ(videoFeedFrames(pipeFrameBytes(PipeLayout::Rgba, 7680, 4320)), 2u);    // past the budget: still two
  EXPECT_EQ(videoFeedFrames(pipeFrameBytes(PipeLayout::Yuv420, 160, 120)), 64u);   // the ceiling
  EXPECT_EQ(videoFeedFrames(0), 64u);                                               // no division by zero
}

// Random RGBA pixels of width x height in rows `rowBytes` apart, the padding
// filled with other random bytes, and the same picture without padding.
struct PaddedPicture {
  std::vector<uint8_t> rows;
  uint32_t width = 0, height = 0;
  size_t rowBytes = 0;
  image::Rgba8Image tight;

  image::Rgba8View view() const { return {rows.data(), width, height, rowBytes}; }
};

PaddedPicture paddedPicture(uint32_t width, uint32_t height, size_t rowBytes, uint32_t seed) {
  PaddedPicture p;
  std::mt19937 random(seed);
  p.rows.resize(rowBytes * height);
  for (uint8_t& b : p.rows) b = static_cast<uint8_t>(random());
  p.width = width;
  p.height = height;
  p.rowBytes = rowBytes;
  p.tight = image::Rgba8Image(width, height);
  for (uint32_t y = 0; y < height; ++y) std::memcpy(p.tight.at(0, y), p.view().row(y), size_t{width} * 4);
  return p;
}

// Everything `push` puts on a pipe for `frames`, in order.
std::vector<uint8_t> fed(PipeLayout layout, const std::vector<PaddedPicture>& frames) {
  int fds[2];
  EXPECT_EQ(::pipe2(fds, O_CLOEXEC), 0);
  std::vector<uint8_t> bytes;
  std::thread reader([&] {
    uint8_t chunk[4096];
    for (ssize_t n; (n = ::read(fds[0], chunk, sizeof chunk)) > 0;) bytes.insert(bytes.end(), chunk, chunk + n);
  });
  {
    PipeFeed feed(fds[1], 2, layout);
    for (const PaddedPicture& f : frames) EXPECT_TRUE(feed.push(f.view()));
    EXPECT_TRUE(feed.drain());
  }
  ::close(fds[1]);
  reader.join();
  ::close(fds[0]);
  return bytes;
}

TEST(PipeFeed, PaddedRowsGoOnThePipeAsTheTightPicturesBytesInOrder) {
  std::vector<PaddedPicture> frames;
  for (uint32_t k = 0; k < 5; ++k) frames.push_back(paddedPicture(38, 6, 38 * 4 + 24, k));
  std::vector<uint8_t> yuv, rgba;
  for (const PaddedPicture& f : frames) {
    std::vector<uint8_t> converted(image::yuv420Bytes(38, 6));
    ASSERT_TRUE(image::rgbaToYuv420(f.tight, converted));
    yuv.insert(yuv.end(), converted.begin(), converted.end());
    rgba.insert(rgba.end(), f.tight.pixels.begin(), f.tight.pixels.end());
  }
  EXPECT_EQ(pipeFrameBytes(PipeLayout::Yuv420, 38, 6), image::yuv420Bytes(38, 6));
  EXPECT_EQ(pipeFrameBytes(PipeLayout::Rgba, 38, 6), size_t{38} * 6 * 4);
  EXPECT_TRUE(fed(PipeLayout::Yuv420, frames) == yuv);
  EXPECT_TRUE(fed(PipeLayout::Rgba, frames) == rgba);
}

TEST(PipeFeed, AnOddSizeAndAReaderThatIsGoneAreFailures) {
  ::signal(SIGPIPE, SIG_IGN);  // as VideoWriter does: EPIPE instead of a signal
  int fds[2];
  ASSERT_EQ(::pipe2(fds, O_CLOEXEC), 0);
  {
    PipeFeed feed(fds[1], 2, PipeLayout::Yuv420);
    const PaddedPicture odd = paddedPicture(5, 4, 32, 1);
    const Result<void> refused = feed.push(odd.view());
    ASSERT_FALSE(refused);
    EXPECT_NE(refused.error().find("even width and height"), std::string::npos) << refused.error();
    ::close(fds[0]);  // the encoder is gone
    const PaddedPicture frame = paddedPicture(64, 64, 256, 2);
    Result<void> pushed;
    for (int k = 0; k < 8 && pushed; ++k) pushed = feed.push(frame.view());
    const Result<void> drained = feed.drain();
    ASSERT_FALSE(pushed && drained) << "a write to a pipe with no reader must fail";
    const std::string why = !pushed ? pushed.error() : drained.error();
    EXPECT_NE(why.find(std::strerror(EPIPE)), std::string::npos) << why;
  }
  ::close(fds[1]);
}

}  // namespace
}  // namespace skinview::app
