#include "engine/skin/skinning.hpp"

#include <cmath>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define SKINVIEW_HAVE_AVX2_PATH 1
#endif
#include <string>
#include <vector>

namespace skinview::skin {
namespace {

std::string sizeText(size_t n) { return std::to_string(n); }

// The blended 3x3 (upper-left) of a matrix sum, applied to a normal.
template <typename Mat3, typename Vec3>
Vec3 transformNormal(const Mat3& blended, const Vec3& n, bool inverseTranspose) {
  Vec3 out = inverseTranspose ? glm::inverse(glm::transpose(blended)) * n : blended * n;
  const auto len = glm::length(out);
  return len > 0 ? out / len : out;
}

}  // namespace

Result<void> validateSizes(const SkinningInput& in, size_t paletteSize, const SkinningOutput& out) {
  const size_t vertices = in.positions.size();
  if (in.influences == 0) return makeError("skinning: influences per vertex must be at least 1");
  if (in.joints.size() != vertices * in.influences || in.weights.size() != vertices * in.influences) {
    return makeError("skinning: " + sizeText(vertices) + " vertices with " + sizeText(in.influences) +
                     " influences need " + sizeText(vertices * in.influences) + " joints and weights, got " +
                     sizeText(in.joints.size()) + " and " + sizeText(in.weights.size()));
  }
  if (!in.normals.empty() && in.normals.size() != vertices) {
    return makeError("skinning: " + sizeText(in.normals.size()) + " normals for " + sizeText(vertices) + " vertices");
  }
  if (out.positions.size() != vertices) {
    return makeError("skinning: the output holds " + sizeText(out.positions.size()) + " positions, the input " +
                     sizeText(vertices));
  }
  if (out.normals.size() != in.normals.size()) {
    return makeError("skinning: the output holds " + sizeText(out.normals.size()) + " normals, the input " +
                     sizeText(in.normals.size()));
  }
  if (paletteSize == 0 && vertices > 0) return makeError("skinning: the palette is empty");
  return {};
}

Result<void> validateInfluences(const SkinningInput& in, uint32_t boneCount) {
  if (in.influences == 0) return makeError("skinning: influences per vertex must be at least 1");
  if (in.joints.size() != in.weights.size() || in.joints.size() != in.positions.size() * in.influences) {
    return makeError("skinning: joint and weight counts do not match the vertex count");
  }
  for (size_t i = 0; i < in.joints.size(); ++i) {
    const size_t vertex = i / in.influences, slot = i % in.influences;
    const std::string where = "vertex " + std::to_string(vertex) + ", influence " + std::to_string(slot);
    if (!std::isfinite(in.weights[i])) return makeError(where + ": the weight is not a finite number");
    if (in.weights[i] < 0.0f) return makeError(where + ": the weight " + std::to_string(in.weights[i]) + " is negative");
    // Even a zero weight must name a bone: the fast path reads the matrix.
    if (in.joints[i] >= boneCount) {
      return makeError(where + ": bone index " + std::to_string(in.joints[i]) + " is out of range (the skeleton has " +
                       std::to_string(boneCount) + " bones)");
    }
  }
  return {};
}

bool paletteHasScale(std::span<const glm::mat4> palette) {
  for (const glm::mat4& m : palette) {
    const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
    if (std::abs(glm::dot(c0, c0) - 1.0f) > 2e-4f || std::abs(glm::dot(c1, c1) - 1.0f) > 2e-4f ||
        std::abs(glm::dot(c2, c2) - 1.0f) > 2e-4f) {
      return true;
    }
    if (std::abs(glm::dot(c0, c1)) > 1e-4f || std::abs(glm::dot(c1, c2)) > 1e-4f || std::abs(glm::dot(c0, c2)) > 1e-4f) {
      return true;
    }
  }
  return false;
}

Result<void> skinReference(const SkinningInput& in, std::span<const glm::mat4> palette, bool paletteHasScale,
                           const SkinningOutput& out) {
  if (auto ok = validateSizes(in, palette.size(), out); !ok) return ok;
  std::vector<glm::dmat4> S(palette.begin(), palette.end());
  for (size_t v = 0; v < in.positions.size(); ++v) {
    const glm::dvec4 p(glm::dvec3(in.positions[v]), 1.0);
    glm::dvec4 sum(0.0);
    glm::dmat3 blended(0.0);
    for (uint32_t i = 0; i < in.influences; ++i) {
      const size_t k = v * in.influences + i;
      const uint16_t b = in.joints[k];
      if (b >= S.size()) return makeError("skinning: vertex " + std::to_string(v) + " names bone " + std::to_string(b) + " outside the palette");
      const double w = static_cast<double>(in.weights[k]);
      sum += w * (S[b] * p);  // v = sum_i w[i] * S[b[i]] * p
      blended += w * glm::dmat3(S[b]);
    }
    out.positions[v] = glm::vec3(sum);
    if (!in.normals.empty()) {
      out.normals[v] = glm::vec3(transformNormal(blended, glm::dvec3(in.normals[v]), paletteHasScale));
    }
  }
  return {};
}

namespace {

#if defined(__SSE2__)
// Four influences: blend the four matrices column by column in SSE registers
// (the columns of a glm::mat4 are 16 contiguous bytes), then transform once.
void skinFour(const SkinningInput& in, const float* S, size_t bones, bool inverseTranspose, const SkinningOutput& out) {
  const bool normals = !in.normals.empty();
  for (size_t v = 0; v < in.positions.size(); ++v) {
    const uint16_t* j = &in.joints[v * 4];
    const float* w = &in.weights[v * 4];
    __m128 c[4];
    for (int col = 0; col < 4; ++col) c[col] = _mm_setzero_ps();
    for (int i = 0; i < 4; ++i) {
      const float* s = S + 16 * (j[i] < bones ? j[i] : 0);  // validated at load; never read outside
      const __m128 wi = _mm_set1_ps(w[i]);
      for (int col = 0; col < 4; ++col) c[col] = _mm_add_ps(c[col], _mm_mul_ps(wi, _mm_loadu_ps(s + 4 * col)));
    }
    const glm::vec3 p = in.positions[v];
    const __m128 r = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c[0], _mm_set1_ps(p.x)), _mm_mul_ps(c[1], _mm_set1_ps(p.y))),
                                _mm_add_ps(_mm_mul_ps(c[2], _mm_set1_ps(p.z)), c[3]));
    alignas(16) float result[4];
    _mm_store_ps(result, r);
    out.positions[v] = glm::vec3(result[0], result[1], result[2]);
    if (normals) {
      const glm::vec3 n = in.normals[v];
      if (!inverseTranspose) {  // the blended 3x3 applied in the registers, as for positions
        const __m128 t = _mm_add_ps(_mm_add_ps(_mm_mul_ps(c[0], _mm_set1_ps(n.x)), _mm_mul_ps(c[1], _mm_set1_ps(n.y))),
                                    _mm_mul_ps(c[2], _mm_set1_ps(n.z)));
        _mm_store_ps(result, t);
        const glm::vec3 tn(result[0], result[1], result[2]);
        const float len = glm::length(tn);
        out.normals[v] = len > 0.0f ? tn / len : tn;
      } else {
        alignas(16) float m0[4], m1[4], m2[4];
        _mm_store_ps(m0, c[0]);
        _mm_store_ps(m1, c[1]);
        _mm_store_ps(m2, c[2]);
        const glm::mat3 blended(m0[0], m0[1], m0[2], m1[0], m1[1], m1[2], m2[0], m2[1], m2[2]);
        out.normals[v] = transformNormal(blended, n, true);
      }
    }
  }
}
#endif

