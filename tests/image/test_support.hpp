#pragma once
// Helpers shared by the image tests: scratch folders under the build tree and
// deterministic synthetic pictures.
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "engine/image/image.hpp"

namespace skinview::image::test {

// An empty folder SKINVIEW_TEST_OUTPUT_DIR/<suite>/<test>, wiped first so a
// test never sees files of an earlier run.
inline std::filesystem::path freshDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string leaf = info->name();
  for (char& c : leaf) {
    if (c == '/') c = '_';  // parameterised test names contain slashes
  }
  const std::filesystem::path dir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / info->test_suite_name() / leaf;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::vector<uint8_t> readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::filesystem::path& path, const std::vector<uint8_t>& bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

// Deterministic pseudo-random bytes (a 32-bit LCG): noisy pictures compress
// badly, which gives the PNG tests long IDAT data to cut and corrupt.
inline Rgba8Image noiseImage(uint32_t width, uint32_t height, uint32_t seed) {
  Rgba8Image image(width, height);
  uint32_t state = seed;
  for (uint8_t& byte : image.pixels) {
    state = state * 1664525u + 1013904223u;
    byte = static_cast<uint8_t>(state >> 24);
  }
  return image;
}

}  // namespace skinview::image::test
