#pragma once
// Shared by the `skinview shader` sources (shader_command.cpp, shader_run.cpp).
#include <CLI/CLI.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "app/commands.hpp"
#include "vs11/assemble.hpp"
#include "vs11/input_mapping.hpp"

namespace skinview::app {

struct ShaderArgs {
  std::string file;
  std::vector<std::string> defines;   // -D
  std::vector<std::string> includes;  // -I
  std::string decl;                   // --decl
  uint32_t constantCount = vs11::kDefaultConstants;
  std::string out;                    // -o (glsl, spirv)
  std::string backend = "cpu";        // run --backend
  std::vector<std::string> consts;    // run --const
  std::vector<std::string> inputs;    // run --input
  std::string cases;                  // run --cases
};

struct CompiledShader {
  vs11::CompileResult result;
  std::array<vs11::InputBinding, vs11::kInputRegisters> bindings;
};

vs11::CompileOptions compileOptions(const ShaderArgs& a);

// Parses --decl into `overrides`; prints the message and returns kExitUsage when malformed.
int parseDecl(const ShaderArgs& a, const char* command, std::vector<vs11::InputOverride>& overrides);

// Reads and compiles the file, binds inputs with `overrides` (from parseDecl); prints the
// diagnostics (warnings too) on stderr. nullopt: the reason was printed (exit kExitFailure).
std::optional<CompiledShader> compileShader(const ShaderArgs& a, const char* command,
                                            const std::vector<vs11::InputOverride>& overrides);

void addRunOptions(CLI::App* run, ShaderArgs& a);
int runShader(const ShaderArgs& a, const GlobalOptions& global);

}  // namespace skinview::app
