// The AVX2+FMA skinning kernel, chosen at run time (skinning.cpp) on CPUs that
// have both. Columns 0-1 and 2-3 of a matrix are 8 contiguous floats, so the
// blend is two fused multiply-adds per influence.
#include "engine/skin/skinning_kernels.hpp"

#if defined(SKINVIEW_SKIN_X86)
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

// Everything defined from here to the end is compiled for AVX2+FMA; nothing
// here may be reachable on other CPUs except through skinAvx2 (skinning.cpp
// checks the CPU first). Headers are included above, outside the region.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx2,fma"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx2,fma")
#endif

#define SKINVIEW_SIMD_LEVEL 3
#include "engine/skin/skinning_simd.hpp"

namespace skinview::skin::detail {
namespace {

struct Avx2Blend {
  // N influences (0: `influences`).
  template <uint32_t N>
  [[gnu::always_inline]] static Columns columns(const uint16_t* j, const float* w, const float* palette, size_t influences) {
    const size_t n = N != 0 ? N : influences;
    // Byte offsets (64 a matrix) from two bases, the matrices' first and second
    // halves: GCC then folds base + offset into both loads' addressing instead
    // of adding them once per matrix (four instructions a vertex fewer).
    const char* lo = reinterpret_cast<const char*>(palette);
    const char* hi = lo + 32;
    size_t off = size_t{j[0]} << 6;
    __m256 wi = _mm256_broadcast_ss(w);
    __m256 c01 = _mm256_mul_ps(wi, _mm256_loadu_ps(reinterpret_cast<const float*>(lo + off)));
    __m256 c23 = _mm256_mul_ps(wi, _mm256_loadu_ps(reinterpret_cast<const float*>(hi + off)));
    for (size_t i = 1; i < n; ++i) {
      off = size_t{j[i]} << 6;
      wi = _mm256_broadcast_ss(w + i);
      c01 = _mm256_fmadd_ps(wi, _mm256_loadu_ps(reinterpret_cast<const float*>(lo + off)), c01);
      c23 = _mm256_fmadd_ps(wi, _mm256_loadu_ps(reinterpret_cast<const float*>(hi + off)), c23);
    }
    return {_mm256_castps256_ps128(c01), _mm256_extractf128_ps(c01, 1), _mm256_castps256_ps128(c23),
            _mm256_extractf128_ps(c23, 1)};
  }
};

template <uint32_t N, NormalMode M>
using Avx2Group = ColumnGroup<Avx2Blend, N, M>;

}  // namespace

void skinAvx2(const Job& job) { dispatchGroups<Avx2Group>(job); }

}  // namespace skinview::skin::detail

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC pop_options
#endif
#endif
