// The front end's resource limits (PreprocessorOptions, the #if and index expression nesting,
// the instruction slots and register ranges): each is refused with an error naming file:line and
// the limit, quickly and in bounded memory, and input just inside a limit is accepted.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>

#include "test_util.hpp"
#include "tests/vs11/preprocessor_run.hpp"
#include "vs11/preprocessor.hpp"

namespace vs11 {
namespace {

// Serves every path by its last component, like a directory that contains itself (a symlink
// loop): "main.vsh", "sub/main.vsh", "sub/sub/main.vsh" are new paths to the same text.
class LoopingResolver final : public IncludeResolver {
 public:
  std::map<std::string, std::string> byLeaf;
  std::optional<std::string> read(const std::string& path) override {
    auto it = byLeaf.find(std::filesystem::path(path).filename().string());
    if (it == byLeaf.end()) return std::nullopt;
    return it->second;
  }
};

TEST(Limits, MainFileSizeIsCapped) {
  PpRun p;
  p.opts.maxFileBytes = 100;
  p.run(std::string(101, 'x'));
  const Diagnostic* d = p.error("file is 101 bytes, over the limit of 100 (PreprocessorOptions::maxFileBytes)");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_EQ(d->file, "main.vsh");
  EXPECT_EQ(p.tokens.size(), 1u);  // End only: nothing was read
  PpRun fits;
  fits.opts.maxFileBytes = 100;
  fits.run(std::string(100, 'x'));
  EXPECT_FALSE(fits.diags.hasErrors()) << fits.all();
}

TEST(Limits, IncludedFileSizeIsCappedAtTheInclude) {
  PpRun p;
  p.opts.maxFileBytes = 100;
  p.files.add("big.h", std::string(200, ' '));
  p.run("vs.1.1\n#include \"big.h\"\n");
  const Diagnostic* d = p.error("#include of 'big.h' refused: big.h is 200 bytes, over the limit of 100");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_EQ(d->file, "main.vsh");
  EXPECT_EQ(d->line, 2u);
}

TEST(Limits, TotalBytesCountEveryInclusion) {
  PpRun p;
  p.opts.maxTotalBytes = 1000;
  p.files.add("part.h", std::string(300, ' ') + "\n");
  p.run("#include \"part.h\"\n#include \"part.h\"\n#include \"part.h\"\n#include \"part.h\"\n");
  const Diagnostic* d = p.error("the files read would total");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_NE(d->message.find("over the limit of 1000 (PreprocessorOptions::maxTotalBytes)"), std::string::npos);
  EXPECT_EQ(d->line, 4u);  // 72 + 3 x 301 bytes fit; the fourth copy does not
}

TEST(Limits, IncludeFanOutIsCappedByTheIncludeCount) {
  // f0 includes f1 twice, f1 includes f2 twice, ...: 2^21 openings without the count limit.
  PpRun p;
  for (int i = 0; i < 20; ++i) {
    std::string next = "#include \"f" + std::to_string(i + 1) + ".h\"\n";
    p.files.add("f" + std::to_string(i) + ".h", next + next);
  }
  p.files.add("f20.h", "mov r0, v0\n");
  p.run("#include \"f0.h\"\n");
  const Diagnostic* d = p.error("files included");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_NE(d->message.find("refused: more than 64 (PreprocessorOptions::maxIncludes)"), std::string::npos) << d->message;
  EXPECT_LE(p.sources.fileCount(), 1u + 64u);
}

TEST(Limits, SelfIncludeThroughEverNewPathsIsRefusedQuickly) {
  // main.vsh includes sub/main.vsh twice, which is main.vsh again under a new path: the include
  // stack sees no repeat, so the depth (32) and count (64) limits must stop it.
  LoopingResolver loop;
  loop.byLeaf["main.vsh"] = "vs.1.1\n#include \"sub/main.vsh\"\n#include \"sub/main.vsh\"\nmov oPos, v0\n";
  CompileOptions o;
  o.fileName = "main.vsh";
  o.resolver = &loop;
  o.errorLimit = 100000;  // every refused #include is an error: see them all
  CompileResult r = compile(loop.byLeaf["main.vsh"], o);
  EXPECT_FALSE(r.ok());
  EXPECT_DIAG(r, Error, 2, 10, "#include nested too deeply (limit 32)");
  EXPECT_DIAG(r, Error, 0, 0, "refused: more than 64 (PreprocessorOptions::maxIncludes) files included");
}

TEST(Limits, LineLengthIsCapped) {
  PpRun p;
  p.opts.maxLineBytes = 50;
  p.run("vs.1.1\nmov r0," + std::string(61, ' ') + "v0\nnop\n");
  const Diagnostic* d = p.error("line is 70 bytes long, over the limit of 50 (PreprocessorOptions::maxLineBytes); it is skipped");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_EQ(d->line, 2u);
  EXPECT_EQ(d->column, 1u);
}

TEST(Limits, ContinuedLinesCountTogether) {
  PpRun p;
  p.opts.maxLineBytes = 50;
  std::string src = "vs.1.1\n";
  for (int i = 0; i < 10; ++i) src += "r0, r0, \\\n";  // 8 bytes each after joining
  src += "r0\nnop\n";
  p.run(src);
  const Diagnostic* d = p.error("bytes long with its continuations, over the limit of 50");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_EQ(d->line, 2u);
  ASSERT_GE(p.tokens.size(), 2u);
  EXPECT_EQ(p.tokens[p.tokens.size() - 3].text, "nop");  // the line after the long one is read
  EXPECT_EQ(p.tokens[p.tokens.size() - 3].loc.line, 13u);
}

TEST(Limits, ManyContinuationsStayFast) {
  // 30,000 pieces and 30,000 tokens in one logical line: locating each token in its piece must
  // not be quadratic (LineMap::locate is a binary search).
  std::string src;
  for (int i = 0; i < 30000; ++i) src += "a \\\n";
  src += "b\n";
  PpRun p;
  p.run(src);
  EXPECT_FALSE(p.diags.hasErrors()) << p.all();
  ASSERT_EQ(p.tokens.size(), 30003u);  // 30,001 identifiers, Newline, End
  EXPECT_EQ(p.tokens[29999].loc.line, 30000u);
  EXPECT_EQ(p.tokens[30000].loc.line, 30001u);
}

TEST(Limits, TokenCountIsCapped) {
  PpRun p;
  p.opts.maxTokens = 50;
  std::string src;
  for (int i = 0; i < 20; ++i) src += "add r0, r0, r0\n";  // 6 tokens + Newline per line
  p.run(src);
  const Diagnostic* d = p.error("the preprocessed program exceeds 50 (PreprocessorOptions::maxTokens) tokens");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_EQ(d->line, 8u);  // 7 lines are 49 tokens; the 8th passes 50
  EXPECT_LE(p.tokens.size(), 52u);
}

TEST(Limits, ExpandedBytesAreCappedNotOnlyTokens) {
  // Few tokens, but each a 4 KiB name: 4 KiB x 8^4 uses = 16 MiB of text from a 4 KiB file.
  PpRun p;
  p.opts.maxExpandedBytes = 1u << 20;
  std::string src = "#define A " + std::string(4096, 'n') + "\n";
  src += "#define B A A A A A A A A\n#define C B B B B B B B B\n#define D C C C C C C C C\n";
  src += "#define E D D D D D D D D\nE\n";
  p.run(src);
  const Diagnostic* d = p.error("exceeds the expansion limit of 1048576 (PreprocessorOptions::maxExpandedBytes) bytes");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_EQ(d->line, 6u);
  EXPECT_LE(p.tokens.size(), 300u);
}

TEST(Limits, MacroNestingIsCapped) {
  PpRun p;
  std::string src = "#define M0 x\n";
  for (int i = 1; i <= 300; ++i) src += "#define M" + std::to_string(i) + " M" + std::to_string(i - 1) + "\n";
  p.run(src + "M300\n");
  const Diagnostic* d = p.error("exceeds the expansion limit of 256 (PreprocessorOptions::maxMacroNesting) nested macros");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_EQ(d->line, 302u);
  PpRun fits;
  fits.run(src + "M200\n");
  EXPECT_FALSE(fits.diags.hasErrors()) << fits.all();
}

TEST(Limits, IfExpressionNestingIsCapped) {
  PpRun p;
  p.run("#if " + std::string(300, '(') + "1" + std::string(300, ')') + "\n#endif\n");
  const Diagnostic* d = p.error("#if expression nested too deeply (limit 256)");
  ASSERT_NE(d, nullptr) << p.all();
  EXPECT_EQ(d->line, 1u);
  EXPECT_EQ(p.diags.errorCount(), 1u);
  PpRun unary;
  unary.run("#if " + std::string(1000, '!') + "1\n#endif\n");
  EXPECT_NE(unary.error("#if expression nested too deeply (limit 256)"), nullptr) << unary.all();
  PpRun fits;
  fits.run("#if " + std::string(60, '(') + "1" + std::string(60, ')') + "\nyes\n#endif\n");
  EXPECT_FALSE(fits.diags.hasErrors()) << fits.all();
  EXPECT_EQ(fits.tokens.front().text, "yes");
}

TEST(Limits, IndexExpressionNestingIsCapped) {
  CompileResult r = test::compileText("vs.1.1\nmov r0, c[" + std::string(40, '(') + "1" + std::string(40, ')') + "]\n");
  EXPECT_DIAG(r, Error, 2, 0, "index expression nested too deeply (limit 32)");
  Program ok = test::compileOk("vs.1.1\nmov oPos, c[" + std::string(30, '(') + "1" + std::string(30, ')') + "]\n");
  ASSERT_EQ(ok.instructions.size(), 1u);
  EXPECT_EQ(ok.instructions[0].src[0].index, 1);
}

TEST(Limits, RegisterIndicesAndSlotsAreChecked) {
  CompileResult r = test::compileText("vs.1.1\nmov r0, c999999\nmov r0, c[100000 + 1]\nmov r0, c1000000\n");
  EXPECT_DIAG(r, Error, 2, 9, "register c999999 is out of range (c0..c95)");
  EXPECT_DIAG(r, Error, 3, 9, "register index out of range");
  EXPECT_DIAG(r, Error, 4, 9, "unknown register 'c1000000'");
  std::string many = "vs.1.1\n";
  for (int i = 0; i < 5000; ++i) many += "m4x4 oPos, v0, c0\n";
  CompileResult slots = test::compileText(many);
  EXPECT_DIAG(slots, Error, 34, 1, "program uses 20000 instruction slots; vs_1_1 allows at most 128");
}

TEST(Limits, FileSystemResolverNeverReadsMoreThanTheLimitAllows) {
  const std::filesystem::path dir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / "limits";
  std::filesystem::create_directories(dir);
  const std::string path = (dir / "big.h").string();
  std::ofstream(path, std::ios::binary) << std::string(5000, ';');
  FileSystemIncludeResolver small(1000);
  std::optional<std::string> cut = small.read(path);
  ASSERT_TRUE(cut.has_value());
  EXPECT_EQ(cut->size(), 1001u);  // over the limit, so the preprocessor refuses it by size
  FileSystemIncludeResolver large(10000);
  EXPECT_EQ(large.read(path)->size(), 5000u);
  CompileOptions o;
  o.fileName = (dir / "main.vsh").string();
  CompileResult r = compile("vs.1.1\n#include \"big.h\"\n", o);  // default limits: 5000 bytes fit
  EXPECT_TRUE(r.ok()) << r.formatted();
}

}  // namespace
}  // namespace vs11