#if defined(SKINVIEW_HAVE_AVX2_PATH)
// Four influences with AVX2 + FMA, chosen at run time when the CPU has them:
// columns 0-1 and 2-3 of each matrix are 8 contiguous floats, so the blend is
// 8 fused multiply-adds per vertex.
__attribute__((target("avx2,fma"))) void skinFourAvx2(const SkinningInput& in, const float* S,
                                                       bool inverseTranspose, const SkinningOutput& out) {
  const bool normals = !in.normals.empty();
  const size_t count = in.positions.size();
  for (size_t v = 0; v < count; ++v) {
    const uint16_t* j = &in.joints[v * 4];
    const float* w = &in.weights[v * 4];
    const float* s0 = S + 16 * j[0];  // joints validated at load (validateInfluences)
    const float* s1 = S + 16 * j[1];
    const float* s2 = S + 16 * j[2];
    const float* s3 = S + 16 * j[3];
    __m256 w0 = _mm256_set1_ps(w[0]), w1 = _mm256_set1_ps(w[1]), w2 = _mm256_set1_ps(w[2]), w3 = _mm256_set1_ps(w[3]);
    __m256 c01 = _mm256_mul_ps(w0, _mm256_loadu_ps(s0));
    __m256 c23 = _mm256_mul_ps(w0, _mm256_loadu_ps(s0 + 8));
    c01 = _mm256_fmadd_ps(w1, _mm256_loadu_ps(s1), c01);
    c23 = _mm256_fmadd_ps(w1, _mm256_loadu_ps(s1 + 8), c23);
    c01 = _mm256_fmadd_ps(w2, _mm256_loadu_ps(s2), c01);
    c23 = _mm256_fmadd_ps(w2, _mm256_loadu_ps(s2 + 8), c23);
    c01 = _mm256_fmadd_ps(w3, _mm256_loadu_ps(s3), c01);
    c23 = _mm256_fmadd_ps(w3, _mm256_loadu_ps(s3 + 8), c23);
    const __m128 c0 = _mm256_castps256_ps128(c01), c1 = _mm256_extractf128_ps(c01, 1);
    const __m128 c2 = _mm256_castps256_ps128(c23), c3 = _mm256_extractf128_ps(c23, 1);
    const glm::vec3 p = in.positions[v];
    const __m128 r = _mm_fmadd_ps(c0, _mm_set1_ps(p.x), _mm_fmadd_ps(c1, _mm_set1_ps(p.y), _mm_fmadd_ps(c2, _mm_set1_ps(p.z), c3)));
    alignas(16) float result[4];
    _mm_store_ps(result, r);
    out.positions[v] = glm::vec3(result[0], result[1], result[2]);
    if (normals) {
      const glm::vec3 n = in.normals[v];
      if (!inverseTranspose) {
        const __m128 t = _mm_fmadd_ps(c0, _mm_set1_ps(n.x), _mm_fmadd_ps(c1, _mm_set1_ps(n.y), _mm_mul_ps(c2, _mm_set1_ps(n.z))));
        _mm_store_ps(result, t);
        const glm::vec3 tn(result[0], result[1], result[2]);
        const float len = std::sqrt(tn.x * tn.x + tn.y * tn.y + tn.z * tn.z);
        out.normals[v] = len > 0.0f ? tn / len : tn;
      } else {
        alignas(16) float m0[4], m1[4], m2[4];
        _mm_store_ps(m0, c0);
        _mm_store_ps(m1, c1);
        _mm_store_ps(m2, c2);
        const glm::mat3 blended(m0[0], m0[1], m0[2], m1[0], m1[1], m1[2], m2[0], m2[1], m2[2]);
        out.normals[v] = transformNormal(blended, n, true);
      }
    }
  }
}

