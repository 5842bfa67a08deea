// CPU skinning throughput (vertices per second, one core and every core, 4
// influences, 1 M vertices, 100 bones) and animation sampling cost per bone
// per frame.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/anim/animation.hpp"
#include "engine/anim/pose.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/skin/skinning.hpp"
#include "engine/skin/skinning_kernels.hpp"
#include "engine/util/worker_pool.hpp"

using namespace skinview;

namespace {

constexpr size_t kVertices = 1'000'000;
constexpr uint16_t kBones = 100;

struct Workload {
  std::vector<glm::vec3> positions, normals, outPositions, outNormals;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  std::vector<glm::mat4> palette;
  Workload() {
    std::mt19937 rng(3);
    std::uniform_real_distribution<float> u(-1.0f, 1.0f);
    for (size_t v = 0; v < kVertices; ++v) {
      positions.push_back({u(rng), u(rng), u(rng)});
      normals.push_back(glm::normalize(glm::vec3(u(rng), u(rng), 1.5f)));
      for (int i = 0; i < 4; ++i) {
        joints.push_back(static_cast<uint16_t>(std::uniform_int_distribution<int>(0, kBones - 1)(rng)));
        weights.push_back(0.25f);
      }
    }
    for (uint16_t b = 0; b < kBones; ++b) {
      palette.push_back(glm::rotate(glm::translate(glm::mat4(1.0f), glm::vec3(u(rng), u(rng), u(rng))), u(rng),
                                    glm::vec3(0, 1, 0)));
    }
    outPositions.resize(kVertices);
    outNormals.resize(kVertices);
  }
};

Workload& workload() {
  static Workload w;
  return w;
}

// `inverseTranspose` passes paletteHasScale = true (the palette has none; the
// normals then take the inverse-transpose path all the same).
template <auto Skin>
void skinBench(benchmark::State& state, bool withNormals, bool inverseTranspose = false) {
  Workload& w = workload();
  skin::SkinningInput in{4, w.joints, w.weights, w.positions, withNormals ? std::span<const glm::vec3>(w.normals) : std::span<const glm::vec3>()};
  skin::SkinningOutput out{w.outPositions, withNormals ? std::span<glm::vec3>(w.outNormals) : std::span<glm::vec3>()};
  for (auto _ : state) {
    if (!Skin(in, w.palette, inverseTranspose, out)) {
      state.SkipWithError("skinning failed");
      break;
    }
    benchmark::DoNotOptimize(w.outPositions.data());
  }
  state.counters.emplace("threads", 1);  // the same columns in every row (the CSV report needs them)
  state.counters["vertices/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * static_cast<double>(kVertices), benchmark::Counter::kIsRate);
}

void BM_SkinFast_Positions(benchmark::State& s) { skinBench<skin::skinFast>(s, false); }
void BM_SkinFast_PositionsNormals(benchmark::State& s) { skinBench<skin::skinFast>(s, true); }
void BM_SkinFast_PositionsNormalsScaled(benchmark::State& s) { skinBench<skin::skinFast>(s, true, true); }
void BM_SkinReference_Positions(benchmark::State& s) { skinBench<skin::skinReference>(s, false); }
BENCHMARK(BM_SkinFast_Positions)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinFast_PositionsNormals)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinFast_PositionsNormalsScaled)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinReference_Positions)->Unit(benchmark::kMillisecond);

// skinFastParallel over a pool of every core this process may use, beside
// the one-thread figures above (the ratio is the speed-up on this machine).
WorkerPool& benchPool() {
  static WorkerPool pool(WorkerPool::availableCores());
  return pool;
}
Result<void> skinOnEveryCore(const skin::SkinningInput& in, std::span<const glm::mat4> palette, bool scale,
                             const skin::SkinningOutput& out) {
  return skin::skinFastParallel(in, palette, scale, out, benchPool());
}
void BM_SkinFastParallel_Positions(benchmark::State& s) {
  s.counters["threads"] = benchPool().size();
  skinBench<skinOnEveryCore>(s, false);
}
void BM_SkinFastParallel_PositionsNormals(benchmark::State& s) {
  s.counters["threads"] = benchPool().size();
  skinBench<skinOnEveryCore>(s, true);
}
BENCHMARK(BM_SkinFastParallel_Positions)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SkinFastParallel_PositionsNormals)->Unit(benchmark::kMillisecond)->UseRealTime();

// Each kernel behind skinFast, forced (skipped where the CPU lacks it).
template <skin::detail::Kernel K>
Result<void> skinWithKernel(const skin::SkinningInput& in, std::span<const glm::mat4> palette, bool scale,
                            const skin::SkinningOutput& out) {
  return skin::detail::skinFastWith(K, in, palette, scale, out);
}

