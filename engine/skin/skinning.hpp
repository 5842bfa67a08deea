#pragma once
// CPU skinning: v = sum_i w[i] * S[b[i]] * p, for positions and normals.
//
// Two implementations of one contract:
// - skinReference: double precision, any influence count, written like the
//   equation; the yardstick for everything else, the GPU included.
// - skinFast: single precision, blends the matrices per vertex and transforms
//   once. Positions within 1e-5 of the model size of skinReference, normals
//   within 1e-5 (under scale, where the blended 3x3 is nearly singular, to
//   about 1e-7 times its condition number: float can do no better through an
//   inverse). SIMD kernels (AVX-512, AVX2+FMA, SSE2; skinning_kernels.hpp)
//   chosen at run time for the CPU, unrolled for 1 to 4 influences; scalar elsewhere.
// Weights are used as given (normalising them is a loader policy).
//
// Normals: transformed by the blended matrix's upper 3x3 and renormalised when
// the palette has no scale (`paletteHasScale` false: rotation only), and by the
// inverse transpose of the blended 3x3 when it has. Both renormalise.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/util/result.hpp"
#include "engine/util/worker_pool.hpp"

namespace skinview::skin {

// The vertex data of a skinning job. Joint indices and weights are
// `influences` per vertex, vertex after vertex.
struct SkinningInput {
  uint32_t influences = 4;
  std::span<const uint16_t> joints;
  std::span<const float> weights;
  std::span<const glm::vec3> positions;
  std::span<const glm::vec3> normals;  // empty: no normals
};

// Where skinned vectors go: `count` x, y, z float triples, the first at
// `first`, each `strideBytes` after the one before. Packed (a glm::vec3 array,
// stride 12) or one field of interleaved vertices (&vertices[0].position,
// stride sizeof(Vertex)): the mapped vertex buffer itself, with no copy in
// between, as ozz-animation's SkinningJob writes. The stride is a multiple of
// 4 and at least 12; the memory belongs to the caller.
struct StridedVec3 {
  float* first = nullptr;
  size_t count = 0;
  size_t strideBytes = sizeof(glm::vec3);

  StridedVec3() = default;
  StridedVec3(float* first_, size_t count_, size_t strideBytes_) : first(first_), count(count_), strideBytes(strideBytes_) {}
  // A packed array.
  StridedVec3(std::span<glm::vec3> packed)  // NOLINT: implicit by design
      : first(packed.empty() ? nullptr : &packed[0].x), count(packed.size()) {}
  StridedVec3(std::vector<glm::vec3>& packed) : StridedVec3(std::span<glm::vec3>(packed)) {}  // NOLINT

  size_t size() const { return count; }
  bool empty() const { return count == 0; }
  bool packed() const { return strideBytes == sizeof(glm::vec3); }
  float* at(size_t i) const {
    return reinterpret_cast<float*>(reinterpret_cast<unsigned char*>(first) + i * strideBytes);
  }
  void set(size_t i, const glm::vec3& v) const {
    float* d = at(i);
    d[0] = v.x;
    d[1] = v.y;
    d[2] = v.z;
  }
};

struct SkinningOutput {
  StridedVec3 positions;
  StridedVec3 normals;  // must be sized like the input normals
};

// Checks the data once (at load): every joint < paletteSize; every weight finite
// and >= 0; sizes consistent. The message names the vertex and the slot.
Result<void> validateInfluences(const SkinningInput& input, uint32_t paletteSize);

// Checks that the spans fit together (cheap; every run checks it).
Result<void> validateSizes(const SkinningInput& input, size_t paletteSize, const SkinningOutput& output);

// True when any matrix's upper 3x3 is not a rotation (a column length differs
// from 1 by more than 1e-4, or two columns are not orthogonal within 1e-4):
// then normals need the inverse transpose.
bool paletteHasScale(std::span<const glm::mat4> palette);

Result<void> skinReference(const SkinningInput& input, std::span<const glm::mat4> palette, bool paletteHasScale,
                           const SkinningOutput& output);

// Normals as a vs_1_1 matrix-palette shader blends them: n' = sum_i w[i] *
// mat3(S[b[i]]) * n, in double precision, neither inverse-transposed nor
// renormalised (a shader renormalises if it wants to, and the check of
// `skinview compare` feeds it n' so that it does the same either way).
// `normals` is sized like input.normals; the message names the vertex.
Result<void> blendNormalsReference(const SkinningInput& input, std::span<const glm::mat4> palette,
                                   std::span<glm::vec3> normals);

// Joints must be < palette.size(), as validateInfluences checks at load:
// skinFast reads the matrices without checking them again. The outputs may be
// the inputs (skinning in place).
Result<void> skinFast(const SkinningInput& input, std::span<const glm::mat4> palette, bool paletteHasScale,
                      const SkinningOutput& output);

// skinFast on the threads of `pool`: a mesh of at least 2 * kParallelGrain
// vertices is split into parts, each skinned on one thread, which gives the
// one-thread result bit for bit (no vertex depends on another). Smaller
// meshes, or a pool of one thread, run on the caller.
inline constexpr size_t kParallelGrain = 16384;
// Whether skinFastParallel splits a mesh of `vertices` over `pool`.
bool skinsInParts(size_t vertices, const WorkerPool& pool);
Result<void> skinFastParallel(const SkinningInput& input, std::span<const glm::mat4> palette, bool paletteHasScale,
                              const SkinningOutput& output, WorkerPool& pool);

}  // namespace skinview::skin
