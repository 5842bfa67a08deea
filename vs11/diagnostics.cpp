#include "vs11/diagnostics.hpp"

#include <algorithm>

namespace vs11 {

const char* severityName(Severity s) {
  switch (s) {
    case Severity::Note: return "note";
    case Severity::Warning: return "warning";
    case Severity::Error: return "error";
  }
  return "error";
}

std::string formatDiagnostic(const Diagnostic& d) {
  std::string out = d.file;
  if (d.line != 0) out += ":" + std::to_string(d.line) + ":" + std::to_string(d.column);
  out += ": ";
  out += severityName(d.severity);
  out += ": " + d.message + "\n";
  if (d.line != 0 && !d.sourceLine.empty()) {
    out += "  " + d.sourceLine + "\n  ";
    // Reproduce tabs so the caret lines up whatever the tab width.
    for (std::size_t i = 0; i + 1 < d.column && i < d.sourceLine.size(); ++i)
      out += d.sourceLine[i] == '\t' ? '\t' : ' ';
    out += "^\n";
  }
  return out;
}

std::string formatDiagnostics(std::span<const Diagnostic> ds) {
  std::string out;
  for (const auto& d : ds) out += formatDiagnostic(d);
  return out;
}

void DiagnosticEngine::sortByPosition() {
  auto end = capped_ && !diags_.empty() ? diags_.end() - 1 : diags_.end();
  std::stable_sort(diags_.begin(), end, [](const Diagnostic& a, const Diagnostic& b) {
    if (a.fileId != b.fileId) return a.fileId < b.fileId;
    if (a.line != b.line) return a.line < b.line;
    return a.column < b.column;
  });
}

void DiagnosticEngine::report(Severity s, SourceLocation loc, std::string message) {
  if (capped_) {
    if (s == Severity::Error) ++errors_;
    return;
  }
  Diagnostic d;
  d.severity = s;
  d.file = sources_->fileName(loc.file);
  d.line = loc.line;
  d.column = loc.column;
  d.message = std::move(message);
  d.sourceLine = std::string(sources_->lineText(loc.file, loc.line));
  d.fileId = loc.file;
  diags_.push_back(std::move(d));
  if (s == Severity::Error && ++errors_ >= errorLimit_) {
    capped_ = true;
    Diagnostic n;
    n.severity = Severity::Note;
    n.file = sources_->fileName(loc.file);
    n.message = "too many errors (" + std::to_string(errorLimit_) + "); further diagnostics suppressed";
    diags_.push_back(std::move(n));
  }
}

}  // namespace vs11
