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
#include "vs11/shader_input.hpp"
#include "vs11/vs_declaration.hpp"

namespace skinview::app {

struct ShaderArgs {
  std::string file;
  std::vector<std::string> defines;   // -D
  std::vector<std::string> includes;  // -I
  std::vector<vs11::InputOverride> overrides;  // --decl
  uint32_t constantCount = vs11::kDefaultConstants;
  std::string out;                    // -o (glsl, spirv)
  std::string backend = "cpu";        // run --backend
  std::vector<std::string> consts;    // run --const
  std::vector<std::string> inputs;    // run --input
  std::string cases;                  // run --cases
  vs11::ShaderFormat format = vs11::ShaderFormat::Auto;  // --format
  bool raw = false;                   // run --raw
  bool offsets = false;               // disasm --offsets
  bool noAnnotations = false;         // assemble --no-annotations
  std::string arrayName = "g_vs11";   // assemble --name
  std::string declaration;            // --declaration: a DX8 D3DVSD token file
};

struct CompiledShader {
  vs11::CompileResult result;
  vs11::ShaderInput input;  // the form read, its tokens and offsets (result is input.compiled)
  std::vector<vs11::DeclaredConstant> declaredConstants;  // CONST tokens of --declaration
  std::array<vs11::InputBinding, vs11::kInputRegisters> bindings;
};

vs11::CompileOptions compileOptions(const ShaderArgs& a);

// --decl's overrides; the error names the option.
Result<std::vector<vs11::InputOverride>> parseDecl(const std::string& text);

// Reads and compiles the file and binds inputs with `overrides` (from
// parseDecl). The compiler's diagnostics (warnings too) and a declaration's
// are printed on stderr as they are, file:line first; the error is the closing
// sentence ("FILE has errors").
Result<CompiledShader> compileShader(const ShaderArgs& a, const std::vector<vs11::InputOverride>& overrides);

// The file's bytes (bounded by kMaxShaderFileBytes); the message names the file.
Result<std::string> readShaderFile(const std::string& path);

// Writes `size` bytes to the -o file `out` (missing folders are created); the
// message names "-o PATH".
Result<void> writeShaderOutput(const std::string& out, const char* data, size_t size);

// --format text|bytecode|c-array|auto, for every command that reads a shader file.
void addFormatOption(CLI::App* cmd, vs11::ShaderFormat& format);

void addRunOptions(CLI::App* run, ShaderArgs& a);
// `shader assemble` and `shader disasm` (shader_bytecode_command.cpp).
void addBytecodeCommands(CLI::App* shader, ShaderArgs& a, CLI::App*& assemble, CLI::App*& disasm);
Outcome runAssemble(const ShaderArgs& a);
Outcome runDisasm(const ShaderArgs& a);
Outcome runShader(const ShaderArgs& a, const GlobalOptions& global);

}  // namespace skinview::app
