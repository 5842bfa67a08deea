#pragma once
// A vs_1_1 skinning shader ready to drive: its interface, the compiled
// program (for the interpreter and the GLSL/SPIR-V translation) and a mesh
// prepared for it (batches and the vertex stream). Also the CPU run of the
// shader through the vs11 interpreter, the reference the GPU path is checked
// against besides the C++ skinner.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/vsskin/batching.hpp"
#include "engine/vsskin/constant_file.hpp"
#include "engine/vsskin/shader_interface.hpp"
#include "engine/vsskin/vertex_stream.hpp"
#include "vs11/interpreter.hpp"
#include "vs11/program.hpp"
#include "vs11/shader_input.hpp"

namespace skinview::vsskin {

inline constexpr uint32_t kDefaultConstantCount = 96;  // vs_1_1's minimum, the DX8-era budget

struct SkinningShader {
  std::filesystem::path path;
  std::string source;
  ShaderInterface interface;
  vs11::Program program;
  uint32_t constantCount = kDefaultConstantCount;
  std::array<vs11::InputBinding, vs11::kInputRegisters> bindings;

  uint32_t bonesPerBatch() const { return interface.bonesPerBatch(constantCount); }
};

// Reads, compiles (vs11, with `constantCount` registers) and describes the
// shader at `path`: text, bytecode or a C DWORD array (`format`, told by the
// content when Auto; vs11/shader_input.hpp). The interface comes from
// `sidecar` or the shader's annotations (for bytecode, those `skinview
// shader assemble` carried in its comment). A DirectX 8 `declaration` file
// (D3DVSD tokens, vs11/vs_declaration.hpp) gives the blend indices' format
// and constants to preload, and makes the stream DX8 (no dcl). Diagnostics
// name the file and the line, or the DWORD offset.
Result<SkinningShader> loadSkinningShader(const std::filesystem::path& path,
                                          const std::optional<std::filesystem::path>& sidecar = std::nullopt,
                                          uint32_t constantCount = kDefaultConstantCount,
                                          vs11::ShaderFormat format = vs11::ShaderFormat::Auto,
                                          const std::optional<std::filesystem::path>& declaration = std::nullopt);

struct PreparedMesh {
  BatchedMesh batched;
  VertexStream stream;
};

Result<PreparedMesh> prepareMesh(const SkinningShader& shader, const scene::SkinnedRuntime& runtime);

// The constant file of batch `batch`: scene constants, then the batch's bones.
void fillBatchConstants(const SkinningShader& shader, const PreparedMesh& mesh, size_t batch,
                        std::span<const glm::mat4> palette, const SceneConstants& scene, std::span<glm::vec4> registers);

// Runs the shader on the CPU for every batched vertex, batch by batch.
std::vector<vs11::VertexOutputs> runShaderOnCpu(const SkinningShader& shader, const PreparedMesh& mesh,
                                                std::span<const glm::mat4> palette, const SceneConstants& scene);

}  // namespace skinview::vsskin
