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

// One frame: record, submit, wait, read back (what `skinview render` does per frame).
void BM_RenderStaticArm(benchmark::State& state) {
  gpu::GpuContext& ctx = context();
  const VkExtent2D size{static_cast<uint32_t>(state.range(0)), static_cast<uint32_t>(state.range(1))};
  auto renderer = render::OffscreenRenderer::create(ctx.device, size);
  if (!renderer) {
    state.SkipWithError(renderer.error().c_str());
    return;
  }
  scene::Mesh mesh = scene::makeStaticArmMesh();
  render::MeshRenderer meshRenderer = render::MeshRenderer::create(ctx.device, renderer->target().renderPass(), mesh);
  const float aspect = static_cast<float>(size.width) / static_cast<float>(size.height);
  meshRenderer.setUniforms(render::litFrameUniforms(view::frameBounds(mesh.bounds(), aspect), aspect));
  for (auto _ : state) {
    image::Rgba8Image pixels = renderer->render(meshRenderer, {0.1f, 0.1f, 0.1f, 1.0f});
    benchmark::DoNotOptimize(pixels.pixels.data());
  }
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["triangles"] = static_cast<double>(mesh.indices.size() / 3);
  state.SetLabel(ctx.device.info().name);
}
BENCHMARK(BM_RenderStaticArm)->Args({320, 240})->Args({1280, 720})->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace
