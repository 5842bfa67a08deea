// Throughput of the golden-image comparator, the PNG encoder and the 4:2:0
// conversion of a video frame on a 1280x720 frame.
#include <benchmark/benchmark.h>

#include <algorithm>

#include "engine/image/image_compare.hpp"
#include "engine/image/png_encode.hpp"
#include "engine/image/yuv420.hpp"
#include "engine/image/yuv420_rows.hpp"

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

// A rendered frame's case: flat background with a figure in the middle third
// (the gradient), encoded by one PngEncoder reused from frame to frame.
void BM_PngEncodeFrame(benchmark::State& state) {
  image::Rgba8Image frame(1280, 720);
  const image::Rgba8Image figure = gradient(1280, 720, 0);
  for (uint32_t y = 0; y < 720; ++y) {
    for (uint32_t x = 0; x < 1280; ++x) {
      const bool inside = x > 480 && x < 800 && y > 80 && y < 640;
      const uint8_t background[4] = {26, 26, 31, 255};
      std::copy_n(inside ? figure.at(x, y) : background, 4, frame.at(x, y));
    }
  }
  image::PngEncoder encoder;
  size_t bytes = 0;
  for (auto _ : state) {
    Result<std::span<const uint8_t>> file = encoder.encode(frame);
    if (!file) {
      state.SkipWithError(file.error().c_str());
      break;
    }
    bytes = file->size();
  }
  state.counters["file bytes"] = static_cast<double>(bytes);
  state.counters["frames/s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_PngEncodeFrame)->Unit(benchmark::kMillisecond);

}  // namespace

// What a video's feed thread does to each frame before the pipe.
void BM_Yuv420Frame(benchmark::State& state) {
  const image::Rgba8Image frame = gradient(1280, 720, 0);
  std::vector<uint8_t> out(image::yuv420Bytes(1280, 720));
  for (auto _ : state) {
    benchmark::DoNotOptimize(image::rgbaToYuv420(frame, out));
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 1280 * 720);
}
BENCHMARK(BM_Yuv420Frame)->Unit(benchmark::kMillisecond);

// The same frame by one row loop, called as rgbaToYuv420 calls its own.
template <typename RowLoop>
void convertFrames(benchmark::State& state, RowLoop rows) {
  const image::Rgba8Image frame = gradient(1280, 720, 0);
  std::vector<uint8_t> out(image::yuv420Bytes(1280, 720));
  for (auto _ : state) {
    uint8_t* const y = out.data();
    uint8_t* const cb = y + size_t{1280} * 720;
    uint8_t* const cr = cb + size_t{640} * 360;
    for (uint32_t row = 0; row < 720; row += 2) {
      const uint8_t* top = frame.pixels.data() + size_t{row} * 1280 * 4;
      rows(top, top + 1280 * 4, y + size_t{row} * 1280, y + size_t{row + 1} * 1280, cb + size_t{row / 2} * 640,
           cr + size_t{row / 2} * 640);
    }
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * 1280 * 720);
}

// The scalar row loop alone: the baseline of the one in use.
void BM_Yuv420FrameScalar(benchmark::State& state) {
  convertFrames(state, [](const uint8_t* t, const uint8_t* b, uint8_t* y0, uint8_t* y1, uint8_t* cb, uint8_t* cr) {
    image::detail::yuv420RowsScalar(t, b, 0, 1280, y0, y1, cb, cr);
  });
}
BENCHMARK(BM_Yuv420FrameScalar)->Unit(benchmark::kMillisecond);

#if defined(SKINVIEW_YUV420_SSE2)
// The SSE2 row loop (the one in use where the CPU lacks AVX2).
void BM_Yuv420FrameSse2(benchmark::State& state) {
  convertFrames(state, [](const uint8_t* t, const uint8_t* b, uint8_t* y0, uint8_t* y1, uint8_t* cb, uint8_t* cr) {
    image::detail::yuv420RowsSse2(t, b, 0, 1280, y0, y1, cb, cr);
  });
}
BENCHMARK(BM_Yuv420FrameSse2)->Unit(benchmark::kMillisecond);
#endif
