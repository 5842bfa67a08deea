#pragma once
// One-call front end: preprocess, parse and validate vs_1_1 / vs.1.1 source.
#include <string>
#include <string_view>
#include <vector>

#include "vs11/diagnostics.hpp"
#include "vs11/include_resolver.hpp"
#include "vs11/program.hpp"

namespace vs11 {

struct CompileOptions {
  std::string fileName = "<input>";        // used in diagnostics and to resolve #include
  std::vector<std::string> includePaths;   // -I
  std::vector<std::string> defines;        // -D NAME or NAME=VALUE
  uint32_t constantCount = kDefaultConstants;  // size of the constant file, 1..256
  std::size_t errorLimit = DiagnosticEngine::kDefaultErrorLimit;
  IncludeResolver* resolver = nullptr;     // nullptr: the file system
};

struct CompileResult {
  Program program;                      // complete only when ok()
  std::vector<Diagnostic> diagnostics;  // sorted by file (in order of opening), line, column
  bool ok() const;                      // no error diagnostics
  std::string formatted() const { return formatDiagnostics(diagnostics); }
};

CompileResult compile(std::string_view source, const CompileOptions& options = {});

}  // namespace vs11
