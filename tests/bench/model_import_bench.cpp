// Model import: the DirectX .x files of Debian's assimp-testmodels (the
// largest, anim_test.x, 817 KB of text, and the two characters) and, as the
// baseline in the same run, the glTF CesiumMan. Reading the file is included;
// building the runtime is not.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

#include "engine/model/gltf_loader.hpp"
#include "engine/model/x_loader.hpp"

namespace {

void importX(benchmark::State& state, const char* name) {
  const std::filesystem::path path = std::filesystem::path("/usr/share/assimp/models/X") / name;
  size_t vertices = 0;
  for (auto _ : state) {
    skinview::Result<skinview::scene::SkinnedModel> m = skinview::model::loadXModel(path);
    if (!m) {
      state.SkipWithError(m.error().c_str());
      return;
    }
    vertices = m->mesh.vertices.size();
    benchmark::DoNotOptimize(m->mesh.vertices.data());
  }
  state.counters["vertices"] = static_cast<double>(vertices);
  state.counters["bytes"] = static_cast<double>(std::filesystem::file_size(path));
}

void BM_ImportGltfCesiumMan(benchmark::State& state) {
  const std::filesystem::path path = std::filesystem::path(SKINVIEW_SOURCE_DIR) / "../shared/models/CesiumMan/CesiumMan.gltf";
  for (auto _ : state) {
    skinview::Result<skinview::scene::SkinnedModel> m = skinview::model::loadGltfModel(path);
    if (!m) {
      state.SkipWithError(m.error().c_str());
      return;
    }
    benchmark::DoNotOptimize(m->mesh.vertices.data());
  }
}

}  // namespace

BENCHMARK_CAPTURE(importX, anim_test_x, "anim_test.x")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(importX, BCN_Epileptic_X, "BCN_Epileptic.X")->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(importX, Testwuson_X, "Testwuson.X")->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ImportGltfCesiumMan)->Unit(benchmark::kMillisecond);
