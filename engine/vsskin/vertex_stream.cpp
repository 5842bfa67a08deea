#include "engine/vsskin/vertex_stream.hpp"

#include <algorithm>
#include <cstring>
#include <string>

namespace skinview::vsskin {
namespace {

uint32_t formatBytes(AttributeFormat f) {
  switch (f) {
    case AttributeFormat::Float1: return 4;
    case AttributeFormat::Float2: return 8;
    case AttributeFormat::Float3: return 12;
    case AttributeFormat::Float4: return 16;
    default: return 4;
  }
}

void putFloats(uint8_t* at, std::initializer_list<float> values) {
  std::memcpy(at, values.begin(), values.size() * sizeof(float));
}

}  // namespace

Result<VertexStream> buildVertexStream(const ShaderInterface& shader,
                                       const std::array<vs11::InputBinding, vs11::kInputRegisters>& bindings,
                                       const scene::SkinnedRuntime& runtime, const BatchedMesh& mesh) {
  VertexStream s;
  auto add = [&](const char* what, AttributeRole role, uint32_t reg, AttributeFormat format) -> Result<void> {
    const vs11::InputBinding& b = bindings[reg];
    if (!b.used) return makeError(std::string("the interface's ") + what + " input v" + std::to_string(reg) + " is not read by the shader");
    if (!b.location) return makeError(std::string("the shader's ") + what + " input v" + std::to_string(reg) + " has no attribute location");
    for (const StreamAttribute& a : s.attributes) {
      if (a.reg == reg) return makeError(std::string(what) + " and " + a.what + " both name v" + std::to_string(reg));
    }
    s.attributes.push_back({what, role, reg, *b.location, format, s.stride});
    s.stride += formatBytes(format);
    return {};
  };
  // influences - 1 weights: up to four in the first register, the rest in
  // the second; bones 0-3 in the first index register, 4-7 in the second.
  const uint32_t weightCount = mesh.influences - 1;
  const uint32_t weights1 = std::min(weightCount, 4u), weights2 = weightCount - weights1;
  const auto floats = [](uint32_t n) {
    return n == 1 ? AttributeFormat::Float1 : n == 2 ? AttributeFormat::Float2 : n == 3 ? AttributeFormat::Float3 : AttributeFormat::Float4;
  };
  if (auto ok = add("position", AttributeRole::Position, shader.positionInput, AttributeFormat::Float3); !ok) return ok.failure();
  if (weights1 > 0) {
    if (!shader.weightsInput) return makeError("the shader blends several bones but names no weights input");
    if (auto ok = add("weights", AttributeRole::Weights, *shader.weightsInput, floats(weights1)); !ok) return ok.failure();
  }
  if (weights2 > 0) {
    if (!shader.weightsInput2) return makeError("the shader blends more than five bones but names no weights2 input");
    if (auto ok = add("weights2", AttributeRole::Weights2, *shader.weightsInput2, floats(weights2)); !ok) return ok.failure();
  }
  const AttributeFormat indexFormat = shader.indexFormat == IndexFormat::D3DColor ? AttributeFormat::Bgra8Unorm
                                      : shader.indexFormat == IndexFormat::UByte4 ? AttributeFormat::Rgba8UScaled
                                                                                  : AttributeFormat::Float4;
  if (auto ok = add("indices", AttributeRole::Indices, shader.indicesInput, indexFormat); !ok) return ok.failure();
  if (mesh.influences > 4) {
    if (!shader.indicesInput2) return makeError("the shader blends more than four bones but names no indices2 input");
    if (auto ok = add("indices2", AttributeRole::Indices2, *shader.indicesInput2, indexFormat); !ok) return ok.failure();
  }
  if (shader.normalInput) {
    if (auto ok = add("normal", AttributeRole::Normal, *shader.normalInput, AttributeFormat::Float3); !ok) return ok.failure();
  }
  if (shader.texcoordInput) {
    if (auto ok = add("texcoord", AttributeRole::Texcoord, *shader.texcoordInput, AttributeFormat::Float2); !ok) return ok.failure();
  }

  s.vertexCount = static_cast<uint32_t>(mesh.vertexCount());
  s.bytes.assign(size_t{s.vertexCount} * s.stride, 0);
  const uint32_t n = mesh.influences;
  for (uint32_t v = 0; v < s.vertexCount; ++v) {
    const uint32_t src = mesh.sourceVertex[v];
    uint8_t* base = s.bytes.data() + size_t{v} * s.stride;
    for (const StreamAttribute& a : s.attributes) {
      uint8_t* at = base + a.offset;
      switch (a.role) {
        case AttributeRole::Position: {
          const glm::vec3& p = runtime.positions[src];
          putFloats(at, {p.x, p.y, p.z});
          break;
        }
        case AttributeRole::Normal: {
          const glm::vec3 nrm = src < runtime.normals.size() ? runtime.normals[src] : glm::vec3(0, 1, 0);
          putFloats(at, {nrm.x, nrm.y, nrm.z});
          break;
        }
        case AttributeRole::Texcoord: {
          const glm::vec2 t = src < runtime.texcoords.size() ? runtime.texcoords[src] : glm::vec2(0.0f);
          putFloats(at, {t.x, t.y});
          break;
        }
        case AttributeRole::Weights:
          std::memcpy(at, &mesh.weights[size_t{v} * n], weights1 * sizeof(float));
          break;
        case AttributeRole::Weights2:
          std::memcpy(at, &mesh.weights[size_t{v} * n + 4], weights2 * sizeof(float));
          break;
        case AttributeRole::Indices:
        case AttributeRole::Indices2: {  // bone k of the register in byte k (D3DCOLOR and UBYTE4 alike, see the header)
          const uint32_t first = a.role == AttributeRole::Indices ? 0 : 4;
          const uint32_t count = std::min(n - std::min(n, first), 4u);
          const uint8_t* joints = &mesh.localJoints[size_t{v} * n + first];
          if (a.format == AttributeFormat::Float4) {
            const float scale = shader.indicesPremultiplied ? static_cast<float>(shader.registersPerBone) : 1.0f;
            float f[4] = {0, 0, 0, 0};
            for (uint32_t k = 0; k < count; ++k) f[k] = static_cast<float>(joints[k]) * scale;
            std::memcpy(at, f, sizeof(f));
          } else {
            for (uint32_t k = 0; k < count; ++k) at[k] = joints[k];
          }
          break;
        }
      }
    }
  }
  return s;
}

Result<void> writeBindVertices(VertexStream& stream, const BatchedMesh& mesh, std::span<const glm::vec3> positions,
                               std::span<const glm::vec3> normals) {
  if (mesh.sourceVertex.size() != stream.vertexCount || stream.bytes.size() != size_t{stream.vertexCount} * stream.stride) {
    return makeError("the vertex stream was not built for these batches");
  }
  for (uint32_t v = 0; v < stream.vertexCount; ++v) {
    const uint32_t src = mesh.sourceVertex[v];
    uint8_t* base = stream.bytes.data() + size_t{v} * stream.stride;
    for (const StreamAttribute& a : stream.attributes) {
      if (a.role == AttributeRole::Position) {
        if (src >= positions.size()) return makeError("a batched vertex names a position past the bind pose's");
        putFloats(base + a.offset, {positions[src].x, positions[src].y, positions[src].z});
      } else if (a.role == AttributeRole::Normal && src < normals.size()) {
        putFloats(base + a.offset, {normals[src].x, normals[src].y, normals[src].z});
      }
    }
  }
  return {};
}

std::vector<vs11::Vec4> interpreterInputs(const VertexStream& stream, uint32_t first, uint32_t count) {
  std::vector<vs11::Vec4> out(size_t{count} * vs11::kInputRegisters, vs11::Vec4{0.0f, 0.0f, 0.0f, 1.0f});
  for (uint32_t i = 0; i < count; ++i) {
    const uint8_t* base = stream.bytes.data() + size_t{first + i} * stream.stride;
    for (const StreamAttribute& a : stream.attributes) {
      const uint8_t* at = base + a.offset;
      float c[4] = {0.0f, 0.0f, 0.0f, 1.0f};
      switch (a.format) {
        case AttributeFormat::Bgra8Unorm:  // memory B, G, R, A -> (R, G, B, A) / 255
          c[0] = at[2] / 255.0f;
          c[1] = at[1] / 255.0f;
          c[2] = at[0] / 255.0f;
          c[3] = at[3] / 255.0f;
          break;
        case AttributeFormat::Rgba8UScaled:
          for (int k = 0; k < 4; ++k) c[k] = static_cast<float>(at[k]);
          break;
        default: std::memcpy(c, at, formatBytes(a.format)); break;
      }
      out[size_t{i} * vs11::kInputRegisters + a.reg] = vs11::Vec4{c[0], c[1], c[2], c[3]};
    }
  }
  return out;
}

}  // namespace skinview::vsskin
