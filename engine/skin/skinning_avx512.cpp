// The AVX-512 skinning kernel, chosen at run time (skinning.cpp) on CPUs with
// AVX-512 F and VL. A whole 4x4 matrix is one 16-float register, so the blend
// is one fused multiply-add per influence, half the AVX2 kernel's count.
#include "engine/skin/skinning_kernels.hpp"

#if defined(SKINVIEW_SKIN_X86)
#include <immintrin.h>

#include <cstddef>
#include <cstdint>

// Everything defined from here to the end is compiled for AVX-512; nothing
// here may be reachable on other CPUs except through skinAvx512 (skinning.cpp
// checks the CPU first). Headers are included above, outside the region.
#if defined(__clang__)
#pragma clang attribute push(__attribute__((target("avx512f,avx512vl,avx2,fma"))), apply_to = function)
#else
#pragma GCC push_options
#pragma GCC target("avx512f,avx512vl,avx2,fma")
// GCC 12.2's AVX-512 intrinsics start from `__m512 __Y = __Y;` (an undefined
// register on purpose) and -Wuninitialized reports it wherever they inline
// (GCC bug 105593, fixed in 12.3 and 13).
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif

#define SKINVIEW_SIMD_LEVEL 3
#include "engine/skin/skinning_simd.hpp"

