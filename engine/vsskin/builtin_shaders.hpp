#pragma once
// Our vs_1_1 skinning shaders (shaders/skin/*.vsh), compiled into the engine
// as text by the build (shaders/embed_text.cmake): an installed, copied or
// packaged skinview needs no shader files on disk. A shader path
// "builtin:NAME" names one (loadSkinningShader).
#include <optional>
#include <span>
#include <string_view>

namespace skinview::vsskin {

inline constexpr std::string_view kBuiltinPrefix = "builtin:";

struct BuiltinShader {
  std::string_view name;    // "skin4_dx9.vsh"
  std::string_view source;  // the file's text
};

// Every embedded shader, by file name order.
std::span<const BuiltinShader> builtinShaders();

// The text of "skin4_dx9.vsh" (with or without the "builtin:" prefix); nullopt
// for a name that is not embedded.
std::optional<std::string_view> builtinShader(std::string_view name);

}  // namespace skinview::vsskin