bool cpuHasAvx2Fma() {
  static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
  return has;
}
#endif

// Any influence count, scalar.
void skinAny(const SkinningInput& in, const float* S, size_t bones, bool inverseTranspose, const SkinningOutput& out) {
  const bool normals = !in.normals.empty();
  const uint32_t n = in.influences;
  for (size_t v = 0; v < in.positions.size(); ++v) {
    float m[12] = {};  // top three rows, column by column
    for (uint32_t i = 0; i < n; ++i) {
      const size_t k = v * n + i;
      const float w = in.weights[k];
      const float* s = S + 16 * (in.joints[k] < bones ? in.joints[k] : 0);  // validated at load
      for (int c = 0; c < 4; ++c) {
        m[3 * c + 0] += w * s[4 * c + 0];
        m[3 * c + 1] += w * s[4 * c + 1];
        m[3 * c + 2] += w * s[4 * c + 2];
      }
    }
    const glm::vec3 p = in.positions[v];
    out.positions[v] = glm::vec3(m[0] * p.x + m[3] * p.y + m[6] * p.z + m[9], m[1] * p.x + m[4] * p.y + m[7] * p.z + m[10],
                                 m[2] * p.x + m[5] * p.y + m[8] * p.z + m[11]);
    if (normals) {
      const glm::mat3 blended(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
      out.normals[v] = transformNormal(blended, in.normals[v], inverseTranspose);
    }
  }
}

}  // namespace

Result<void> skinFast(const SkinningInput& in, std::span<const glm::mat4> palette, bool paletteHasScale,
                      const SkinningOutput& out) {
  if (auto ok = validateSizes(in, palette.size(), out); !ok) return ok;
  if (in.positions.empty()) return {};
  const float* S = &palette[0][0][0];  // 16 floats per matrix, column-major
#if defined(SKINVIEW_HAVE_AVX2_PATH)
  if (in.influences == 4 && cpuHasAvx2Fma()) {
    skinFourAvx2(in, S, paletteHasScale, out);
    return {};
  }
#endif
#if defined(__SSE2__)
  if (in.influences == 4) {
    skinFour(in, S, palette.size(), paletteHasScale, out);
    return {};
  }
#endif
  skinAny(in, S, palette.size(), paletteHasScale, out);
  return {};
}

}  // namespace skinview::skin
