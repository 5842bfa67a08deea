// libFuzzer target "vs11": the whole vs11 front end, from source text to GLSL
// text (preprocessor, lexer, parser, validator, GLSL emitter), plus the CPU
// interpreter and the disassembler round trip.
//
// Input: a main shader ("main.vsh"), optionally followed by include files,
// each introduced by a line "//--- NAME" (NAME as #include spells it, e.g.
// "//--- skin_consts.h"). Files are served from memory only (FuzzIncludeResolver):
// the target never reads the disk.
//
// Beyond "no crash, no sanitizer report, no leak, bounded time and memory",
// every input is checked against these contracts (a violation aborts, which
// libFuzzer reports as a crash):
//   - a program that compiles without errors is emitted as GLSL without error,
//     with and without the capture buffer;
//   - its disassembly (programText) compiles again without errors and
//     disassembles to the same text (vs11/disassembler.hpp).
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vs11/assemble.hpp"
#include "vs11/disassembler.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/interpreter.hpp"

namespace {

constexpr std::string_view kMainName = "main.vsh";
constexpr std::string_view kFileMarker = "//--- ";

// Serves the input's files by normalised path. A path that is not registered
// is looked up by its last component, so "a/b/main.vsh" gives main.vsh's text:
// this imitates a directory that contains itself (a symlink loop), where every
// #include names a new path to the same file; such chains must stay bounded.
class FuzzIncludeResolver final : public vs11::IncludeResolver {
 public:
  void add(std::string name, std::string text) {
    std::string path = vs11::normalizePath(name);
    byLeaf_[leaf(path)] = text;
    byPath_[path] = std::move(text);
  }
  std::optional<std::string> read(const std::string& path) override {
    std::string normal = vs11::normalizePath(path);
    if (auto it = byPath_.find(normal); it != byPath_.end()) return it->second;
    if (auto it = byLeaf_.find(leaf(normal)); it != byLeaf_.end()) return it->second;
    return std::nullopt;
  }

 private:
  static std::string leaf(const std::string& path) {
    std::size_t slash = path.find_last_of('/');
    return slash == std::string::npos ? path : path.substr(slash + 1);
  }
  std::map<std::string, std::string> byPath_;
  std::map<std::string, std::string> byLeaf_;
};

struct SplitInput {
  std::string main;
  std::vector<std::pair<std::string, std::string>> includes;  // (name, text)
};

// Splits the input at lines that start with kFileMarker.
SplitInput splitFiles(std::string_view input) {
  SplitInput out;
  std::string* current = &out.main;
  std::size_t pos = 0;
  while (pos < input.size()) {
    std::size_t nl = input.find('\n', pos);
    std::size_t end = nl == std::string_view::npos ? input.size() : nl + 1;
    std::string_view line = input.substr(pos, end - pos);
    if (line.substr(0, kFileMarker.size()) == kFileMarker) {
      std::string_view name = line.substr(kFileMarker.size());
      while (!name.empty() && (name.back() == '\n' || name.back() == '\r' || name.back() == ' ')) name.remove_suffix(1);
      out.includes.emplace_back(std::string(name), std::string());
      current = &out.includes.back().second;
    } else {
      current->append(line);
    }
    pos = end;
  }
  return out;
}

[[noreturn]] void contractViolated(const char* what, const std::string& detail) {
  std::fprintf(stderr, "vs11 fuzz: contract violated: %s\n%s\n", what, detail.c_str());
  std::abort();
}

// The interpreter must be memory-safe on any parsed program, valid or not.
void runInterpreter(const vs11::Program& program) {
  std::vector<vs11::Vec4> inputs(vs11::kInputRegisters, vs11::Vec4{0.5f, -1.0f, 2.0f, 1.0f});
  std::vector<vs11::Vec4> constants(vs11::kDefaultConstants, vs11::Vec4{1.0f, 0.25f, -3.0f, 765.01f});
  (void)vs11::runVertex(program, {inputs, constants});
}

void checkEmitter(const vs11::Program& program, const std::string& source) {
  vs11::GlslResult plain = vs11::emitGlsl(program);
  if (!plain.error.empty() || plain.source.empty()) contractViolated("emitGlsl failed on a valid program", plain.error + "\n" + source);
  vs11::GlslOptions capture;
  capture.flipY = true;
  capture.firstOutputLocation = 3;
  capture.constantBinding = 2;
  capture.captureBinding = 5;
  vs11::GlslResult captured = vs11::emitGlsl(program, capture);
  if (!captured.error.empty() || captured.source.empty())
    contractViolated("emitGlsl with capture failed on a valid program", captured.error + "\n" + source);
}

void checkRoundTrip(const vs11::Program& program) {
  const std::string text = vs11::programText(program);
  vs11::MemoryIncludeResolver none;
  vs11::CompileOptions options;
  options.fileName = "roundtrip.vsh";
  options.resolver = &none;
  vs11::CompileResult again = vs11::compile(text, options);
  if (!again.ok()) contractViolated("the disassembly of a valid program does not compile", again.formatted() + "\n" + text);
  const std::string twice = vs11::programText(again.program);
  if (twice != text) contractViolated("disassembly round trip changed the program", text + "\n--- became ---\n" + twice);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  SplitInput files = splitFiles(input);
  FuzzIncludeResolver resolver;
  resolver.add(std::string(kMainName), files.main);
  for (auto& [name, text] : files.includes) resolver.add(name, std::move(text));

  vs11::CompileOptions options;
  options.fileName = std::string(kMainName);
  options.includePaths = {"include"};
  options.resolver = &resolver;
  vs11::CompileResult result = vs11::compile(files.main, options);
  (void)result.formatted();
  runInterpreter(result.program);
  if (!result.ok()) return 0;
  checkEmitter(result.program, files.main);
  checkRoundTrip(result.program);
  return 0;
}
