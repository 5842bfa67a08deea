#include <gtest/gtest.h>

#include "vs11/lexer.hpp"

namespace vs11 {
namespace {

struct Lexed {
  SourceManager sm;
  DiagnosticEngine diags{sm};
  std::vector<Token> toks;
  explicit Lexed(std::string_view text) {
    uint32_t f = sm.addFile("l.vsh", text);
    LineMap map;
    map.addPiece(0, {f, 1, 1});
    lexLine(text, map, toks, diags);
  }
};

TEST(Lexer, RegistersSwizzlesAndPunctuation) {
  Lexed l("mad r0.xyz, -c[a0.x + 9], v1");
  std::vector<std::string> want = {"mad", "r0", ".", "xyz", ",", "-", "c", "[", "a0", ".", "x", "+", "9", "]", ",", "v1"};
  ASSERT_EQ(l.toks.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(l.toks[i].text, want[i]) << i;
  EXPECT_EQ(l.toks[0].kind, TokenKind::Identifier);
  EXPECT_EQ(l.toks[12].kind, TokenKind::Number);
  EXPECT_EQ(l.toks[5].kind, TokenKind::Punct);
}

TEST(Lexer, NumberForms) {
  Lexed l("1 -0.5 .04f 1e-3 2.5E+2 0x1F 1.");
  std::vector<std::string> want = {"1", "-", "0.5", ".04f", "1e-3", "2.5E+2", "0x1F", "1."};
  ASSERT_EQ(l.toks.size(), want.size());
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(l.toks[i].text, want[i]);
  EXPECT_EQ(l.toks[3].kind, TokenKind::Number);
}

TEST(Lexer, HexIsNotSplitAtExponentLikeLetters) {
  Lexed l("0x1e+3");
  ASSERT_EQ(l.toks.size(), 3u);
  EXPECT_EQ(l.toks[0].text, "0x1e");
}

TEST(Lexer, TwoCharacterOperators) {
  Lexed l("a&&b||c==d!=e<=f>=g<<h>>i");
  std::vector<std::string> ops;
  for (const auto& t : l.toks)
    if (t.kind == TokenKind::Punct) ops.push_back(t.text);
  EXPECT_EQ(ops, (std::vector<std::string>{"&&", "||", "==", "!=", "<=", ">=", "<<", ">>"}));
}

TEST(Lexer, ColumnsAndSpaceFlags) {
  Lexed l("  mov\tr0,v0");
  ASSERT_EQ(l.toks.size(), 4u);
  EXPECT_EQ(l.toks[0].loc.column, 3u);
  EXPECT_EQ(l.toks[1].loc.column, 7u);
  EXPECT_TRUE(l.toks[1].spaceBefore);
  EXPECT_FALSE(l.toks[2].spaceBefore);
  EXPECT_EQ(l.toks[3].loc.column, 10u);
}

TEST(Lexer, StringsForInclude) {
  Lexed l("#include \"dir/a.h\"");
  ASSERT_EQ(l.toks.size(), 3u);
  EXPECT_EQ(l.toks[2].kind, TokenKind::String);
  EXPECT_EQ(l.toks[2].text, "dir/a.h");
}

TEST(Lexer, UnexpectedCharacterIsReportedWithColumn) {
  Lexed l("mov r0, @v0");
  ASSERT_EQ(l.diags.errorCount(), 1u);
  EXPECT_EQ(l.diags.diagnostics()[0].column, 9u);
  EXPECT_NE(l.diags.diagnostics()[0].message.find("unexpected character '@'"), std::string::npos);
  EXPECT_EQ(l.toks.size(), 4u);  // lexing continues
}

TEST(Lexer, LineMapMapsContinuedPieces) {
  LineMap m;
  m.addPiece(0, {0, 4, 1});
  m.addPiece(10, {0, 5, 1});
  EXPECT_EQ(m.locate(3).line, 4u);
  EXPECT_EQ(m.locate(3).column, 4u);
  EXPECT_EQ(m.locate(12).line, 5u);
  EXPECT_EQ(m.locate(12).column, 3u);
}

}  // namespace
}  // namespace vs11