template <skin::detail::Kernel K>
void kernelBench(benchmark::State& state, bool withNormals) {
  if (!skin::detail::kernelSupported(K)) {
    state.SkipWithError("this CPU cannot run the kernel");
    return;
  }
  skinBench<skinWithKernel<K>>(state, withNormals);
}

using skin::detail::Kernel;
void BM_SkinKernel_Positions_Scalar(benchmark::State& s) { kernelBench<Kernel::Scalar>(s, false); }
void BM_SkinKernel_Positions_Sse2(benchmark::State& s) { kernelBench<Kernel::Sse2>(s, false); }
void BM_SkinKernel_Positions_Avx2(benchmark::State& s) { kernelBench<Kernel::Avx2>(s, false); }
void BM_SkinKernel_Positions_Avx512(benchmark::State& s) { kernelBench<Kernel::Avx512>(s, false); }
void BM_SkinKernel_PositionsNormals_Scalar(benchmark::State& s) { kernelBench<Kernel::Scalar>(s, true); }
void BM_SkinKernel_PositionsNormals_Sse2(benchmark::State& s) { kernelBench<Kernel::Sse2>(s, true); }
void BM_SkinKernel_PositionsNormals_Avx2(benchmark::State& s) { kernelBench<Kernel::Avx2>(s, true); }
void BM_SkinKernel_PositionsNormals_Avx512(benchmark::State& s) { kernelBench<Kernel::Avx512>(s, true); }
BENCHMARK(BM_SkinKernel_Positions_Scalar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinKernel_Positions_Sse2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinKernel_Positions_Avx2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinKernel_Positions_Avx512)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinKernel_PositionsNormals_Scalar)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinKernel_PositionsNormals_Sse2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinKernel_PositionsNormals_Avx2)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SkinKernel_PositionsNormals_Avx512)->Unit(benchmark::kMillisecond);

// Sampling a 100-bone animation with 3 channels of 200 linear keys per bone,
// playing forward at 60 frames per second (the cursor's case).
void BM_SampleAnimation_PerBone(benchmark::State& state) {
  anim::RawSkeleton raw;
  for (int i = 0; i < kBones; ++i) {
    std::string name = "b";  // (not "b" + to_string: GCC 12 -O3 reports a false -Wrestrict)
    name += std::to_string(i);
    raw.bones.push_back({name, i - 1, {}, 1.0f});
  }
  anim::Skeleton skeleton = std::move(anim::buildSkeleton(raw)).value();
  anim::RawAnimation clip{"clip", 0.0f, {}, {}};
  for (int i = 0; i < kBones; ++i) {
    anim::RawTrack t;
    t.bone = raw.bones[static_cast<size_t>(i)].name;
    for (int k = 0; k < 200; ++k) {
      const float time = static_cast<float>(k) * 0.05f;
      t.rotation.times.push_back(time);
      t.rotation.values.push_back(glm::angleAxis(time, glm::vec3(0, 0, 1)));
      t.translation.times.push_back(time);
      t.translation.values.push_back({0.0f, 1.0f + 0.01f * time, 0.0f});
      t.scale.times.push_back(time);
      t.scale.values.push_back(glm::vec3(1.0f));
    }
    clip.tracks.push_back(std::move(t));
  }
  anim::Animation animation = std::move(anim::buildAnimation(clip, skeleton)).value();
  std::vector<anim::Transform> local(kBones);
  anim::SamplingCache cache;
  float time = 0.0f;
  for (auto _ : state) {
    time = time + 1.0f / 60.0f;
    if (time > animation.duration) time = 0.0f;
    if (!anim::sampleAnimation(animation, skeleton, time, cache, local)) state.SkipWithError("sampling failed");
    benchmark::DoNotOptimize(local.data());
  }
  // Shown as "N s": N is nanoseconds per bone (seconds per 1e9 bones).
  state.counters["ns/bone"] = benchmark::Counter(static_cast<double>(state.iterations()) * kBones * 1e-9,
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SampleAnimation_PerBone);

// The whole CPU frame of the built-in arm: sample, compose, palette, skin.
void BM_ArmFrame(benchmark::State& state) {
  scene::SkinnedRuntime arm = std::move(scene::buildSkinnedRuntime(scene::makeArmModel())).value();
  std::vector<glm::vec3> p(arm.vertexCount()), n(arm.vertexCount());
  float time = 0.0f;
  for (auto _ : state) {
    time = time + 1.0f / 60.0f;
    if (time > 4.0f) time = 0.0f;
    auto palette = scene::samplePalette(arm, size_t{0}, time);
    if (!palette || !skin::skinFast(arm.skinningInput(), *palette, false, {p, n})) state.SkipWithError("frame failed");
    benchmark::DoNotOptimize(p.data());
  }
  state.counters["vertices"] = static_cast<double>(arm.vertexCount());
}
BENCHMARK(BM_ArmFrame)->Unit(benchmark::kMicrosecond);

}  // namespace
