#include <gtest/gtest.h>

#include "test_util.hpp"
#include "tests/vs11/preprocessor_run.hpp"
#include "vs11/preprocessor.hpp"

namespace vs11 {
namespace {

TEST(Preprocessor, StripsAllCommentKindsKeepingPositions) {
  PpRun p;
  EXPECT_EQ(p.run("mov r0, v0 ; one\nadd /* two\n three */ r1 // four\n"), "mov r0 , v0|add|r1|");
  ASSERT_FALSE(p.diags.hasErrors()) << p.all();
  // "r1" sits on line 3 column 11 even though a block comment spans lines 2..3.
  const Token& r1 = p.tokens[7];
  EXPECT_EQ(r1.text, "r1");
  EXPECT_EQ(r1.loc.line, 3u);
  EXPECT_EQ(r1.loc.column, 11u);
}

TEST(Preprocessor, SemicolonInsideStringIsNotAComment) {
  SourceManager sm;
  DiagnosticEngine d(sm);
  EXPECT_EQ(stripComments("#include \"a;b\" ; c", 0, d), "#include \"a;b\"    ");
}

TEST(Preprocessor, UnterminatedBlockCommentIsReported) {
  PpRun p;
  p.run("mov r0, v0\n  /* never closed\nmov r1, v1\n");
  ASSERT_EQ(p.diags.errorCount(), 1u);
  EXPECT_EQ(p.diags.diagnostics()[0].line, 2u);
  EXPECT_EQ(p.diags.diagnostics()[0].column, 3u);
  EXPECT_TRUE(p.hasError("unterminated /* comment"));
}

TEST(Preprocessor, ObjectLikeDefineExpands) {
  PpRun p;
  EXPECT_EQ(p.run("#define POS v0\n#define WVP c[4]\nm4x4 oPos, POS, WVP\n"), "m4x4 oPos , v0 , c [ 4 ]|");
  // Expanded tokens point at the use site.
  EXPECT_EQ(p.tokens[3].loc.line, 3u);
  EXPECT_EQ(p.tokens[3].loc.column, 12u);
}

TEST(Preprocessor, DefineWithBackslashContinuation) {
  PpRun p;
  EXPECT_EQ(p.run("#define TWO 1 + \\\n  1\nx TWO\n"), "x 1 + 1|");
  EXPECT_FALSE(p.diags.hasErrors()) << p.all();
}

TEST(Preprocessor, ContinuedInstructionLineKeepsColumns) {
  PpRun p;
  EXPECT_EQ(p.run("mov r0, \\\n   v0\n"), "mov r0 , v0|");
  EXPECT_EQ(p.tokens[3].loc.line, 2u);
  EXPECT_EQ(p.tokens[3].loc.column, 4u);
}

TEST(Preprocessor, MacroIsNotReExpandedInsideItself) {
  PpRun p;
  EXPECT_EQ(p.run("#define X X + 1\n#define A B\n#define B A\nX A\n"), "X + 1 A|");
  EXPECT_FALSE(p.diags.hasErrors()) << p.all();
}

TEST(Preprocessor, ExpansionSizeIsBounded) {
  PpRun p;
  p.opts.maxExpandedTokens = 1000;
  std::string src;
  src += "#define M0 x x\n";
  for (int i = 1; i < 20; ++i)
    src += "#define M" + std::to_string(i) + " M" + std::to_string(i - 1) + " M" + std::to_string(i - 1) + "\n";
  src += "M19\n";
  p.run(src);
  EXPECT_TRUE(p.hasError("expansion limit")) << p.all();
}

TEST(Preprocessor, UndefRemovesMacro) {
  PpRun p;
  EXPECT_EQ(p.run("#define A 1\n#undef A\nA\n"), "A|");
}

TEST(Preprocessor, FunctionLikeMacroIsRefused) {
  PpRun p;
  p.run("#define F(x) x\n");
  EXPECT_TRUE(p.hasError("function-like macros are not supported"));
}

TEST(Preprocessor, RedefinitionWithDifferentBodyWarns) {
  PpRun p;
  p.run("#define A 1\n#define A 1\n#define A 2\n");
  ASSERT_EQ(p.diags.diagnostics().size(), 1u) << p.all();
  EXPECT_EQ(p.diags.diagnostics()[0].severity, Severity::Warning);
  EXPECT_EQ(p.diags.diagnostics()[0].line, 3u);
}

TEST(Preprocessor, CommandLineDefines) {
  PpRun p;
  p.opts.defines = {"BONES", "BASE=9", "EMPTY="};
  EXPECT_EQ(p.run("BONES BASE EMPTY x\n"), "1 9 x|");
}

TEST(Preprocessor, BadCommandLineDefineIsReported) {
  PpRun p;
  p.opts.defines = {"1X=2"};
  p.run("x\n");
  EXPECT_TRUE(p.hasError("invalid -D definition '1X=2'"));
}

TEST(Preprocessor, IfdefIfndefElseEndif) {
  PpRun p;
  p.opts.defines = {"A"};
  EXPECT_EQ(p.run("#ifdef A\na\n#else\nnot_a\n#endif\n#ifndef B\nnot_b\n#else\nb\n#endif\n"), "a|not_b|");
}

TEST(Preprocessor, NestedConditionalsInsideFalseBranchAreSkipped) {
  PpRun p;
  EXPECT_EQ(p.run("#if 0\n#if 1\nx\n#else\ny\n#endif\n#error not here\n#else\nz\n#endif\n"), "z|");
  EXPECT_FALSE(p.diags.hasErrors()) << p.all();
}

TEST(Preprocessor, IfExpressionsWithDefinedLogicComparisonsArithmetic) {
  PpRun p;
  p.opts.defines = {"N=3", "M"};
  const char* src =
      "#if defined(N) && defined M && !defined(Q)\na\n#endif\n"
      "#if N * 2 + 1 == 7 && (N - 4) < 0 && 10 / N == 3 && 10 % N == 1\nb\n#endif\n"
      "#if N >= 3 || UNDEFINED_NAME\nc\n#endif\n"
      "#if N > 3\nno\n#elif N <= 2\nno\n#elif N != 3\nno\n#elif 0x10 == 16 && (1 << 4) == 16 && -N == -3\nd\n#else\nno\n#endif\n"
      "#if UNDEFINED_NAME\nno\n#endif\n"
      "#if N == 3 ? 1 : 0\ne\n#endif\n";
  EXPECT_EQ(p.run(src), "a|b|c|d|e|");
  EXPECT_FALSE(p.diags.hasErrors()) << p.all();
}

TEST(Preprocessor, IfExpressionErrors) {
  PpRun p;
  p.run("#if 1 / 0\n#endif\n#if (1\n#endif\n#if\n#endif\n#if 1.5\n#endif\n");
  EXPECT_TRUE(p.hasError("division by zero"));
  EXPECT_TRUE(p.hasError("expected ')'"));
  EXPECT_TRUE(p.hasError("#if with no expression"));
  EXPECT_TRUE(p.hasError("not an integer constant"));
}

TEST(Preprocessor, UnbalancedConditionals) {
  PpRun p;
  p.run("#endif\n#else\n#if 1\n#else\n#else\n#endif\n#ifdef X\n");
  EXPECT_TRUE(p.hasError("#endif without #if"));
  EXPECT_TRUE(p.hasError("#else without #if"));
  EXPECT_TRUE(p.hasError("#else after #else"));
  EXPECT_TRUE(p.hasError("unterminated conditional"));
}

TEST(Preprocessor, ErrorAndWarningDirectives) {
  PpRun p;
  p.run("#warning careful\n#error don't use this\n");
  ASSERT_EQ(p.diags.diagnostics().size(), 2u);
  EXPECT_EQ(p.diags.diagnostics()[0].severity, Severity::Warning);
  EXPECT_EQ(p.diags.diagnostics()[0].message, "#warning careful");
  EXPECT_EQ(p.diags.diagnostics()[1].message, "#error don't use this");
}

TEST(Preprocessor, UnknownDirective) {
  PpRun p;
  p.run("#frobnicate\n#pragma anything\n");
  ASSERT_EQ(p.diags.errorCount(), 1u);
  EXPECT_TRUE(p.hasError("unknown preprocessor directive '#frobnicate'"));
}

TEST(Preprocessor, IncludeRelativeToIncludingFile) {
  PpRun p;
  p.files.add("shaders/common/consts.h", "#define BASE 9\n#include \"more.h\"\n");
  p.files.add("shaders/common/more.h", "more\n");
  EXPECT_EQ(p.run("#include \"common/consts.h\"\nBASE\n", "shaders/main.vsh"), "more|9|");
  EXPECT_FALSE(p.diags.hasErrors()) << p.all();
  // Tokens know their file.
  EXPECT_EQ(p.sources.fileName(p.tokens[0].loc.file), "shaders/common/more.h");
}

TEST(Preprocessor, IncludeSearchesIncludePaths) {
  PpRun p;
  p.files.add("inc/a.h", "from_a\n");
  p.files.add("sys/b.h", "from_b\n");
  p.opts.includePaths = {"inc", "sys"};
  EXPECT_EQ(p.run("#include \"a.h\"\n#include <b.h>\n"), "from_a|from_b|");
  EXPECT_FALSE(p.diags.hasErrors()) << p.all();
}

TEST(Preprocessor, MissingIncludeIsReported) {
  PpRun p;
  p.run("#include \"nope.h\"\n");
  EXPECT_TRUE(p.hasError("cannot open include file 'nope.h'"));
  EXPECT_EQ(p.diags.diagnostics()[0].column, 10u);
}

TEST(Preprocessor, SelfIncludeIsRefusedNamingTheChain) {
  PpRun p;
  p.files.add("a.h", "#include \"b.h\"\n");
  p.files.add("b.h", "#include \"a.h\"\n");
  p.files.add("main.vsh", "");
  p.run("#include \"a.h\"\nafter\n");
  EXPECT_TRUE(p.hasError("recursive #include of 'a.h' refused: main.vsh -> a.h -> b.h -> a.h")) << p.all();
  EXPECT_EQ(p.diags.errorCount(), 1u);
}

TEST(Preprocessor, IncludeDepthIsCapped) {
  PpRun p;
  p.opts.maxIncludeDepth = 4;
  for (int i = 0; i < 10; ++i)
    p.files.add("f" + std::to_string(i) + ".h", "#include \"f" + std::to_string(i + 1) + ".h\"\n");
  p.files.add("f10.h", "");
  p.run("#include \"f0.h\"\n");
  EXPECT_TRUE(p.hasError("#include nested too deeply (limit 4)")) << p.all();
}

TEST(Preprocessor, UnterminatedConditionalInIncludedFileIsReportedThere) {
  PpRun p;
  p.files.add("inc.h", "\n#ifdef X\n");
  p.run("#include \"inc.h\"\nafter\n");
  ASSERT_EQ(p.diags.errorCount(), 1u) << p.all();
  EXPECT_EQ(p.diags.diagnostics()[0].file, "inc.h");
  EXPECT_EQ(p.diags.diagnostics()[0].line, 2u);
}

TEST(Preprocessor, MacrosFromIncludedFilesStayDefined) {
  PpRun p;
  p.files.add("a.h", "#define FROM_A 4\n");
  EXPECT_EQ(p.run("#include \"a.h\"\n#if FROM_A == 4\nyes\n#endif\nFROM_A\n"), "yes|4|");
}

TEST(Preprocessor, IncludeInsideFalseBranchIsIgnored) {
  PpRun p;
  EXPECT_EQ(p.run("#if 0\n#include \"nope.h\"\n#endif\nx\n"), "x|");
  EXPECT_FALSE(p.diags.hasErrors());
}

TEST(Preprocessor, FileSystemResolverReadsFiles) {
  std::string dir = std::string(SKINVIEW_SOURCE_DIR) + "/tests/vs11/data";
  FileSystemIncludeResolver fs;
  EXPECT_TRUE(fs.read(dir + "/skin_consts.h").has_value());
  EXPECT_FALSE(fs.read(dir + "/does_not_exist.h").has_value());
}

TEST(Preprocessor, EndTokenAndNewlines) {
  PpRun p;
  p.run("\n\n a \n\n");
  ASSERT_EQ(p.tokens.size(), 3u);
  EXPECT_EQ(p.tokens[1].kind, TokenKind::Newline);
  EXPECT_EQ(p.tokens[2].kind, TokenKind::End);
  EXPECT_EQ(p.tokens[0].loc.line, 3u);
  EXPECT_EQ(p.tokens[0].loc.column, 2u);
}

}  // namespace
}  // namespace vs11
