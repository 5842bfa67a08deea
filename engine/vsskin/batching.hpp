#pragma once
// Splitting a skinned mesh into draw batches whose bones fit the constant
// file, as D3DX's ConvertToIndexedBlendedMesh did: triangles are taken in
// order and added to the current batch while the union of their bones fits;
// a vertex used by several batches is duplicated, with batch-local bone
// indices. Batches never cross submeshes (one material per draw).
#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/vsskin/shader_interface.hpp"

namespace skinview::vsskin {

struct SkinBatch {
  std::vector<uint32_t> paletteEntries;  // batch-local bone k -> runtime palette entry
  uint32_t firstIndex = 0;               // into BatchedMesh::indices
  uint32_t indexCount = 0;
  // The batched vertices this batch owns, [firstVertex, firstVertex +
  // vertexCount): every one of them is used by its triangles and by no other
  // batch's (a capture draws them as points, engine/render/vs_skin_capture.hpp).
  uint32_t firstVertex = 0;
  uint32_t vertexCount = 0;
  std::optional<uint32_t> material;      // the submesh's material
};

struct BatchedMesh {
  // Per batched vertex: the runtime vertex it copies, its bones (batch-local
  // indices) and weights, `influences` slots each, largest weight first. A
  // vertex with fewer influences repeats its first bone with weight 0.
  uint32_t influences = 4;
  std::vector<uint32_t> sourceVertex;
  std::vector<uint8_t> localJoints;  // influences per vertex
  std::vector<float> weights;        // influences per vertex
  std::vector<uint32_t> indices;     // triangle list over the batched vertices
  std::vector<SkinBatch> batches;

  size_t vertexCount() const { return sourceVertex.size(); }
};

// The most influences (non-zero weights) any vertex of `runtime` has.
uint32_t maxInfluences(const scene::SkinnedRuntime& runtime);

// Builds the batches for a shader blending `influences` bones (1..8) with
// room for `bonesPerBatch` bones (>= 1). Fails, naming the vertex or the
// triangle, when a vertex has more influences than the shader blends or one
// triangle alone needs more bones than a batch holds.
Result<BatchedMesh> buildBatches(const scene::SkinnedRuntime& runtime, uint32_t influences, uint32_t bonesPerBatch);

}  // namespace skinview::vsskin
