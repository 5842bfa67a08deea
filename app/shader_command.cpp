// skinview shader: the vs11 translator on the command line. check (diagnostics),
// glsl and spirv (the translation), run (one vertex on the CPU interpreter or the GPU);
// assemble and disasm (bytecode) are shader_bytecode_command.cpp's. Every command
// reads text, bytecode or a C DWORD array (vs11/shader_input.hpp).
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <vector>

#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/option_parsing.hpp"
#include "app/shader_common.hpp"
#include "engine/util/atomic_file.hpp"
#include "engine/util/text_file.hpp"
#include "vs11/assemble.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/spirv_backend.hpp"

namespace skinview::app {
namespace {

namespace fs = std::filesystem;

void addCommonOptions(CLI::App* cmd, ShaderArgs& a) {
  cmd->add_option("file", a.file, "vs_1_1 (DX9) or vs.1.1 (DX8) shader: text, bytecode or a C DWORD array")->required();
  addFormatOption(cmd, a.format);
  cmd->add_option("--declaration", a.declaration,
                  "DirectX 8 vertex declaration (D3DVSD tokens, binary or a C DWORD array): every input the shader "
                  "reads must be declared; its constants are preloaded (run); the stream may hold no dcl");
  cmd->add_option("-D", a.defines, "Preprocessor define NAME or NAME=VALUE (repeatable)")->allow_extra_args(false);
  cmd->add_option("-I", a.includes, "Folder searched by #include (repeatable)")->allow_extra_args(false);
  addParsedOption(*cmd, "--decl", a.overrides, parseDecl, "Input overrides, e.g. v2=blendindices,v3=normal,v7=texcoord0")
      ->type_name("OVERRIDES");
  cmd->add_option("--constants", a.constantCount, "Size of the constant file, 1..256")
      ->check(CLI::Range(1u, vs11::kMaxConstants))
      ->capture_default_str();
}

// The --declaration of `a` read and checked against `program` (every input
// register it reads declared); nullopt when there is none. The message names
// the declaration file.
Result<std::optional<vs11::VertexDeclaration>> loadDeclaration(const ShaderArgs& a, const vs11::Program& program) {
  if (a.declaration.empty()) return std::optional<vs11::VertexDeclaration>{};
  Result<std::string> bytes = readFileBounded(a.declaration, kMaxShaderFileBytes, "declaration files");
  if (!bytes) return bytes.failure();
  vs11::DeclarationResult d = vs11::readDeclaration(*bytes, a.declaration, a.constantCount);
  if (!d.ok()) return makeError(vs11::formatDiagnostics(d.diagnostics));
  const auto bindings = vs11::resolveInputBindings(program);
  for (uint32_t r = 0; r < vs11::kInputRegisters; ++r) {
    if (bindings[r].used && !d.declaration.input(r)) {
      return makeError(fmt::format("{}: error: the shader reads v{}, which the declaration does not declare\n", a.declaration, r));
    }
  }
  return std::optional<vs11::VertexDeclaration>(std::move(d.declaration));
}

Outcome runCheck(const ShaderArgs& a) {
  Result<std::string> source = readShaderFile(a.file);
  if (!source) {
    return Outcome::failure(source.error());
  }
  const vs11::ShaderInput input =
      vs11::compileShaderInput(*source, compileOptions(a), a.format, !a.declaration.empty());
  fmt::print("{}", input.compiled.formatted());
  if (!input.ok()) return kExitFailure;
  Result<std::optional<vs11::VertexDeclaration>> decl = loadDeclaration(a, input.compiled.program);
  if (!decl) {
    fmt::print("{}", decl.error());
    return kExitFailure;
  }
  return kExitOk;
}

Outcome runGlsl(const ShaderArgs& a) {
  Result<CompiledShader> shader = compileShader(a, a.overrides);
  if (!shader) return Outcome::failure(shader.error());
  vs11::GlslOptions options;
  options.inputs = shader->bindings;
  vs11::GlslResult glsl = vs11::emitGlsl(shader->result.program, options);
  if (!glsl.error.empty()) {
    return Outcome::failure(fmt::format("{}: {}", a.file, glsl.error));
  }
  if (a.out.empty()) {
    fmt::print("{}", glsl.source);
    return kExitOk;
  }
  if (auto written = writeShaderOutput(a.out, glsl.source.data(), glsl.source.size()); !written) {
    return Outcome::failure(written.error());
  }
  return kExitOk;
}

Outcome runSpirv(const ShaderArgs& a) {
  Result<CompiledShader> shader = compileShader(a, a.overrides);
  if (!shader) return Outcome::failure(shader.error());
  vs11::GlslOptions options;
  options.inputs = shader->bindings;
  vs11::SpirvResult spirv = vs11::emitSpirv(shader->result.program, options);
  if (!spirv.ok()) {
    return Outcome::failure(fmt::format("{}: {}", a.file, spirv.error));
  }
  // The words as they are in memory: little-endian on every machine skinview runs on.
  if (auto written = writeShaderOutput(a.out, reinterpret_cast<const char*>(spirv.words.data()),
                                spirv.words.size() * sizeof(uint32_t));
      !written) {
    return Outcome::failure(written.error());
  }
  return kExitOk;
}

}  // namespace

vs11::CompileOptions compileOptions(const ShaderArgs& a) {
  vs11::CompileOptions options;
  options.fileName = a.file;
  options.includePaths = a.includes;
  options.defines = a.defines;
  options.constantCount = a.constantCount;
  return options;
}

Result<std::vector<vs11::InputOverride>> parseDecl(const std::string& text) {
  vs11::InputOverrideParse parsed = vs11::parseInputOverrides(text);
  if (!parsed.error.empty()) {
    return makeError(fmt::format("--decl '{}': {} (expected e.g. v2=blendindices,v3=normal)", text, parsed.error));
  }
  return std::move(parsed.overrides);
}

Result<CompiledShader> compileShader(const ShaderArgs& a, const std::vector<vs11::InputOverride>& overrides) {
  Result<std::string> source = readShaderFile(a.file);
  if (!source) return source.failure();
  CompiledShader shader;
  shader.input = vs11::compileShaderInput(*source, compileOptions(a), a.format, !a.declaration.empty());
  shader.result = shader.input.compiled;
  fmt::print(stderr, "{}", shader.result.formatted());  // warnings too
  if (!shader.result.ok()) return makeError(a.file + " has errors");
  Result<std::optional<vs11::VertexDeclaration>> decl = loadDeclaration(a, shader.result.program);
  if (!decl) {
    fmt::print(stderr, "{}", decl.error());  // the declaration's diagnostics, file:line first
    return makeError(a.file + " does not fit its declaration");
  }
  if (*decl) shader.declaredConstants = (*decl)->constants;
  shader.bindings = vs11::resolveInputBindings(shader.result.program, overrides);
  return shader;
}

Result<std::string> readShaderFile(const std::string& path) {
  return readFileBounded(path, kMaxShaderFileBytes, "shader files");
}

void addFormatOption(CLI::App* cmd, vs11::ShaderFormat& format) {
  cmd->add_option_function<std::string>(
         "--format",
         [&format](const std::string& name) {
           const std::optional<vs11::ShaderFormat> f = vs11::parseShaderFormat(name);
           if (!f) throw CLI::ValidationError("--format", "'" + name + "' is not text, bytecode, c-array or auto");
           format = *f;
         },
         "Form of the shader file: text, bytecode, c-array or auto (default: told by its content)")
      ->type_name("FORM");
}

// Writes `size` bytes to `out` (missing folders are created); the message names "-o PATH".
Result<void> writeShaderOutput(const std::string& out, const char* data, size_t size) {
  std::error_code ec;
  const fs::path path = out;
  if (fs::is_directory(path, ec)) return Error{fmt::format("-o {}: is a folder", out)};
  // Atomically, with ordinary permissions (engine/util/atomic_file.hpp).
  Result<void> written = writeFileAtomically(path, [&](std::FILE* file) -> Result<void> {
    if (std::fwrite(data, 1, size, file) != size) return makeError(std::strerror(errno));
    return {};
  });
  if (!written) return Error{fmt::format("-o {}: {}", out, written.error())};
  return Result<void>{};
}

CommandRunner addShaderCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ShaderArgs>();
  CLI::App* shader = app.add_subcommand("shader", "Translate and run DirectX vs_1_1 vertex shaders (vs11)");
  shader->require_subcommand(1);

