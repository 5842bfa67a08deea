#pragma once
// The vertex buffer a vs_1_1 skinning shader reads: one interleaved stream
// with the attributes its interface names, in the formats a D3D vertex
// declaration would have given (FLOAT3 positions, FLOATn weights, D3DCOLOR or
// UBYTE4 indices, ...), at the attribute locations vs11 binds the shader's
// inputs to. Plain bytes, no Vulkan: the renderer maps AttributeFormat to a
// VkFormat, and the interpreter reads the same bytes (interpreterInputs), so
// the CPU check sees exactly what the GPU sees.
#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/vsskin/batching.hpp"
#include "engine/vsskin/shader_interface.hpp"
#include "vs11/input_mapping.hpp"
#include "vs11/vec4.hpp"

namespace skinview::vsskin {

enum class AttributeFormat {
  Float1,
  Float2,
  Float3,
  Float4,
  Bgra8Unorm,    // D3DCOLOR
  Rgba8UScaled,  // UBYTE4
};

// What an attribute carries; the fill loop switches on it.
// Weights2 and Indices2: the second registers of a shader blending more than
// four bones (ShaderInterface::weightsInput2, indicesInput2).
enum class AttributeRole { Position, Weights, Indices, Weights2, Indices2, Normal, Texcoord };

struct StreamAttribute {
  const char* what = "";  // "position", "weights", ... for messages
  AttributeRole role = AttributeRole::Position;
  uint32_t reg = 0;       // the shader's v register
  uint32_t location = 0;  // the Vulkan attribute location vs11 binds it to
  AttributeFormat format = AttributeFormat::Float3;
  uint32_t offset = 0;    // bytes into the vertex
};

struct VertexStream {
  uint32_t stride = 0;
  uint32_t vertexCount = 0;
  std::vector<StreamAttribute> attributes;
  std::vector<uint8_t> bytes;  // vertexCount * stride
};

// Lays out and fills the stream for `mesh` (batched from `runtime`).
// `bindings` come from vs11::resolveInputBindings(program); every input the
// interface names must be one the program reads, with a location.
Result<VertexStream> buildVertexStream(const ShaderInterface& shader,
                                       const std::array<vs11::InputBinding, vs11::kInputRegisters>& bindings,
                                       const scene::SkinnedRuntime& runtime, const BatchedMesh& mesh);

// Rewrites the position and normal attributes of `stream` (built by
// buildVertexStream for `mesh`) from `positions` and `normals`, one per
// vertex of the runtime the mesh was batched from (normals may be empty when
// the stream has none): a morphed bind pose, frame after frame, without
// laying the stream out again. Fails on sizes that do not fit.
Result<void> writeBindVertices(VertexStream& stream, const BatchedMesh& mesh, std::span<const glm::vec3> positions,
                               std::span<const glm::vec3> normals);

// Input registers for the interpreter: 16 per vertex for vertices
// [first, first + count), decoded from the stream's bytes as Vulkan would
// (missing components (0, 0, 0, 1)).
std::vector<vs11::Vec4> interpreterInputs(const VertexStream& stream, uint32_t first, uint32_t count);

}  // namespace skinview::vsskin
