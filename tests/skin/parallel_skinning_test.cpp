// skinFastParallel against skinFast: the same bits, whatever the pool, the
// kernel, the stride or the mesh size (parts end where the SIMD groups do not).
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "engine/skin/skinning.hpp"
#include "engine/skin/skinning_kernels.hpp"
#include "engine/util/worker_pool.hpp"
#include "tests/skin/skin_test_rig.hpp"

namespace skinview::skin {
namespace {

using test::randomPalette;
using test::randomRig;
using test::Rig;

bool sameBits(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(glm::vec3)) == 0;
}

TEST(ParallelSkinning, EqualsTheOneThreadResultBitForBit) {
  std::mt19937 rng(77);
  WorkerPool two(2);
  WorkerPool five(5);
  // Below the grain (runs on the caller), just above two grains, an odd size
  // of many parts, and a mesh that is not a multiple of 16.
  for (size_t vertices : {size_t{1000}, 2 * kParallelGrain + 1, size_t{200003}}) {
    for (uint32_t influences : {1u, 4u, 8u}) {
      for (bool scale : {false, true}) {
        const Rig r = randomRig(rng, vertices, influences, 100);
        const std::vector<glm::mat4> palette = randomPalette(rng, 100, scale);
        std::vector<glm::vec3> p1(vertices), n1(vertices);
        ASSERT_TRUE(skinFast(r.input(), palette, scale, {p1, n1}));
        for (WorkerPool* pool : {&two, &five}) {
          std::vector<glm::vec3> p(vertices), n(vertices);
          ASSERT_TRUE(skinFastParallel(r.input(), palette, scale, {p, n}, *pool));
          EXPECT_TRUE(sameBits(p, p1)) << vertices << " vertices, " << influences << " influences, pool "
                                       << pool->size();
          EXPECT_TRUE(sameBits(n, n1)) << vertices << " vertices, " << influences << " influences, pool "
                                       << pool->size();
        }
      }
    }
  }
}

TEST(ParallelSkinning, EveryKernelAndAnInterleavedOutputSplitLikeOneThread) {
  struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;
    float uv[2];
  };
  std::mt19937 rng(78);
  WorkerPool pool(3);
  const size_t vertices = 3 * kParallelGrain + 37;
  const Rig r = randomRig(rng, vertices, 4, 64);
  const std::vector<glm::mat4> palette = randomPalette(rng, 64, false);
  for (detail::Kernel kernel : test::supportedKernels()) {
    std::vector<glm::vec3> p1(vertices), n1(vertices);
    ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, false, {p1, n1}));
    std::vector<Vertex> interleaved(vertices, Vertex{{}, {}, {9.0f, 9.0f}});
    const SkinningOutput out{StridedVec3(&interleaved[0].position.x, vertices, sizeof(Vertex)),
                             StridedVec3(&interleaved[0].normal.x, vertices, sizeof(Vertex))};
    ASSERT_TRUE(detail::skinFastWith(kernel, r.input(), palette, false, out, &pool));
    size_t differing = 0;
    for (size_t v = 0; v < vertices; ++v) {
      if (std::memcmp(&interleaved[v].position, &p1[v], sizeof(glm::vec3)) != 0 ||
          std::memcmp(&interleaved[v].normal, &n1[v], sizeof(glm::vec3)) != 0 || interleaved[v].uv[0] != 9.0f ||
          interleaved[v].uv[1] != 9.0f) {
        ++differing;
      }
    }
    EXPECT_EQ(differing, 0u) << detail::kernelName(kernel);
  }
}

TEST(ParallelSkinning, RefusesWhatTheOneThreadSkinnerRefuses) {
  std::mt19937 rng(79);
  WorkerPool pool(2);
  const Rig r = randomRig(rng, 100, 4, 8);
  const std::vector<glm::mat4> palette = randomPalette(rng, 8, false);
  std::vector<glm::vec3> tooShort(99), n(100);
  Result<void> serial = skinFast(r.input(), palette, false, {tooShort, n});
  Result<void> parallel = skinFastParallel(r.input(), palette, false, {tooShort, n}, pool);
  ASSERT_FALSE(serial);
  ASSERT_FALSE(parallel);
  EXPECT_EQ(parallel.error(), serial.error());
}

}  // namespace
}  // namespace skinview::skin
