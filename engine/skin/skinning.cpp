#include "engine/skin/skinning.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>
#include <vector>

#include "engine/skin/skinning_kernels.hpp"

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
  for (const StridedVec3* o : {&out.positions, &out.normals}) {
    if (!o->empty() && (o->strideBytes < sizeof(glm::vec3) || o->strideBytes % sizeof(float) != 0)) {
      return makeError("skinning: an output stride of " + sizeText(o->strideBytes) +
                       " bytes (it must be a multiple of 4, at least 12)");
    }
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
    // Even a zero weight must name a matrix: the fast path reads it.
    if (in.joints[i] >= boneCount) {
      return makeError(where + ": joint index " + std::to_string(in.joints[i]) + " is out of range (the palette has " +
                       std::to_string(boneCount) + " matrices)");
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
    out.positions.set(v, glm::vec3(sum));
    if (!in.normals.empty()) {
      out.normals.set(v, glm::vec3(transformNormal(blended, glm::dvec3(in.normals[v]), paletteHasScale)));
    }
  }
  return {};
}

Result<void> blendNormalsReference(const SkinningInput& in, std::span<const glm::mat4> palette,
                                   std::span<glm::vec3> normals) {
  if (normals.size() != in.normals.size()) {
    return makeError("skinning: " + std::to_string(normals.size()) + " output normals for " +
                     std::to_string(in.normals.size()) + " input normals");
  }
  if (in.joints.size() < in.normals.size() * in.influences || in.weights.size() < in.normals.size() * in.influences) {
    return makeError("skinning: fewer joints or weights than normals need");
  }
  for (size_t v = 0; v < in.normals.size(); ++v) {
    const glm::dvec3 n(in.normals[v]);
    glm::dvec3 sum(0.0);
    for (uint32_t i = 0; i < in.influences; ++i) {
      const size_t k = v * in.influences + i;
      const uint16_t b = in.joints[k];
      if (b >= palette.size()) return makeError("skinning: vertex " + std::to_string(v) + " names bone " + std::to_string(b) + " outside the palette");
      sum += static_cast<double>(in.weights[k]) * (glm::dmat3(glm::dmat4(palette[b])) * n);
    }
    normals[v] = glm::vec3(sum);
  }
  return {};
}

namespace detail {

// Any influence count, scalar: the fallback without SSE2, and the yardstick
// the SIMD kernels are tested against besides the reference.
void skinScalar(const Job& job) {
  const uint32_t n = job.influences;
  const float* S = job.palette;
  for (size_t v = 0; v < job.count; ++v) {
    float m[12] = {};  // top three rows, column by column
    for (uint32_t i = 0; i < n; ++i) {
      const size_t k = v * n + i;
      const float w = job.weights[k];
      const float* s = S + 16 * (job.joints[k] < job.bones ? job.joints[k] : 0);  // validated at load
      for (int c = 0; c < 4; ++c) {
        m[3 * c + 0] += w * s[4 * c + 0];
        m[3 * c + 1] += w * s[4 * c + 1];
        m[3 * c + 2] += w * s[4 * c + 2];
      }
    }
    const float* pIn = job.positions + 3 * v;
    const float p[3] = {pIn[0], pIn[1], pIn[2]};  // read before writing: the output may be the input
    float* o = job.outPositions + job.outPositionStride * v;
    o[0] = m[0] * p[0] + m[3] * p[1] + m[6] * p[2] + m[9];
    o[1] = m[1] * p[0] + m[4] * p[1] + m[7] * p[2] + m[10];
    o[2] = m[2] * p[0] + m[5] * p[1] + m[8] * p[2] + m[11];
    if (job.normals != nullptr) {
      const glm::mat3 blended(m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8]);
      const float* nIn = job.normals + 3 * v;
      const glm::vec3 t = transformNormal(blended, glm::vec3(nIn[0], nIn[1], nIn[2]), job.inverseTranspose);
      float* nOut = job.outNormals + job.outNormalStride * v;
      nOut[0] = t.x;
      nOut[1] = t.y;
      nOut[2] = t.z;
    }
  }
}

const char* kernelName(Kernel kernel) {
  switch (kernel) {
    case Kernel::Scalar: return "scalar";
    case Kernel::Sse2: return "sse2";
    case Kernel::Avx2: return "avx2";
    case Kernel::Avx512: return "avx512";
  }
  return "?";
}

bool kernelSupported(Kernel kernel) {
  switch (kernel) {
    case Kernel::Scalar: return true;
#if defined(SKINVIEW_SKIN_X86)
    case Kernel::Sse2: return true;
    case Kernel::Avx2: {
      static const bool has = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
      return has;
    }
    case Kernel::Avx512: {
      static const bool has = __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512vl") &&
                              __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
      return has;
    }
#else
    case Kernel::Sse2:
    case Kernel::Avx2:
    case Kernel::Avx512: return false;
#endif
  }
  return false;
}

Kernel bestKernel() {
  static const Kernel best = [] {
    for (Kernel k : {Kernel::Avx512, Kernel::Avx2, Kernel::Sse2}) {
      if (kernelSupported(k)) return k;
    }
    return Kernel::Scalar;
  }();
  return best;
}

