#include "engine/vsskin/skinning_shader.hpp"

#include <algorithm>
#include <cstdint>

#include "engine/util/text_file.hpp"
#include "engine/vsskin/builtin_shaders.hpp"
#include "vs11/assemble.hpp"
#include "vs11/shader_input.hpp"
#include "vs11/vs_declaration.hpp"

namespace skinview::vsskin {

std::optional<std::string_view> builtinShader(std::string_view name) {
  if (name.rfind(kBuiltinPrefix, 0) == 0) name.remove_prefix(kBuiltinPrefix.size());
  for (const BuiltinShader& b : builtinShaders()) {
    if (b.name == name) return b.source;
  }
  return std::nullopt;
}

namespace {

// What a DX8 declaration (D3DVSD tokens) adds to the interface: every input
// the interface names must be declared; the blend indices' format comes from
// their REG type; CONST tokens become literals (agreeing with any the
// interface already has).
Result<void> applyDeclaration(ShaderInterface& iface, const vs11::VertexDeclaration& decl, const std::string& where) {
  struct Role {
    const char* name;
    std::optional<uint32_t> reg;
  };
  const Role roles[] = {{"position", iface.positionInput},
                        {"weights", iface.weightsInput},
                        {"indices", iface.indicesInput},
                        {"normal", iface.normalInput},
                        {"texcoord", iface.texcoordInput}};
  for (const Role& r : roles) {
    if (!r.reg) continue;
    const vs11::DeclaredInput* in = decl.input(*r.reg);
    if (!in) return makeError(where + ": the shader's " + r.name + " input v" + std::to_string(*r.reg) + " is not declared");
    const bool isFloat = in->type <= vs11::VertexDataType::Float4;
    if (std::string(r.name) == "indices") {
      if (in->type == vs11::VertexDataType::D3dColor) {
        iface.indexFormat = IndexFormat::D3DColor;
      } else if (in->type == vs11::VertexDataType::UByte4) {
        iface.indexFormat = IndexFormat::UByte4;
      } else if (isFloat) {
        iface.indexFormat = IndexFormat::Float;
      } else {
        return makeError(where + ": the blend indices v" + std::to_string(*r.reg) + " are " +
                         std::string(vs11::vertexDataTypeName(in->type)) + "; skinview feeds D3DCOLOR, UBYTE4 or FLOATn");
      }
    } else if (!isFloat) {
      return makeError(where + ": the " + r.name + " input v" + std::to_string(*r.reg) + " is " +
                       std::string(vs11::vertexDataTypeName(in->type)) + "; skinview feeds it as FLOATn");
    }
  }
  for (const vs11::DeclaredConstant& c : decl.constants) {
    const glm::vec4 value(c.value[0], c.value[1], c.value[2], c.value[3]);
    auto same = std::find_if(iface.literals.begin(), iface.literals.end(), [&](const Literal& l) { return l.reg == c.reg; });
    if (same == iface.literals.end()) {
      iface.literals.push_back({c.reg, value});
    } else if (same->value != value) {
      return makeError(where + ": c" + std::to_string(c.reg) + " is loaded by the declaration with another value than the "
                       "interface's literal");
    }
  }
  return {};
}

}  // namespace

Result<SkinningShader> loadSkinningShader(const std::filesystem::path& path,
                                          const std::optional<std::filesystem::path>& sidecar, uint32_t constantCount,
                                          vs11::ShaderFormat format,
                                          const std::optional<std::filesystem::path>& declaration) {
  if (constantCount < 1 || constantCount > 256) {
    return makeError("a constant file of " + std::to_string(constantCount) + " registers: vs_1_1 constant files hold 1 to 256",
                     ErrorKind::InvalidArgument);
  }
  SkinningShader s;
  s.path = path;
  s.constantCount = constantCount;
  if (path.string().rfind(kBuiltinPrefix, 0) == 0) {
    const std::optional<std::string_view> text = builtinShader(path.string());
    if (!text) {
      std::string names;
      for (const BuiltinShader& b : builtinShaders()) names += (names.empty() ? "" : ", ") + std::string(b.name);
      return makeError(path.string() + ": no such built-in shader (there are " + names + ")");
    }
    s.source = std::string(*text);
  } else {
    Result<std::string> text = readFileBounded(path, kMaxShaderFileBytes, "shader files");
    if (!text) return text.failure();
    s.source = std::move(text).value();
  }
  vs11::CompileOptions options;
  options.fileName = path.string();
  options.constantCount = constantCount;
  // Text, bytecode or a C DWORD array; the annotations of bytecode ride in its
  // SKVW comment (vs11/bytecode.hpp).
  std::optional<vs11::VertexDeclaration> decl;
  if (declaration) {
    Result<std::string> bytes = readFileBounded(*declaration, kMaxShaderFileBytes, "declaration files");
    if (!bytes) return bytes.failure();
    vs11::DeclarationResult d = vs11::readDeclaration(*bytes, declaration->string(), constantCount);
    if (!d.ok()) return makeError(vs11::formatDiagnostics(d.diagnostics));
    decl = std::move(d.declaration);
  }
  // A DX8 declaration drives a DX8 stream: dcl tokens are refused.
  vs11::ShaderInput input = vs11::compileShaderInput(s.source, options, format, declaration.has_value());
  // Bytecode that does not decode has no annotations either: its own error first.
  if (!input.ok() && input.format != vs11::ShaderFormat::Text) return makeError(input.compiled.formatted());
  Result<ShaderInterface> iface =
      sidecar ? loadShaderInterface(path, sidecar) : parseShaderInterface(input.annotations, path.string(), false);
  if (!iface) return iface.failure();
  s.interface = std::move(iface).value();
  if (!input.ok()) return makeError(input.compiled.formatted());
  if (decl) {
    if (auto applied = applyDeclaration(s.interface, *decl, declaration->string()); !applied) return applied.failure();
  }
  s.program = std::move(input.compiled.program);
  s.bindings = vs11::resolveInputBindings(s.program);
  for (const Literal& l : s.interface.literals) {
    if (l.reg >= constantCount) {
      return makeError(path.string() + ": literal c" + std::to_string(l.reg) + " is outside the " +
                       std::to_string(constantCount) + "-register constant file");
    }
  }
  for (uint32_t reg : s.interface.reservedRegisters()) {
    if (reg >= constantCount) {
      return makeError(path.string() + ": c" + std::to_string(reg) + " is outside the " + std::to_string(constantCount) +
                       "-register constant file");
    }
  }
  if (s.bonesPerBatch() == 0) {
    return makeError(path.string() + ": no bone fits between the palette's c" + std::to_string(s.interface.paletteFirst) +
                     " and the end of the " + std::to_string(constantCount) + "-register constant file");
  }
  return s;
}

Result<PreparedMesh> prepareMesh(const SkinningShader& shader, const scene::SkinnedRuntime& runtime) {
  PreparedMesh m;
  Result<BatchedMesh> batched = buildBatches(runtime, shader.interface.influences, shader.bonesPerBatch());
  if (!batched) return makeError(shader.path.filename().string() + ": " + batched.error());
  m.batched = std::move(batched).value();
  Result<VertexStream> stream = buildVertexStream(shader.interface, shader.bindings, runtime, m.batched);
  if (!stream) return makeError(shader.path.string() + ": " + stream.error());
  m.stream = std::move(stream).value();
  return m;
}

void fillBatchConstants(const SkinningShader& shader, const PreparedMesh& mesh, size_t batch,
                        std::span<const glm::mat4> palette, const SceneConstants& scene, std::span<glm::vec4> registers) {
  writeSceneConstants(shader.interface, scene, registers);
  writeBatchPalette(shader.interface, palette, mesh.batched.batches[batch].paletteEntries, scene.view, registers);
}

std::vector<vs11::VertexOutputs> runShaderOnCpu(const SkinningShader& shader, const PreparedMesh& mesh,
                                                std::span<const glm::mat4> palette, const SceneConstants& scene) {
  std::vector<vs11::VertexOutputs> outputs(mesh.batched.vertexCount());
  std::vector<glm::vec4> registers(shader.constantCount, glm::vec4(0.0f));
  std::vector<vs11::Vec4> constants(shader.constantCount);
  for (size_t b = 0; b < mesh.batched.batches.size(); ++b) {
    fillBatchConstants(shader, mesh, b, palette, scene, registers);
    for (size_t r = 0; r < registers.size(); ++r) constants[r] = {registers[r].x, registers[r].y, registers[r].z, registers[r].w};
    // A batch's vertices are contiguous: the ones its indices name, made in order.
    const SkinBatch& batch = mesh.batched.batches[b];
    uint32_t lo = UINT32_MAX, hi = 0;
    for (uint32_t i = batch.firstIndex; i < batch.firstIndex + batch.indexCount; ++i) {
      lo = std::min(lo, mesh.batched.indices[i]);
      hi = std::max(hi, mesh.batched.indices[i]);
    }
    if (lo > hi) continue;
    const std::vector<vs11::Vec4> inputs = interpreterInputs(mesh.stream, lo, hi - lo + 1);
    vs11::runVertices(shader.program, inputs, constants, std::span(outputs).subspan(lo, hi - lo + 1));
  }
  return outputs;
}

}  // namespace skinview::vsskin
