#include "engine/image/mip_chain.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace skinview::image {
namespace {

TEST(MipChain, LevelsHalveDownToOneTexelPacked) {
  const std::vector<MipLevel> levels = mipLevels(5, 3);
  ASSERT_EQ(levels.size(), 3u);
  EXPECT_EQ(levels[1].width, 2u);
  EXPECT_EQ(levels[1].height, 1u);
  EXPECT_EQ(levels[2].width, 1u);
  EXPECT_EQ(levels[1].offset, 5u * 3u * 4u);
  EXPECT_EQ(mipChainBytes(levels), (15u + 2u + 1u) * 4u);
  EXPECT_EQ(mipLevels(64, 64, false).size(), 1u);
}

TEST(MipChain, LevelsComeFromLevelZeroWhereTheCallerHasIt) {
  // A 2x2 of black and white in colour and alpha: level 1 is the average
  // in linear light (sRGB 188 for half white) and the stored average alpha.
  const std::vector<uint8_t> level0 = {0, 0, 0, 0, 255, 255, 255, 255, 255, 255, 255, 255, 0, 0, 0, 0};
  const std::vector<MipLevel> levels = mipLevels(2, 2);
  std::vector<uint8_t> rest(mipChainBytes(levels) - level0.size());
  buildSrgbMipChain(level0, rest, levels);
  const double half = 255.0 * (1.055 * std::pow(0.5, 1.0 / 2.4) - 0.055);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(rest[static_cast<size_t>(c)], static_cast<uint8_t>(std::lround(half)));
  EXPECT_EQ(rest[3], 128);
  // A flat texture stays flat through every level.
  const std::vector<MipLevel> big = mipLevels(37, 20);
  std::vector<uint8_t> flat(37 * 20 * 4);
  for (size_t i = 0; i < flat.size(); ++i) flat[i] = static_cast<uint8_t>(i % 4 == 3 ? 200 : 90 + i % 4);
  std::vector<uint8_t> levelsOut(mipChainBytes(big) - flat.size());
  buildSrgbMipChain(flat, levelsOut, big);
  for (size_t i = 0; i < levelsOut.size(); ++i) ASSERT_EQ(levelsOut[i], flat[i % 4]) << "byte " << i;
}

}  // namespace
}  // namespace skinview::image
