// Throughput of the golden-image comparator on a 1280x720 frame.
#include <benchmark/benchmark.h>

#include "engine/image/image_compare.hpp"

using namespace skinview;

namespace {

image::Rgba8Image gradient(uint32_t w, uint32_t h, int offset) {
  image::Rgba8Image img(w, h);
  for (uint32_t y = 0; y < h; ++y) {
    for (uint32_t x = 0; x < w; ++x) {
      uint8_t* p = img.at(x, y);
      p[0] = static_cast<uint8_t>((x + static_cast<uint32_t>(offset)) & 0xff);
      p[1] = static_cast<uint8_t>(y & 0xff);
      p[2] = static_cast<uint8_t>((x ^ y) & 0xff);
      p[3] = 255;
    }
  }
  return img;
}

void BM_CompareIdentical(benchmark::State& state) {
  image::Rgba8Image a = gradient(1280, 720, 0), b = a;
  for (auto _ : state) benchmark::DoNotOptimize(image::compareImages(a, b).pass);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 1280 * 720);
}
BENCHMARK(BM_CompareIdentical)->Unit(benchmark::kMillisecond);

// Every pixel differs: the worst case, the neighbourhood search on each pixel.
void BM_CompareAllDifferent(benchmark::State& state) {
  image::Rgba8Image a = gradient(1280, 720, 0), b = gradient(1280, 720, 40);
  for (auto _ : state) benchmark::DoNotOptimize(image::compareImages(a, b).pass);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 1280 * 720);
}
BENCHMARK(BM_CompareAllDifferent)->Unit(benchmark::kMillisecond);

}  // namespace
