#pragma once
// The preprocessor run alone, for preprocessor_test and limits_test: options
// and include files are set per test, then run() preprocesses one text.
#include <string>
#include <string_view>
#include <vector>

#include "vs11/diagnostics.hpp"
#include "vs11/include_resolver.hpp"
#include "vs11/preprocessor.hpp"
#include "vs11/source.hpp"

namespace vs11 {

struct PpRun {
  SourceManager sources;
  DiagnosticEngine diags{sources};
  MemoryIncludeResolver files;
  PreprocessorOptions opts;
  std::vector<Token> tokens;

  // Space-separated spellings, "|" per end of line.
  std::string run(std::string_view text, const std::string& name = "main.vsh") {
    tokens = preprocess(name, text, opts, files, sources, diags);
    std::string s;
    for (const auto& t : tokens) {
      if (t.kind == TokenKind::Newline) s += "|";
      else if (t.kind == TokenKind::End) break;
      else s += (s.empty() || s.back() == '|' ? "" : " ") + t.text;
    }
    return s;
  }
  // The first error containing `fragment`, or nullptr.
  const Diagnostic* error(std::string_view fragment) const {
    for (const auto& d : diags.diagnostics())
      if (d.severity == Severity::Error && d.message.find(fragment) != std::string::npos) return &d;
    return nullptr;
  }
  bool hasError(std::string_view fragment) const { return error(fragment) != nullptr; }
  std::string all() const { return formatDiagnostics(diags.diagnostics()); }
};

}  // namespace vs11
