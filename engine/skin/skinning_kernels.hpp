#pragma once
// Internal to engine/skin (and its tests and benchmarks): the loops behind
// skinFast, one per instruction set, and a way to choose one.
//
// Every kernel computes the contract of skinning.hpp for any influence count,
// in single precision, blending the influence matrices per vertex and
// transforming once. They differ in rounding only (fused multiply-adds,
// summation order, cofactors instead of an inverse for normals under scale).
// The SIMD kernels work on groups of four vertices (the last group padded), so
// a vertex's result never depends on its place in the mesh.
#include <cstddef>
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "engine/skin/skinning.hpp"
#include "engine/util/result.hpp"

#if (defined(__x86_64__) || defined(__i386__)) && defined(__SSE2__) && defined(__GNUC__)
// Kernels for SSE2, AVX2+FMA and AVX-512 are compiled in (in their own
// translation units, each under its own target pragma) and chosen at run time.
#define SKINVIEW_SKIN_X86 1
#endif

namespace skinview::skin::detail {

// A skinning job as raw arrays, checked by the caller: sizes consistent
// (validateSizes), every joint < bones (validateInfluences; kernels read the
// matrices unchecked), count > 0, bones > 0.
struct Job {
  size_t count = 0;  // vertices
  uint32_t influences = 0;
  const uint16_t* joints = nullptr;  // influences per vertex
  const float* weights = nullptr;    // influences per vertex
  const float* positions = nullptr;  // x, y, z per vertex
  const float* normals = nullptr;    // x, y, z per vertex; null: no normals
  // 16 floats per matrix, column-major. skinSse2 needs 16-byte alignment, the
  // others read any; all are fastest with 64 (a matrix is then one cache line).
  const float* palette = nullptr;
  size_t bones = 0;
  bool inverseTranspose = false;  // normals by the inverse transpose (palette has scale)
  float* outPositions = nullptr;
  float* outNormals = nullptr;  // null exactly when normals is null
  // Floats from one output vector to the next: 3 when packed, more for a
  // field of interleaved vertices (skinning.hpp's StridedVec3).
  size_t outPositionStride = 3;
  size_t outNormalStride = 3;
};

void skinScalar(const Job& job);
#if defined(SKINVIEW_SKIN_X86)
void skinSse2(const Job& job);
void skinAvx2(const Job& job);    // needs AVX2 and FMA
void skinAvx512(const Job& job);  // needs AVX-512 F and VL (and AVX2, FMA)
#endif

enum class Kernel { Scalar, Sse2, Avx2, Avx512 };

const char* kernelName(Kernel kernel);

// Compiled in and supported by this CPU (and its operating system).
bool kernelSupported(Kernel kernel);

// The kernel skinFast uses: the widest supported one.
Kernel bestKernel();

// skinFast with a chosen kernel (an unsupported one is an error, not a crash).
Result<void> skinFastWith(Kernel kernel, const SkinningInput& input, std::span<const glm::mat4> palette,
                          bool paletteHasScale, const SkinningOutput& output, WorkerPool* pool = nullptr);

}  // namespace skinview::skin::detail
