#pragma once
// The --shader, --binding and --constants options of the commands that drive
// a vs_1_1 skinning shader (info, render, compare), and the choice of one of
// our own shaders (shaders/skin) when none is named.
#include <cstdint>
#include <optional>
#include <string>

#include <CLI/CLI.hpp>

#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/vsskin/skinning_shader.hpp"

namespace skinview::app {

struct ShaderArguments {
  std::string shader;   // empty: ours for the model's influence count
  std::string binding;  // sidecar interface file; empty: the shader's annotations
  uint32_t constants = vsskin::kDefaultConstantCount;
  vs11::ShaderFormat format = vs11::ShaderFormat::Auto;  // --shader-format
  std::string declaration;  // --declaration: a DX8 D3DVSD token file
};

void addShaderArguments(CLI::App& cmd, ShaderArguments& args);

// What the vs_1_1 path skins. A shader blends at most eight bones
// (vsskin::kMaxShaderInfluences), so for a model with vertices of more
// influences that path alone gets each vertex's eight largest, renormalised
// (scene::limitInfluences), and the note says so; the CPU path keeps every
// influence. Empty when no vertex has more than eight.
struct VsSkinInfluences {
  scene::SkinnedRuntime runtime;  // the limited runtime
  std::string note;               // "N vertices have more than 8 influences ..."
};
std::optional<VsSkinInfluences> limitForVsSkin(const scene::SkinnedRuntime& runtime);

// Loads the named shader, or our DX9 shader for `runtime`'s influence count
// (built in: vsskin/builtin_shaders.hpp). `runtime` is the one the vs_1_1
// path skins (limitForVsSkin's, when there is one).
Result<vsskin::SkinningShader> loadShaderArgument(const ShaderArguments& args, const scene::SkinnedRuntime& runtime);

}  // namespace skinview::app
