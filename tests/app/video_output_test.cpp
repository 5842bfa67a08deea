// app/video_output's choices that a CLI run cannot show: how many frames may
// wait for the encoder at a size. (The videos themselves: video_cli_test.)
#include <gtest/gtest.h>

#include "app/video_output.hpp"

namespace skinview::app {
namespace {

TEST(VideoFeed, FramesWaitingForTheEncoderFit32MiBFromTwoToSixtyFour) {
  EXPECT_EQ(videoFeedFrames(1280, 720), 9u);    // 3.5 MiB a frame
  EXPECT_EQ(videoFeedFrames(1920, 1080), 4u);   // 7.9 MiB
  EXPECT_EQ(videoFeedFrames(3840, 2160), 2u);   // 31.6 MiB: the floor
  EXPECT_EQ(videoFeedFrames(7680, 4320), 2u);   // past the budget: still two
  EXPECT_EQ(videoFeedFrames(160, 120), 64u);    // the ceiling
  EXPECT_EQ(videoFeedFrames(0, 0), 64u);        // no division by zero
}

}  // namespace
}  // namespace skinview::app
