// The SSE2 skinning kernel: the x86-64 baseline, for CPUs without AVX2+FMA.
// Four-lane columns, multiply then add. Needs a 16-byte aligned palette
// (skinFastWith copies one that is not).
#include "engine/skin/skinning_kernels.hpp"

#if defined(SKINVIEW_SKIN_X86)
#include <emmintrin.h>
#include <xmmintrin.h>

#include <cstddef>
#include <cstdint>

#define SKINVIEW_SIMD_LEVEL 2
#include "engine/skin/skinning_simd.hpp"

namespace skinview::skin::detail {
namespace {

struct Sse2Blend {
  // N influences (0: `influences`).
  template <uint32_t N>
  [[gnu::always_inline]] static Columns columns(const uint16_t* j, const float* w, const float* palette, size_t influences) {
    const size_t n = N != 0 ? N : influences;
    // Aligned loads: legacy SSE folds only those into the multiplies.
    const float* s = palette + 16 * size_t{j[0]};
    __m128 wi = _mm_set1_ps(w[0]);
    Columns c{_mm_mul_ps(wi, _mm_load_ps(s)), _mm_mul_ps(wi, _mm_load_ps(s + 4)), _mm_mul_ps(wi, _mm_load_ps(s + 8)),
              _mm_mul_ps(wi, _mm_load_ps(s + 12))};
    for (size_t i = 1; i < n; ++i) {
      s = palette + 16 * size_t{j[i]};
      wi = _mm_set1_ps(w[i]);
      c.c0 = madd(wi, _mm_load_ps(s), c.c0);
      c.c1 = madd(wi, _mm_load_ps(s + 4), c.c1);
      c.c2 = madd(wi, _mm_load_ps(s + 8), c.c2);
      c.c3 = madd(wi, _mm_load_ps(s + 12), c.c3);
    }
    return c;
  }
};

template <uint32_t N, NormalMode M>
using Sse2Group = ColumnGroup<Sse2Blend, N, M>;

}  // namespace

void skinSse2(const Job& job) { dispatchGroups<Sse2Group>(job); }

}  // namespace skinview::skin::detail
#endif
