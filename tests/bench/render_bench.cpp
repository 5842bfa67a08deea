// Offscreen frames per second of the first renderer on the chosen device.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <optional>

#include "engine/gpu/device.hpp"
#include "engine/render/offscreen_render.hpp"
#include "tests/support/procedural_mesh.hpp"

using namespace skinview;

namespace {

gpu::GpuContext& context() {
  static std::optional<gpu::GpuContext> ctx = [] {
    Result<gpu::GpuContext> created = gpu::createGpuContext({});
    if (!created) {
      std::fprintf(stderr, "bench_render: %s\n", created.error().c_str());
      std::exit(1);
    }
    return std::optional<gpu::GpuContext>(std::move(created).value());
  }();
  return *ctx;
}

// One frame: record, submit, wait, read back into a reused picture (what
// `skinview render` does per frame). Third argument: 0 the target as
// `skinview render` makes it (read in place on lavapipe), 1 read through a
// copy into a readback buffer (gpu::OffscreenReadback::Copy), the baseline.
void BM_RenderStaticArm(benchmark::State& state) {
  gpu::GpuContext& ctx = context();
  const VkExtent2D size{static_cast<uint32_t>(state.range(0)), static_cast<uint32_t>(state.range(1))};
  const gpu::OffscreenReadback readback =
      state.range(2) == 0 ? gpu::OffscreenReadback::Automatic : gpu::OffscreenReadback::Copy;
  auto renderer = render::OffscreenRenderer::create(ctx.device, size, VK_SAMPLE_COUNT_1_BIT, readback);
  if (!renderer) {
    state.SkipWithError(renderer.error().c_str());
    return;
  }
  scene::Mesh mesh = scene::makeStaticArmMesh();
  render::MeshRenderer meshRenderer = render::MeshRenderer::create(ctx.device, renderer->target().renderPass(), mesh);
  const float aspect = static_cast<float>(size.width) / static_cast<float>(size.height);
  meshRenderer.setUniforms(render::litFrameUniforms(view::frameBounds(mesh.bounds(), aspect), aspect));
  const render::DrawRecorder record = [&meshRenderer](VkCommandBuffer cmd, VkExtent2D extent) {
    meshRenderer.record(cmd, extent);
  };
  image::Rgba8Image pixels;
  for (auto _ : state) {
    renderer->renderInto(record, {0.1f, 0.1f, 0.1f, 1.0f}, pixels);
    benchmark::DoNotOptimize(pixels.pixels.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(mesh.indices.size() / 3);
  state.SetLabel(ctx.device.info().name + (renderer->target().readsInPlace() ? ", read in place" : ", copied"));
}
BENCHMARK(BM_RenderStaticArm)
    ->ArgNames({"w", "h", "copy"})
    ->Args({320, 240, 0})
    ->Args({1280, 720, 0})
    ->Args({1280, 720, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

}  // namespace