namespace skinview::skin::detail {
namespace {

// The blended matrix: 128-bit lane c holds column c.
template <uint32_t N>
[[gnu::always_inline]] inline __m512 blend(const uint16_t* j, const float* w, const float* palette, size_t influences) {
  const size_t n = N != 0 ? N : influences;
  __m512 c = _mm512_mul_ps(_mm512_set1_ps(w[0]), _mm512_loadu_ps(palette + 16 * size_t{j[0]}));
  for (size_t i = 1; i < n; ++i) c = _mm512_fmadd_ps(_mm512_set1_ps(w[i]), _mm512_loadu_ps(palette + 16 * size_t{j[i]}), c);
  return c;
}

// Lane c (c < 3) holds four copies of v[c] (v is 3 floats, read without
// touching a fourth); lane 3 is unspecified.
inline __m512 spreadXyz(const float* v) {
  const __m512 xyz = _mm512_castps128_ps512(_mm_maskz_loadu_ps(0x7, v));
  return _mm512_permutexvar_ps(_mm512_setr_epi32(0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2, 2, 2, 2, 2, 2), xyz);
}

// The terms of M * (p, 1) column by column: lanes 0-2 of the blended matrix
// times p's components, lane 3 (the translation) as it is.
inline __m512 positionTerms(__m512 c, const float* p) { return _mm512_mask_mul_ps(c, 0x0FFF, c, spreadXyz(p)); }

// The terms of M * (n, 0) column by column.
inline __m512 normalTerms(__m512 c, const float* n) { return _mm512_maskz_mul_ps(0x0FFF, c, spreadXyz(n)); }

// Lane k of the result: the sum of the four lanes of q[k].
inline __m512 laneSums(const __m512 (&q)[4]) {
  const __m512 s01 = _mm512_add_ps(_mm512_shuffle_f32x4(q[0], q[1], _MM_SHUFFLE(1, 0, 1, 0)),
                                   _mm512_shuffle_f32x4(q[0], q[1], _MM_SHUFFLE(3, 2, 3, 2)));
  const __m512 s23 = _mm512_add_ps(_mm512_shuffle_f32x4(q[2], q[3], _MM_SHUFFLE(1, 0, 1, 0)),
                                   _mm512_shuffle_f32x4(q[2], q[3], _MM_SHUFFLE(3, 2, 3, 2)));
  return _mm512_add_ps(_mm512_shuffle_f32x4(s01, s23, _MM_SHUFFLE(2, 0, 2, 0)),
                       _mm512_shuffle_f32x4(s01, s23, _MM_SHUFFLE(3, 1, 3, 1)));
}

// Writes lanes 0-2 of each 128-bit lane as 12 contiguous floats: three
// 16-byte stores (one masked 48-byte store measured 10-15% slower on Zen 5).
inline void storeXyz4(float* d, __m512 r) {
  const __m512i pack = _mm512_setr_epi32(0, 1, 2, 4, 5, 6, 8, 9, 10, 12, 13, 14, 0, 0, 0, 0);
  const __m512 o = _mm512_permutexvar_ps(pack, r);
  _mm_storeu_ps(d, _mm512_castps512_ps128(o));
  _mm_storeu_ps(d + 4, _mm512_extractf32x4_ps(o, 1));
  _mm_storeu_ps(d + 8, _mm512_extractf32x4_ps(o, 2));
}

// Each 128-bit lane of the result: the sum of lanes 0-2 of that lane of `v`.
inline __m512 sumXyz(__m512 v) {
  const __m512 xyz = _mm512_maskz_mov_ps(0x7777, v);
  const __m512 s = _mm512_add_ps(xyz, _mm512_permute_ps(xyz, _MM_SHUFFLE(1, 0, 3, 2)));
  return _mm512_add_ps(s, _mm512_permute_ps(s, _MM_SHUFFLE(2, 3, 0, 1)));
}

// Normalises the xyz of each 128-bit lane of t (lane 3 ignored), with the
// contract's `len > 0 ? t / len : t`, negated where `sign` has the sign bit
// set, and writes them as storeXyz4 does.
inline void storeNormalized4(float* d, __m512 t, __m512 sign) {
  const __m512 len2 = sumXyz(_mm512_mul_ps(t, t));
  const __mmask16 positive = _mm512_cmp_ps_mask(len2, _mm512_setzero_ps(), _CMP_GT_OQ);
  const __m512 one = _mm512_set1_ps(1.0f);
  const __m512 inv = _mm512_mask_div_ps(one, positive, one, _mm512_sqrt_ps(len2));
  const __m512i signBit = _mm512_and_si512(_mm512_castps_si512(sign), _mm512_set1_epi32(INT32_MIN));
  storeXyz4(d, _mm512_mul_ps(t, _mm512_castsi512_ps(_mm512_xor_si512(_mm512_castps_si512(inv), signBit))));
}

// The cofactor columns [c1 x c2 | c2 x c0 | c0 x c1 | unspecified] of the
// blended matrix c: its inverse transpose times the determinant, which
// normalising removes but for the sign (see cofactorNormal in skinning_simd.hpp).
inline __m512 cofactors(__m512 c) {
  const __m512 a = _mm512_shuffle_f32x4(c, c, _MM_SHUFFLE(3, 0, 2, 1));  // c1 c2 c0 c3
  const __m512 b = _mm512_shuffle_f32x4(c, c, _MM_SHUFFLE(3, 1, 0, 2));  // c2 c0 c1 c3
  const __m512 ayzx = _mm512_permute_ps(a, _MM_SHUFFLE(3, 0, 2, 1)), azxy = _mm512_permute_ps(a, _MM_SHUFFLE(3, 1, 0, 2));
  const __m512 byzx = _mm512_permute_ps(b, _MM_SHUFFLE(3, 0, 2, 1)), bzxy = _mm512_permute_ps(b, _MM_SHUFFLE(3, 1, 0, 2));
  return _mm512_fmsub_ps(ayzx, bzxy, _mm512_mul_ps(azxy, byzx));
}

// Lane k of the result: lane 0 of q[k].
inline __m512 firstLanes(const __m512 (&q)[4]) {
  const __m512 q01 = _mm512_shuffle_f32x4(q[0], q[1], _MM_SHUFFLE(0, 0, 0, 0));
  const __m512 q23 = _mm512_shuffle_f32x4(q[2], q[3], _MM_SHUFFLE(0, 0, 0, 0));
  return _mm512_shuffle_f32x4(q01, q23, _MM_SHUFFLE(2, 0, 2, 0));
}

template <uint32_t N, NormalMode M>
struct Avx512Group {
  static constexpr uint32_t kInfluences = N;
  static constexpr bool kNormals = M != NormalMode::None;
  [[gnu::always_inline]] static void run(const Job& job, const size_t (&v)[4], float* outP, float* outN) {
    const size_t n = N != 0 ? N : job.influences;
    __m512 q[4];
    [[maybe_unused]] __m512 qn[4], det[4];
#pragma GCC unroll 4  // keeps the four vertices' results in registers
    for (int k = 0; k < 4; ++k) {
      const __m512 c = blend<N>(job.joints + n * v[k], job.weights + n * v[k], job.palette, n);
      q[k] = positionTerms(c, job.positions + 3 * v[k]);
      if constexpr (M == NormalMode::Rotate) {
        qn[k] = normalTerms(c, job.normals + 3 * v[k]);
      } else if constexpr (M == NormalMode::InverseTranspose) {
        const __m512 k3 = cofactors(c);
        qn[k] = normalTerms(k3, job.normals + 3 * v[k]);
        det[k] = _mm512_mul_ps(c, k3);  // lane 0: c0 * (c1 x c2), whose xyz sum is the determinant
      }
    }
    storeXyz4(outP, laneSums(q));
    if constexpr (M == NormalMode::Rotate) {
      storeNormalized4(outN, laneSums(qn), _mm512_setzero_ps());
    } else if constexpr (M == NormalMode::InverseTranspose) {
      storeNormalized4(outN, laneSums(qn), sumXyz(firstLanes(det)));
    }
  }
};

}  // namespace

void skinAvx512(const Job& job) { dispatchGroups<Avx512Group>(job); }

}  // namespace skinview::skin::detail

#if defined(__clang__)
#pragma clang attribute pop
#else
#pragma GCC diagnostic pop
#pragma GCC pop_options
#endif
#endif
