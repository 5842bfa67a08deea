#include "app/shader_source.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>

#include <fmt/core.h>

#include "engine/vsskin/batching.hpp"
#include "engine/vsskin/builtin_shaders.hpp"

namespace skinview::app {

void addShaderArguments(CLI::App& cmd, ShaderArguments& args) {
  cmd.add_option("--shader", args.shader,
                 "vs_1_1 skinning shader to skin with (text, bytecode or a C DWORD array), or builtin:NAME for one "
                 "of ours (builtin:skin4_dx8.vsh); default: ours for the model's influence count");
  cmd.add_option_function<std::string>(
         "--shader-format",
         [&args](const std::string& name) {
           const std::optional<vs11::ShaderFormat> f = vs11::parseShaderFormat(name);
           if (!f) throw CLI::ValidationError("--shader-format", "'" + name + "' is not text, bytecode, c-array or auto");
           args.format = *f;
         },
         "Form of the --shader file: text, bytecode, c-array or auto (default: told by its content)")
      ->type_name("FORM");
  cmd.add_option("--binding", args.binding,
                 "Interface file for --shader (docs/gpu-skinning.md); default: the shader's own annotations");
  cmd.add_option("--declaration", args.declaration,
                 "DirectX 8 vertex declaration for --shader (D3DVSD tokens, binary or a C DWORD array): the blend "
                 "indices' format and constants to preload");
  cmd.add_option("--constants", args.constants, "Size of the vs_1_1 constant file: 96 (DX8 era) up to 256")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
}

std::optional<VsSkinInfluences> limitForVsSkin(const scene::SkinnedRuntime& runtime) {
  if (runtime.influences <= vsskin::kMaxShaderInfluences) return std::nullopt;
  scene::LimitedInfluences limited = scene::limitInfluences(runtime, vsskin::kMaxShaderInfluences);
  if (limited.reducedVertices == 0) return std::nullopt;
  VsSkinInfluences out;
  out.note = fmt::format("{} vertices have more than {} influences (up to {}); the vs_1_1 path keeps the {} "
                         "largest of each, renormalised (the CPU path keeps them all)",
                         limited.reducedVertices, vsskin::kMaxShaderInfluences, limited.mostBefore,
                         vsskin::kMaxShaderInfluences);
  out.runtime = std::move(limited.runtime);
  return out;
}

Result<vsskin::SkinningShader> loadShaderArgument(const ShaderArguments& args, const scene::SkinnedRuntime& runtime) {
  std::string path = args.shader;
  if (path.empty()) {
    // Ours blend 1 to 4 bones, and 8 (two registers of each): a model with
    // five to seven gets the eight-bone one, its other weights 0.
    const uint32_t influences = std::max(1u, vsskin::maxInfluences(runtime));
    path = std::string(vsskin::kBuiltinPrefix) + "skin" + std::to_string(influences <= 4 ? influences : 8) + "_dx9.vsh";
  }
  std::optional<std::filesystem::path> sidecar;
  if (!args.binding.empty()) sidecar = args.binding;
  std::optional<std::filesystem::path> declaration;
  if (!args.declaration.empty()) declaration = args.declaration;
  Result<vsskin::SkinningShader> shader = vsskin::loadSkinningShader(path, sidecar, args.constants, args.format, declaration);
  if (!shader && shader.errorKind() == ErrorKind::MissingInput) {
    return makeError(shader.error() + "; give it one with --binding FILE (docs/gpu-skinning.md)");
  }
  return shader;
}

}  // namespace skinview::app