  CLI::App* check = shader->add_subcommand("check", "Print the diagnostics on standard output (exit 1 on errors, 0 otherwise)");
  addCommonOptions(check, *args);

  CLI::App* glsl = shader->add_subcommand("glsl", "Translate to GLSL 450 (Vulkan); standard output without -o");
  addCommonOptions(glsl, *args);
  glsl->add_option("-o", args->out, "Output file (missing folders are created)");

  CLI::App* spirv = shader->add_subcommand("spirv", "Translate to a SPIR-V 1.3 module (little-endian words)");
  addCommonOptions(spirv, *args);
  spirv->add_option("-o", args->out, "Output .spv file (missing folders are created)")->required();

  CLI::App* run = shader->add_subcommand("run", "Run the shader on one vertex, or one per case, and print JSON");
  addCommonOptions(run, *args);
  addRunOptions(run, *args);

  CLI::App* assemble = nullptr;
  CLI::App* disasm = nullptr;
  addBytecodeCommands(shader, *args, assemble, disasm);

  return [args, check, glsl, spirv, run, assemble, disasm, &global]() -> Outcome {
    if (assemble->parsed()) return runAssemble(*args);
    if (disasm->parsed()) return runDisasm(*args);
    if (check->parsed()) return runCheck(*args);
    if (glsl->parsed()) return runGlsl(*args);
    if (spirv->parsed()) return runSpirv(*args);
    if (run->parsed()) return runShader(*args, global);
    return kExitUsage;
  };
}

}  // namespace skinview::app
