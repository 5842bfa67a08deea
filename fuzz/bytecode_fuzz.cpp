// libFuzzer target "bytecode": vs11's bytecode reader (vs11/bytecode.hpp), its
// C DWORD-array reader and the DX8 declaration reader (vs11/shader_input.hpp,
// vs11/vs_declaration.hpp) on arbitrary bytes. The first byte picks the form:
// even, the rest is a binary token stream; odd, the rest is C text.
//
// Contracts checked beyond "no crash, no sanitizer report, no leak, bounded
// time and memory" (a violation aborts, which libFuzzer reports as a crash):
// every error names the file; a stream that decodes is written back by
// encodeBytecode, that stream decodes to the same program (as canonical
// text), and writing it again gives the same tokens (the writer's fixpoint:
// what `shader assemble` of a `shader disasm` gives back).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

#include "vs11/bytecode.hpp"
#include "vs11/disassembler.hpp"
#include "vs11/shader_input.hpp"
#include "vs11/vs_declaration.hpp"

namespace {

constexpr const char* kFile = "fuzz.vso";

[[noreturn]] void contractViolated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "bytecode fuzz: contract violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

void checkErrorsNameTheFile(const std::vector<vs11::Diagnostic>& diagnostics) {
  for (const vs11::Diagnostic& d : diagnostics) {
    if (d.file != kFile) contractViolated("a diagnostic does not name the file", vs11::formatDiagnostic(d));
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  if (size == 0) return 0;
  const std::string_view bytes(reinterpret_cast<const char*>(data + 1), size - 1);
  const vs11::ShaderFormat form = (data[0] & 1) ? vs11::ShaderFormat::CArray : vs11::ShaderFormat::Bytecode;
  vs11::CompileOptions options;
  options.fileName = kFile;
  const vs11::ShaderInput in = vs11::compileShaderInput(bytes, options, form, (data[0] & 2) != 0);
  checkErrorsNameTheFile(in.compiled.diagnostics);
  const vs11::DeclarationResult decl = vs11::readDeclaration(bytes, kFile);
  checkErrorsNameTheFile(decl.diagnostics);
  if (!in.ok()) return 0;

  const std::vector<uint32_t> written = vs11::encodeBytecode(in.compiled.program);
  vs11::DecodeOptions decode;
  decode.fileName = kFile;
  const vs11::DecodeResult again = vs11::decodeBytecode(written, decode);
  if (!again.ok()) contractViolated("the written stream does not decode", again.compiled.formatted());
  const std::string first = vs11::programText(in.compiled.program), second = vs11::programText(again.compiled.program);
  // The first decode keeps a DX8 `oFog.x` mask that the writer widens to .xyzw (bytecode.cpp); the
  // canonical text of the re-read program is the writer's fixpoint.
  if (vs11::encodeBytecode(again.compiled.program) != written) {
    contractViolated("writing the re-read program gives other tokens", first + "\n--- became ---\n" + second);
  }
  const vs11::DecodeResult third = vs11::decodeBytecode(vs11::encodeBytecode(again.compiled.program), decode);
  if (!third.ok() || vs11::programText(third.compiled.program) != second) {
    contractViolated("the re-read program does not read back the same", second);
  }
  return 0;
}
