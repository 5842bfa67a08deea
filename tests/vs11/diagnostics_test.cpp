#include <gtest/gtest.h>

#include <algorithm>

#include "test_util.hpp"

namespace vs11 {
namespace {

TEST(Diagnostics, FormatWithSourceLineAndCaret) {
  Diagnostic d{Severity::Error, "a.vsh", 3, 9, "bad thing", "mov r0, v99"};
  EXPECT_EQ(formatDiagnostic(d), "a.vsh:3:9: error: bad thing\n  mov r0, v99\n          ^\n");
}

TEST(Diagnostics, CaretFollowsTabs) {
  Diagnostic d{Severity::Warning, "a.vsh", 1, 3, "w", "\tx\ty"};
  EXPECT_EQ(formatDiagnostic(d), "a.vsh:1:3: warning: w\n  \tx\ty\n  \t ^\n");
}

TEST(Diagnostics, FormatWithoutPosition) {
  Diagnostic d{Severity::Note, "a.vsh", 0, 0, "n", ""};
  EXPECT_EQ(formatDiagnostic(d), "a.vsh: note: n\n");
}

TEST(Diagnostics, EngineResolvesFileAndLine) {
  SourceManager sm;
  uint32_t f = sm.addFile("x.vsh", "line one\r\nline two\n");
  DiagnosticEngine e(sm);
  e.warning({f, 2, 6}, "here");
  ASSERT_EQ(e.diagnostics().size(), 1u);
  EXPECT_EQ(e.diagnostics()[0].file, "x.vsh");
  EXPECT_EQ(e.diagnostics()[0].sourceLine, "line two");
  EXPECT_EQ(e.errorCount(), 0u);
}

TEST(Diagnostics, CompileReportsIncludedFileNameAndLine) {
  MemoryIncludeResolver files;
  files.add("inc.h", "\n  mov r0, v77\n");
  CompileOptions o;
  o.fileName = "main.vsh";
  o.resolver = &files;
  CompileResult r = compile("vs_1_1\ndcl_position v0\n#include \"inc.h\"\n", o);
  ASSERT_FALSE(r.ok());
  ASSERT_EQ(test::countSeverity(r, Severity::Error), 1u) << r.formatted();
  const Diagnostic& e = *std::find_if(r.diagnostics.begin(), r.diagnostics.end(),
                                      [](const Diagnostic& d) { return d.severity == Severity::Error; });
  EXPECT_EQ(e.file, "inc.h");
  EXPECT_EQ(e.line, 2u);
  EXPECT_EQ(e.column, 11u);
  EXPECT_NE(r.formatted().find("inc.h:2:11: error: register v77 is out of range (v0..v15)\n    mov r0, v77\n            ^\n"),
            std::string::npos)
      << r.formatted();
}

TEST(Diagnostics, ErrorsInMacroExpansionPointAtTheUse) {
  CompileResult r = test::compileText("#define BAD v99\nvs_1_1\nmov r0, BAD\n");
  EXPECT_DIAG(r, Error, 3, 9, "v99");
}

}  // namespace
}  // namespace vs11