namespace {

// The palette as the SIMD kernels like it: each matrix in one cache line. A
// std::vector<glm::mat4> is only 16-byte aligned, and then a quarter to all of
// the matrix loads straddle two lines, which cost 15-25% of the throughput of
// the AVX2 kernel and 30-40% of the AVX-512 one (1 M vertices, 100 bones).
// Copied when misaligned and the mesh is large enough for the copy to pay, or
// when not `required`-aligned.
struct alignas(64) CacheLineMatrix {
  float m[16];
};

const float* alignedPalette(std::span<const glm::mat4> palette, size_t vertices, uintptr_t required,
                            std::vector<CacheLineMatrix>& copy) {
  const float* S = &palette[0][0][0];
  const uintptr_t address = reinterpret_cast<uintptr_t>(S);
  const bool pays = vertices >= 4 * palette.size();
  if (address % alignof(CacheLineMatrix) == 0 || (!pays && address % required == 0)) return S;
  copy.resize(palette.size());
  std::memcpy(copy.data(), S, palette.size() * sizeof(CacheLineMatrix));
  return copy[0].m;
}

}  // namespace

namespace {

// Runs `job` with `kernel`, its palette already aligned as the kernel wants.
void runKernel(Kernel kernel, const Job& job) {
  switch (kernel) {
    case Kernel::Scalar: skinScalar(job); break;
#if defined(SKINVIEW_SKIN_X86)
    case Kernel::Sse2: skinSse2(job); break;
    case Kernel::Avx2: skinAvx2(job); break;
    case Kernel::Avx512: skinAvx512(job); break;
#else
    default: break;
#endif
  }
}

// Parts of at least kParallelGrain vertices, each starting at a multiple of
// 16 (whole groups of the SIMD kernels).
RangeSplit splitSkinning(size_t vertices, size_t threads) { return splitRange(vertices, threads, kParallelGrain, 16); }

// Vertices first .. first + count of `job`, as a job of their own.
Job partOf(const Job& job, size_t first, size_t count) {
  Job part = job;
  part.count = count;
  part.joints += first * job.influences;
  part.weights += first * job.influences;
  part.positions += first * 3;
  if (part.normals != nullptr) part.normals += first * 3;
  part.outPositions += first * job.outPositionStride;
  if (part.outNormals != nullptr) part.outNormals += first * job.outNormalStride;
  return part;
}

}  // namespace

Result<void> skinFastWith(Kernel kernel, const SkinningInput& in, std::span<const glm::mat4> palette,
                          bool paletteHasScale, const SkinningOutput& out, WorkerPool* pool) {
  if (auto ok = validateSizes(in, palette.size(), out); !ok) return ok;
  if (!kernelSupported(kernel)) {
    return makeError(std::string("skinning: this CPU cannot run the ") + kernelName(kernel) + " kernel");
  }
  if (in.positions.empty()) return {};
  static_assert(sizeof(glm::vec3) == 3 * sizeof(float) && sizeof(glm::mat4) == 16 * sizeof(float));
  static_assert(sizeof(CacheLineMatrix) == sizeof(glm::mat4));
  const bool normals = !in.normals.empty();
  Job job;
  job.count = in.positions.size();
  job.influences = in.influences;
  job.joints = in.joints.data();
  job.weights = in.weights.data();
  job.positions = &in.positions[0].x;
  job.normals = normals ? &in.normals[0].x : nullptr;
  job.bones = palette.size();
  job.inverseTranspose = paletteHasScale;
  job.outPositions = out.positions.first;
  job.outNormals = normals ? out.normals.first : nullptr;
  job.outPositionStride = out.positions.strideBytes / sizeof(float);
  job.outNormalStride = normals ? out.normals.strideBytes / sizeof(float) : 3;
  std::vector<CacheLineMatrix> copy;
  const uintptr_t alignment = kernel == Kernel::Sse2 ? 16 : 1;
  job.palette = kernel == Kernel::Scalar ? &palette[0][0][0] : alignedPalette(palette, job.count, alignment, copy);

  // Parts of at least kParallelGrain vertices, each starting at a multiple
  // of 16 (whole groups of the SIMD kernels); a vertex's result does not
  // depend on its part (skinning_kernels.hpp).
  const RangeSplit split = splitSkinning(job.count, pool != nullptr ? pool->size() : 1);
  if (split.parts < 2) {
    runKernel(kernel, job);
    return {};
  }
  pool->run(split.parts, [&](size_t i) { runKernel(kernel, partOf(job, split.first(i), split.size(i, job.count))); });
  return {};
}

}  // namespace detail

Result<void> skinFast(const SkinningInput& in, std::span<const glm::mat4> palette, bool paletteHasScale,
                      const SkinningOutput& out) {
  return detail::skinFastWith(detail::bestKernel(), in, palette, paletteHasScale, out);
}

bool skinsInParts(size_t vertices, const WorkerPool& pool) {
  return detail::splitSkinning(vertices, pool.size()).parts > 1;
}

Result<void> skinFastParallel(const SkinningInput& in, std::span<const glm::mat4> palette, bool paletteHasScale,
                              const SkinningOutput& out, WorkerPool& pool) {
  return detail::skinFastWith(detail::bestKernel(), in, palette, paletteHasScale, out, &pool);
}

}  // namespace skinview::skin
