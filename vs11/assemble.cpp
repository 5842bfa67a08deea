#include "vs11/assemble.hpp"

#include <algorithm>

#include "vs11/parser.hpp"
#include "vs11/preprocessor.hpp"
#include "vs11/validator.hpp"

namespace vs11 {

bool CompileResult::ok() const {
  return std::none_of(diagnostics.begin(), diagnostics.end(),
                      [](const Diagnostic& d) { return d.severity == Severity::Error; });
}

CompileResult compile(std::string_view source, const CompileOptions& options) {
  SourceManager sources;
  DiagnosticEngine diags(sources, options.errorLimit);
  PreprocessorOptions pp;
  pp.includePaths = options.includePaths;
  pp.defines = options.defines;
  FileSystemIncludeResolver fs(pp.maxFileBytes);
  IncludeResolver& resolver = options.resolver != nullptr ? *options.resolver : fs;
  CompileResult result;
  std::vector<Token> tokens = preprocess(options.fileName, source, pp, resolver, sources, diags);
  result.program = parseProgram(tokens, diags);
  uint32_t constants = options.constantCount;
  if (constants == 0 || constants > kMaxConstants) {
    diags.error({}, "constant count " + std::to_string(constants) + " is outside 1..256; using 96");
    constants = kDefaultConstants;
  }
  result.program.constantCount = constants;
  validateProgram(result.program, diags);
  diags.sortByPosition();
  result.diagnostics = diags.take();
  return result;
}

}  // namespace vs11
