#pragma once
// Diagnostics: severity, position, message and the quoted source line. The engine collects them
// for the whole input and stops recording after an error limit so a broken file stays readable.
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "vs11/source.hpp"

namespace vs11 {

enum class Severity { Note, Warning, Error };

const char* severityName(Severity s);  // "note", "warning", "error"

struct Diagnostic {
  Severity severity = Severity::Error;
  std::string file;        // file name as given to the SourceManager
  uint32_t line = 0;       // 1-based; 0 when the diagnostic has no position
  uint32_t column = 0;     // 1-based
  std::string message;
  std::string sourceLine;  // the offending line's text, empty when unknown
  uint32_t fileId = 0;     // SourceManager id, for ordering
};

// "file:line:col: error: msg\n  source\n  ^\n" (position-less: "file: error: msg\n").
std::string formatDiagnostic(const Diagnostic& d);
std::string formatDiagnostics(std::span<const Diagnostic> ds);

class DiagnosticEngine {
 public:
  static constexpr std::size_t kDefaultErrorLimit = 100;

  // The SourceManager must outlive the engine: locations are resolved against it on report.
  explicit DiagnosticEngine(const SourceManager& sources, std::size_t errorLimit = kDefaultErrorLimit)
      : sources_(&sources), errorLimit_(errorLimit) {}

  void report(Severity s, SourceLocation loc, std::string message);
  void error(SourceLocation loc, std::string message) { report(Severity::Error, loc, std::move(message)); }
  void warning(SourceLocation loc, std::string message) { report(Severity::Warning, loc, std::move(message)); }
  void note(SourceLocation loc, std::string message) { report(Severity::Note, loc, std::move(message)); }

  std::size_t errorCount() const { return errors_; }
  bool hasErrors() const { return errors_ != 0; }
  const std::vector<Diagnostic>& diagnostics() const { return diags_; }
  // Stable sort by (file id, line, column); the "too many errors" note stays last.
  void sortByPosition();
  std::vector<Diagnostic> take() { return std::move(diags_); }

 private:
  const SourceManager* sources_;
  std::size_t errorLimit_;
  std::size_t errors_ = 0;
  bool capped_ = false;
  std::vector<Diagnostic> diags_;
};

}  // namespace vs11
