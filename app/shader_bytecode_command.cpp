// skinview shader assemble | disasm: vs_1_1 bytecode on the command line.
//   assemble FILE -o OUT   text (or any form) -> a bytecode file, or with
//                          --format c-array a C DWORD array; the shader's
//                          interface annotations ride along in a comment
//                          token unless --no-annotations (then the stream is
//                          what Microsoft's assembler writes).
//   disasm FILE            bytecode (binary or C array) -> canonical text,
//                          annotations and constant-table names as comments,
//                          --offsets: each instruction's DWORD offset.
#include <fmt/core.h>

#include "app/exit_codes.hpp"
#include "app/shader_common.hpp"
#include "vs11/bytecode.hpp"
#include "vs11/disassembler.hpp"

namespace skinview::app {
namespace {

// Bytecode or a C array of `tokens`, as `assemble` writes it.
std::string cArrayText(const std::vector<uint32_t>& tokens, const std::string& name, const std::string& from) {
  std::string t = fmt::format("// vs_1_1 bytecode of {} ({} DWORDs), written by skinview shader assemble\n", from,
                              tokens.size());
  t += fmt::format("const unsigned long {}[] = {{\n", name);
  for (size_t i = 0; i < tokens.size(); ++i) {
    if (i % 6 == 0) t += "   ";
    t += fmt::format(" 0x{:08x},", tokens[i]);
    if (i % 6 == 5 || i + 1 == tokens.size()) t += "\n";
  }
  t += "};\n";
  return t;
}

bool validArrayName(const std::string& n) {
  if (n.empty() || !(std::isalpha(static_cast<unsigned char>(n[0])) || n[0] == '_')) return false;
  for (char c : n) {
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  }
  return true;
}

}  // namespace

void addBytecodeCommands(CLI::App* shader, ShaderArgs& a, CLI::App*& assemble, CLI::App*& disasm) {
  assemble = shader->add_subcommand("assemble", "Assemble a shader to vs_1_1 bytecode (a binary file, or a C array)");
  assemble->add_option("file", a.file, "vs_1_1 (DX9) or vs.1.1 (DX8) shader: text, bytecode or a C DWORD array")->required();
  assemble->add_option("-D", a.defines, "Preprocessor define NAME or NAME=VALUE (repeatable)")->allow_extra_args(false);
  assemble->add_option("-I", a.includes, "Folder searched by #include (repeatable)")->allow_extra_args(false);
  assemble->add_option("-o", a.out, "Output file (missing folders are created)")->required();
  assemble->add_option_function<std::string>(
             "--format",
             [&a](const std::string& name) {
               if (name == "bytecode") a.format = vs11::ShaderFormat::Bytecode;
               else if (name == "c-array") a.format = vs11::ShaderFormat::CArray;
               else throw CLI::ValidationError("--format", "'" + name + "' is not bytecode or c-array");
             },
             "What to write: bytecode (default) or c-array")
      ->type_name("FORM");
  assemble->add_option("--name", a.arrayName, "The C array's name, with --format c-array")->capture_default_str();
  assemble->add_flag("--no-annotations", a.noAnnotations,
                     "Leave the interface annotations out (the stream Microsoft's assembler writes)");

  disasm = shader->add_subcommand("disasm", "Disassemble vs_1_1 bytecode (a binary file or a C array) to text");
  disasm->add_option("file", a.file, "vs_1_1 bytecode: a binary file or a C DWORD array (or text)")->required();
  addFormatOption(disasm, a.format);
  disasm->add_option("-o", a.out, "Output file (standard output without)");
  disasm->add_flag("--offsets", a.offsets, "Give each instruction its DWORD offset as a comment");
}

Outcome runAssemble(const ShaderArgs& a) {
  if (!validArrayName(a.arrayName)) {
    return Outcome::usage(fmt::format("--name '{}' is not a C identifier", a.arrayName));
  }
  Result<std::string> source = readShaderFile(a.file);
  if (!source) {
    return Outcome::failure(source.error());
  }
  // The input's own form, told by its content; the output's is a.format.
  const vs11::ShaderInput input = vs11::compileShaderInput(*source, compileOptions(a), vs11::ShaderFormat::Auto);
  fmt::print(stderr, "{}", input.compiled.formatted());
  if (!input.ok()) {
    return Outcome::failure(fmt::format("{} has errors; nothing written", a.file));
  }
  vs11::EncodeOptions encode;
  if (!a.noAnnotations) encode.annotations = vs11::annotationLines(input.annotations);
  const std::vector<uint32_t> tokens = vs11::encodeBytecode(input.compiled.program, encode);
  Result<void> written;
  if (a.format == vs11::ShaderFormat::CArray) {
    const std::string text = cArrayText(tokens, a.arrayName, a.file);
    written = writeShaderOutput(a.out, text.data(), text.size());
  } else {
    // Little-endian DWORDs: the host order on every machine skinview runs on.
    written = writeShaderOutput(a.out, reinterpret_cast<const char*>(tokens.data()), tokens.size() * sizeof(uint32_t));
  }
  if (!written) {
    return Outcome::failure(written.error());
  }
  fmt::print("wrote {} ({} DWORDs, {} instructions, {} slots{})\n", a.out, tokens.size(),
             input.compiled.program.instructions.size(), input.compiled.program.slotCount,
             encode.annotations.empty() ? "" : fmt::format(", {} interface annotations", encode.annotations.size()));
  return kExitOk;
}

Outcome runDisasm(const ShaderArgs& a) {
  Result<std::string> source = readShaderFile(a.file);
  if (!source) {
    return Outcome::failure(source.error());
  }
  const vs11::ShaderInput input = vs11::compileShaderInput(*source, compileOptions(a), a.format);
  fmt::print(stderr, "{}", input.compiled.formatted());
  if (!input.ok()) {
    return Outcome::failure(fmt::format("{} has errors", a.file));
  }
  std::string text;
  if (input.format != vs11::ShaderFormat::Text) {
    for (const std::string& line : vs11::annotationLines(input.annotations)) text += "; @" + line + "\n";
  }
  for (const vs11::ConstantName& n : input.constantNames) {
    text += n.count > 1 ? fmt::format("; c{}..c{}: {}\n", n.first, n.first + n.count - 1, n.name)
                        : fmt::format("; c{}: {}\n", n.first, n.name);
  }
  const vs11::Program& p = input.compiled.program;
  const std::string body = vs11::programText(p);
  // programText: the version, the dcl lines, the def lines, then one line per instruction.
  const size_t firstInstruction = 1 + p.declarations.size() + p.defs.size();
  size_t line = 0, start = 0;
  while (start < body.size()) {
    const size_t end = body.find('\n', start);
    std::string l = body.substr(start, end - start);
    const size_t ins = line - firstInstruction;
    if (a.offsets && line >= firstInstruction && ins < input.instructionOffsets.size()) {
      l = fmt::format("{:<40} ; DWORD {}", l, input.instructionOffsets[ins]);
    }
    text += l + "\n";
    ++line;
    start = end == std::string::npos ? body.size() : end + 1;
  }
  if (a.out.empty()) {
    fmt::print("{}", text);
    return kExitOk;
  }
  if (Result<void> written = writeShaderOutput(a.out, text.data(), text.size()); !written) {
    return Outcome::failure(written.error());
  }
  return kExitOk;
}

}  // namespace skinview::app
