// Internal to the skinning kernels: 4-lane helpers shared by the SSE2, AVX2
// and AVX-512 translation units. Each of them includes this file once, after
// <immintrin.h> and inside its own target region, with SKINVIEW_SIMD_LEVEL
// set (2: SSE2 only; 3: also SSE4.1 and FMA). Everything here has internal
// linkage, so each unit gets its own copy compiled for its own instruction
// set (no inline function of one ISA can be picked by the linker for another).
// No header is included from here for the same reason.
#if !defined(SKINVIEW_SIMD_LEVEL)
#error "define SKINVIEW_SIMD_LEVEL and include <immintrin.h> before engine/skin/skinning_simd.hpp"
#endif

namespace skinview::skin::detail {
namespace {

inline __m128 madd(__m128 a, __m128 b, __m128 c) {  // a * b + c
#if SKINVIEW_SIMD_LEVEL >= 3
  return _mm_fmadd_ps(a, b, c);
#else
  return _mm_add_ps(_mm_mul_ps(a, b), c);
#endif
}

inline __m128 msub(__m128 a, __m128 b, __m128 c) {  // a * b - c
#if SKINVIEW_SIMD_LEVEL >= 3
  return _mm_fmsub_ps(a, b, c);
#else
  return _mm_sub_ps(_mm_mul_ps(a, b), c);
#endif
}

// Writes lanes 0-2 of four vectors as 12 contiguous floats (lane 3 is
// ignored): three 16-byte stores instead of eight 8- and 4-byte ones, none
// split across cache lines when `d` is 16-byte aligned.
inline void storeXyz4(float* d, __m128 r0, __m128 r1, __m128 r2, __m128 r3) {
#if SKINVIEW_SIMD_LEVEL >= 3
  const __m128 o0 = _mm_insert_ps(r0, r1, 0x30);  // x0 y0 z0 x1
#else
  const __m128 o0 = _mm_shuffle_ps(r0, _mm_shuffle_ps(r1, r0, _MM_SHUFFLE(2, 2, 0, 0)), _MM_SHUFFLE(0, 2, 1, 0));
#endif
  const __m128 o1 = _mm_shuffle_ps(r1, r2, _MM_SHUFFLE(1, 0, 2, 1));  // y1 z1 x2 y2
  const __m128 t = _mm_shuffle_ps(r2, r3, _MM_SHUFFLE(0, 0, 2, 2));   // z2 z2 x3 x3
  const __m128 o2 = _mm_shuffle_ps(t, r3, _MM_SHUFFLE(2, 1, 2, 0));   // z2 x3 y3 z3
  _mm_storeu_ps(d, o0);
  _mm_storeu_ps(d + 4, o1);
  _mm_storeu_ps(d + 8, o2);
}

// Writes x[i], y[i], z[i] of four vertices as 12 contiguous floats.
inline void storeSoa4(float* d, __m128 x, __m128 y, __m128 z) {
  const __m128 xy01 = _mm_unpacklo_ps(x, y);                            // x0 y0 x1 y1
  const __m128 xz = _mm_shuffle_ps(x, z, _MM_SHUFFLE(0, 0, 1, 0));       // x0 x1 z0 z0
  const __m128 yz1 = _mm_shuffle_ps(y, z, _MM_SHUFFLE(1, 1, 1, 1));      // y1 y1 z1 z1
  const __m128 xy23 = _mm_unpackhi_ps(x, y);                            // x2 y2 x3 y3
  const __m128 zxy = _mm_shuffle_ps(z, xy23, _MM_SHUFFLE(3, 2, 3, 2));  // z2 z3 x3 y3
  _mm_storeu_ps(d, _mm_shuffle_ps(xy01, xz, _MM_SHUFFLE(1, 2, 1, 0)));        // x0 y0 z0 x1
  _mm_storeu_ps(d + 4, _mm_shuffle_ps(yz1, xy23, _MM_SHUFFLE(1, 0, 2, 0)));   // y1 z1 x2 y2
  _mm_storeu_ps(d + 8, _mm_shuffle_ps(zxy, zxy, _MM_SHUFFLE(1, 3, 2, 0)));    // z2 x3 y3 z3
}

// Lanes 0-2 of four vectors as x, y, z across the four (lane 3 is ignored).
inline void transposeXyz4(__m128 t0, __m128 t1, __m128 t2, __m128 t3, __m128& x, __m128& y, __m128& z) {
  const __m128 a = _mm_unpacklo_ps(t0, t1), b = _mm_unpackhi_ps(t0, t1);
  const __m128 c = _mm_unpacklo_ps(t2, t3), e = _mm_unpackhi_ps(t2, t3);
  x = _mm_movelh_ps(a, c);
  y = _mm_movehl_ps(c, a);
  z = _mm_movelh_ps(b, e);
}

// 1 / |v| where |v|^2 = len2 > 0, else 1: the contract's `len > 0 ? v / len : v`
// (as v * (1 / len), within an ulp of the division).
inline __m128 inverseLength(__m128 len2) {
  const __m128 positive = _mm_cmpgt_ps(len2, _mm_setzero_ps());
  const __m128 one = _mm_set1_ps(1.0f);
  const __m128 inv = _mm_div_ps(one, _mm_sqrt_ps(len2));
  return _mm_or_ps(_mm_and_ps(positive, inv), _mm_andnot_ps(positive, one));
}

// Normalises four normals (lanes 0-2 of t0..t3) and writes them as 12 floats.
inline void storeNormalized4(float* d, __m128 t0, __m128 t1, __m128 t2, __m128 t3) {
  __m128 x, y, z;
  transposeXyz4(t0, t1, t2, t3, x, y, z);
  const __m128 inv = inverseLength(madd(z, z, madd(y, y, _mm_mul_ps(x, x))));
  storeSoa4(d, _mm_mul_ps(x, inv), _mm_mul_ps(y, inv), _mm_mul_ps(z, inv));
}

// As storeNormalized4, each normal negated where its determinant is negative:
// lanes 0-2 of d0..d3 are the three products whose sum is the determinant.
inline void storeNormalized4(float* d, __m128 t0, __m128 t1, __m128 t2, __m128 t3, __m128 d0, __m128 d1, __m128 d2,
                             __m128 d3) {
  __m128 x, y, z, dx, dy, dz;
  transposeXyz4(t0, t1, t2, t3, x, y, z);
  transposeXyz4(d0, d1, d2, d3, dx, dy, dz);
  const __m128 sign = _mm_and_ps(_mm_add_ps(_mm_add_ps(dx, dy), dz), _mm_set1_ps(-0.0f));
  const __m128 inv = _mm_xor_ps(inverseLength(madd(z, z, madd(y, y, _mm_mul_ps(x, x)))), sign);
  storeSoa4(d, _mm_mul_ps(x, inv), _mm_mul_ps(y, inv), _mm_mul_ps(z, inv));
}

inline __m128 splat(const float* p) { return _mm_set1_ps(*p); }

// The normal n (3 floats) times the blended upper 3x3 (columns c0..c2), not
// yet normalised: the palette is rotation only.
inline __m128 rotateNormal(__m128 c0, __m128 c1, __m128 c2, const float* n) {
  return madd(c0, splat(n), madd(c1, splat(n + 1), _mm_mul_ps(c2, splat(n + 2))));
}

// The normal n times the inverse transpose of the blended 3x3, up to the
// positive factor 1 / |det|, which normalising removes:
//   inverse(transpose(B)) = [c1 x c2, c2 x c0, c0 x c1] / det,  det = c0 . (c1 x c2).
// `det` receives c0 * (c1 x c2) lane by lane (lanes 0-2 sum to the determinant),
// for storeNormalized4 to take the sign from.
inline __m128 cofactorNormal(__m128 c0, __m128 c1, __m128 c2, const float* n, __m128& det) {
  const __m128 c0yzx = _mm_shuffle_ps(c0, c0, _MM_SHUFFLE(3, 0, 2, 1)), c0zxy = _mm_shuffle_ps(c0, c0, _MM_SHUFFLE(3, 1, 0, 2));
  const __m128 c1yzx = _mm_shuffle_ps(c1, c1, _MM_SHUFFLE(3, 0, 2, 1)), c1zxy = _mm_shuffle_ps(c1, c1, _MM_SHUFFLE(3, 1, 0, 2));
  const __m128 c2yzx = _mm_shuffle_ps(c2, c2, _MM_SHUFFLE(3, 0, 2, 1)), c2zxy = _mm_shuffle_ps(c2, c2, _MM_SHUFFLE(3, 1, 0, 2));
  const __m128 k0 = msub(c1yzx, c2zxy, _mm_mul_ps(c1zxy, c2yzx));  // c1 x c2
  const __m128 k1 = msub(c2yzx, c0zxy, _mm_mul_ps(c2zxy, c0yzx));  // c2 x c0
  const __m128 k2 = msub(c0yzx, c1zxy, _mm_mul_ps(c0zxy, c1yzx));  // c0 x c1
  det = _mm_mul_ps(c0, k0);
  return madd(k0, splat(n), madd(k1, splat(n + 1), _mm_mul_ps(k2, splat(n + 2))));
}

// ---- The loop all kernels share ------------------------------------------

enum class NormalMode { None, Rotate, InverseTranspose };

// How far ahead (in vertices) the input streams are prefetched. The hardware
// prefetchers alone leave the loop waiting for memory on meshes larger than
// the caches (on 1 M vertices the AVX-512 kernel gained 60%, AVX2 2%); 64 to 256
// measured alike. (Non-temporal stores of the outputs measured 10% slower.)
constexpr size_t kPrefetchAhead = 128;

// n: influences per vertex.
[[gnu::always_inline]] inline void prefetchInputs(const Job& job, size_t n, bool normals, size_t v) {
  _mm_prefetch(reinterpret_cast<const char*>(job.joints + n * v), _MM_HINT_T0);
  _mm_prefetch(reinterpret_cast<const char*>(job.weights + n * v), _MM_HINT_T0);
  _mm_prefetch(reinterpret_cast<const char*>(job.positions + 3 * v), _MM_HINT_T0);
  if (normals) _mm_prefetch(reinterpret_cast<const char*>(job.normals + 3 * v), _MM_HINT_T0);
}

// Writes `count` xyz triples from the packed `s` to `d`, `stride` floats apart.
inline void scatterXyz(float* d, size_t stride, const float* s, size_t count) {
  for (size_t i = 0; i < count; ++i) {
    d[stride * i + 0] = s[3 * i + 0];
    d[stride * i + 1] = s[3 * i + 1];
    d[stride * i + 2] = s[3 * i + 2];
  }
}

// Runs Group::run(job, v, outPositions, outNormals) on groups of four vertices
// v[0..3], writing 12 floats of positions (and of normals) at the outputs. The
// last, partial group repeats its last vertex and goes through a local buffer,
// so every vertex takes the same arithmetic (a vertex's result does not depend
// on its place in the mesh). With strided outputs (interleaved vertices) every
// group goes through the local buffer and is scattered from there: the same
// arithmetic, so the same bits as packed outputs. Each group reads its inputs
// before writing, so skinning in place (outputs over inputs) works.
// Group::kInfluences is the influence count (0: read it from the job),
// Group::kNormals whether there are normals.
template <class Group, bool kPacked>
inline void forEachGroupOf(const Job& jobIn) {
  // A local copy: the SIMD stores may alias anything, and would otherwise make
  // the compiler reload every field of the job after each group.
  const Job job = jobIn;
  const size_t n = Group::kInfluences != 0 ? Group::kInfluences : job.influences;
  const size_t count = job.count;
  float* const outP = job.outPositions;
  float* const outN = job.outNormals;
  const size_t strideP = kPacked ? 3 : job.outPositionStride;
  const size_t strideN = kPacked ? 3 : job.outNormalStride;
  const auto runGroup = [&](const size_t (&group)[4], size_t v) {
    if constexpr (kPacked) {
      Group::run(job, group, outP + 3 * v, Group::kNormals ? outN + 3 * v : nullptr);
    } else {
      float p[12], nrm[12];
      Group::run(job, group, p, nrm);
      scatterXyz(outP + strideP * v, strideP, p, 4);
      if (Group::kNormals) scatterXyz(outN + strideN * v, strideN, nrm, 4);
    }
  };
  size_t v = 0;
  for (; v + 4 + kPrefetchAhead <= count; v += 4) {  // prefetching only addresses inside the arrays
    prefetchInputs(job, n, Group::kNormals, v + kPrefetchAhead);
    const size_t group[4] = {v, v + 1, v + 2, v + 3};
    runGroup(group, v);
  }
  for (; v + 4 <= count; v += 4) {
    const size_t group[4] = {v, v + 1, v + 2, v + 3};
    runGroup(group, v);
  }
  if (v < count) {
    const size_t last = count - 1;
    const size_t group[4] = {v, v + 1 < last ? v + 1 : last, v + 2 < last ? v + 2 : last, last};
    float p[12], nrm[12];
    Group::run(job, group, p, nrm);
    scatterXyz(outP + strideP * v, strideP, p, count - v);
    if (Group::kNormals) scatterXyz(outN + strideN * v, strideN, nrm, count - v);
  }
}

template <class Group>
inline void forEachGroup(const Job& job) {
  const bool packed = job.outPositionStride == 3 && (job.outNormals == nullptr || job.outNormalStride == 3);
  if (packed) {
    forEachGroupOf<Group, true>(job);
  } else {
    forEachGroupOf<Group, false>(job);
  }
}

// forEachGroup with Group<N, M>: N the influence count when it is 1 to 4 (the
// blend loop then unrolls), 0 for any other count (read from the job).
template <template <uint32_t, NormalMode> class Group, NormalMode M>
inline void dispatchInfluences(const Job& job) {
  switch (job.influences) {
    case 1: forEachGroup<Group<1, M>>(job); break;
    case 2: forEachGroup<Group<2, M>>(job); break;
    case 3: forEachGroup<Group<3, M>>(job); break;
    case 4: forEachGroup<Group<4, M>>(job); break;
    default: forEachGroup<Group<0, M>>(job); break;
  }
}

template <template <uint32_t, NormalMode> class Group>
inline void dispatchGroups(const Job& job) {
  if (job.normals == nullptr) {
    dispatchInfluences<Group, NormalMode::None>(job);
  } else if (job.inverseTranspose) {
    dispatchInfluences<Group, NormalMode::InverseTranspose>(job);
  } else {
    dispatchInfluences<Group, NormalMode::Rotate>(job);
  }
}

// ---- Kernels that blend four 4-float columns per vertex (SSE2, AVX2) ------

struct Columns {
  __m128 c0, c1, c2, c3;  // the blended matrix, column by column
};

// Four vertices: Blend::template columns<N>(joints, weights, palette, influences)
// gives each vertex's blended matrix, which transforms the position once and
// the normal as M says.
template <class Blend, uint32_t N, NormalMode M>
struct ColumnGroup {
  static constexpr uint32_t kInfluences = N;
  static constexpr bool kNormals = M != NormalMode::None;
  [[gnu::always_inline]] static void run(const Job& job, const size_t (&v)[4], float* outP, float* outN) {
    const size_t n = N != 0 ? N : job.influences;
    __m128 r[4];
    [[maybe_unused]] __m128 t[4], det[4];
#pragma GCC unroll 4  // keeps the four vertices' results in registers
    for (int k = 0; k < 4; ++k) {
      const Columns c = Blend::template columns<N>(job.joints + n * v[k], job.weights + n * v[k], job.palette, n);
      const float* p = job.positions + 3 * v[k];
      r[k] = madd(c.c0, splat(p), madd(c.c1, splat(p + 1), madd(c.c2, splat(p + 2), c.c3)));
      if constexpr (M == NormalMode::Rotate) {
        t[k] = rotateNormal(c.c0, c.c1, c.c2, job.normals + 3 * v[k]);
      } else if constexpr (M == NormalMode::InverseTranspose) {
        t[k] = cofactorNormal(c.c0, c.c1, c.c2, job.normals + 3 * v[k], det[k]);
      }
    }
    storeXyz4(outP, r[0], r[1], r[2], r[3]);
    if constexpr (M == NormalMode::Rotate) {
      storeNormalized4(outN, t[0], t[1], t[2], t[3]);
    } else if constexpr (M == NormalMode::InverseTranspose) {
      storeNormalized4(outN, t[0], t[1], t[2], t[3], det[0], det[1], det[2], det[3]);
    }
  }
};

}  // namespace
}  // namespace skinview::skin::detail
