#include <gtest/gtest.h>

#include "test_util.hpp"

namespace vs11 {
namespace {

using test::compileOk;
using test::compileText;

const Instruction& only(const Program& p) {
  EXPECT_EQ(p.instructions.size(), 1u);
  static Instruction none;
  return p.instructions.empty() ? none : p.instructions[0];
}

TEST(Parser, Dx9HeaderAfterComments) {
  Program p = compileOk("; comment\n// another\n\n/* block */\nvs_1_1\ndcl_position v0\nmov oPos, v0\n");
  EXPECT_EQ(p.dialect, Dialect::Dx9);
  ASSERT_EQ(p.declarations.size(), 1u);
  EXPECT_EQ(p.declarations[0].usage, InputUsage::Position);
}

TEST(Parser, Dx8Header) {
  Program p = compileOk("vs.1.1\nmov oPos, v0\n");
  EXPECT_EQ(p.dialect, Dialect::Dx8);
}

TEST(Parser, CaseInsensitiveEverything) {
  Program p = compileOk("VS_1_1\nDCL_POSITION V0\nMOV OPOS, V0.XYZW\nMov oD0.RGBA, -C3.W\n");
  ASSERT_EQ(p.instructions.size(), 2u);
  EXPECT_EQ(p.instructions[0].dst.file, RegisterFile::OutPos);
  EXPECT_EQ(p.instructions[1].dst.file, RegisterFile::OutColor);
  EXPECT_EQ(p.instructions[1].src[0].file, RegisterFile::Const);
  EXPECT_EQ(p.instructions[1].src[0].index, 3);
  EXPECT_TRUE(p.instructions[1].src[0].negate);
}

TEST(Parser, EveryInstructionAndMacroParses) {
  const char* src = R"(vs_1_1
dcl_position v0
def c0, 1, 2, 3, 4
add r0, v0, c0
sub r1, v0, c0
mul r2, v0, c0
mad r3, v0, c0, r0
min r4, v0, c0
max r5, v0, c0
mov r6, v0
dp3 r7, v0, c0
dp4 r8, v0, c0
sge r9, v0, c0
slt r10, v0, c0
rcp r11, v0.x
rsq r0, v0.y
exp r0, v0.z
expp r0, v0.w
log r0, v0.x
logp r0, v0.x
frc r0.xy, v0
lit r0, v0
dst r0, v0, c0
m4x4 r1, v0, c0
m4x3 r1.xyz, v0, c0
m3x4 r1, v0, c0
m3x3 r1.xyz, v0, c0
m3x2 r1.xy, v0, c0
nop
mov oPos, r1
)";
  Program p = compileOk(src);
  ASSERT_EQ(p.instructions.size(), 27u);
  std::vector<Opcode> want = {Opcode::Add, Opcode::Sub, Opcode::Mul, Opcode::Mad, Opcode::Min, Opcode::Max,
                              Opcode::Mov, Opcode::Dp3, Opcode::Dp4, Opcode::Sge, Opcode::Slt, Opcode::Rcp,
                              Opcode::Rsq, Opcode::Exp, Opcode::Expp, Opcode::Log, Opcode::Logp, Opcode::Frc,
                              Opcode::Lit, Opcode::Dst, Opcode::M4x4, Opcode::M4x3, Opcode::M3x4, Opcode::M3x3,
                              Opcode::M3x2, Opcode::Nop, Opcode::Mov};
  for (std::size_t i = 0; i < want.size(); ++i) EXPECT_EQ(p.instructions[i].opcode, want[i]) << i;
  EXPECT_EQ(p.instructions[3].sourceCount, 3u);
  EXPECT_EQ(p.instructions[25].sourceCount, 0u);
  // 17 one-slot ops + nop + final mov, exp 10, log 10, frc 3, matrices 4+3+4+3+2.
  EXPECT_EQ(p.slotCount, 19u + 10u + 10u + 3u + 16u);
}

TEST(Parser, DefLiteralForms) {
  Program p = compileOk("vs_1_1\ndef c7, 1, -0.5, .04f, 1e-3\ndef c8, +2., -.25, 0, 1.5e+1\n");
  ASSERT_EQ(p.defs.size(), 2u);
  EXPECT_EQ(p.defs[0].reg, 7);
  EXPECT_EQ(p.defs[0].value, (std::array<float, 4>{1.0f, -0.5f, 0.04f, 0.001f}));
  EXPECT_EQ(p.defs[1].value, (std::array<float, 4>{2.0f, -0.25f, 0.0f, 15.0f}));
}

TEST(Parser, DclUsagesAndIndices) {
  Program p = compileOk(R"(vs_1_1
dcl_position v0
dcl_blendweight v1
dcl_blendindices v2
dcl_normal v3
dcl_texcoord0 v4
dcl_color1 v5
dcl_position1 v15
dcl_psize v6
dcl_tangent v7
dcl_binormal v8
dcl_tessfactor v9
dcl_positiont v10
dcl_fog v11
dcl_depth v12
dcl_sample v13
dcl_texcoord7 v14
)");
  ASSERT_EQ(p.declarations.size(), 16u);
  EXPECT_EQ(p.declarations[4].usage, InputUsage::TexCoord);
  EXPECT_EQ(p.declarations[4].usageIndex, 0u);
  EXPECT_EQ(p.declarations[5].usage, InputUsage::Color);
  EXPECT_EQ(p.declarations[5].usageIndex, 1u);
  EXPECT_EQ(p.declarations[6].reg, 15);
  EXPECT_EQ(p.declarations[6].usageIndex, 1u);
  EXPECT_EQ(p.declarations[15].usageIndex, 7u);
}

TEST(Parser, SwizzleForms) {
  Program p = compileOk("vs_1_1\ndcl_position v0\nmov r0, v0.xzz\nmov r1, v0.w\nmov r2, v0\nmov r3, v0.bgra\nmov r4, v0.yx\n");
  using S = std::array<uint8_t, 4>;
  EXPECT_EQ(p.instructions[0].src[0].swizzle, (S{0, 2, 2, 2}));
  EXPECT_EQ(p.instructions[1].src[0].swizzle, (S{3, 3, 3, 3}));
  EXPECT_EQ(p.instructions[2].src[0].swizzle, (S{0, 1, 2, 3}));
  EXPECT_EQ(p.instructions[3].src[0].swizzle, (S{2, 1, 0, 3}));
  EXPECT_EQ(p.instructions[4].src[0].swizzle, (S{1, 0, 0, 0}));
}

TEST(Parser, WriteMasks) {
  Program p = compileOk("vs_1_1\ndcl_position v0\nmov r0.xw, v0\nmov r0.y, v0\nmov r0.rgb, v0\nmov r1, v0\n");
  EXPECT_EQ(p.instructions[0].dst.mask, kMaskX | kMaskW);
  EXPECT_TRUE(p.instructions[0].dst.explicitMask);
  EXPECT_EQ(p.instructions[1].dst.mask, kMaskY);
  EXPECT_EQ(p.instructions[2].dst.mask, kMaskX | kMaskY | kMaskZ);
  EXPECT_EQ(p.instructions[3].dst.mask, kMaskAll);
  EXPECT_FALSE(p.instructions[3].dst.explicitMask);
}

TEST(Parser, MatrixDefaultMasks) {
  Program p = compileOk("vs_1_1\ndcl_position v0\nm4x3 r0, v0, c0\nm3x3 r1, v0, c0\nm3x2 r2, v0, c0\nm4x4 r3, v0, c0\n");
  EXPECT_EQ(p.instructions[0].dst.mask, 0x7);
  EXPECT_EQ(p.instructions[1].dst.mask, 0x7);
  EXPECT_EQ(p.instructions[2].dst.mask, 0x3);
  EXPECT_EQ(p.instructions[3].dst.mask, 0xF);
}

struct IndexCase {
  const char* operand;
  int32_t index;
  bool relative;
};

class ParserIndexForms : public ::testing::TestWithParam<IndexCase> {};

TEST_P(ParserIndexForms, ResolvesBaseAndRelativeFlag) {
  std::string src = std::string("vs_1_1\ndcl_position v0\nmov a0.x, v0.x\nmov r0, ") + GetParam().operand + "\n";
  Program p = compileOk(src);
  ASSERT_EQ(p.instructions.size(), 2u);
  const SourceOperand& s = p.instructions[1].src[0];
  EXPECT_EQ(s.file, RegisterFile::Const);
  EXPECT_EQ(s.index, GetParam().index);
  EXPECT_EQ(s.relative.present, GetParam().relative);
}

INSTANTIATE_TEST_SUITE_P(AllDocumentedForms, ParserIndexForms,
                         ::testing::Values(IndexCase{"c[a0.x + 9]", 9, true}, IndexCase{"c[9 + a0.x]", 9, true},
                                           IndexCase{"c9[a0.x]", 9, true}, IndexCase{"c0[a0.x]", 0, true},
                                           IndexCase{"c[2 + a0.x + 12]", 14, true}, IndexCase{"c[a0.x]", 0, true},
                                           IndexCase{"c4[2]", 6, false}, IndexCase{"c[2 + 10]", 12, false},
                                           IndexCase{"c[(4 + 4) * 2 + a0.x]", 16, true},
                                           IndexCase{"c[a0.x + 9].xyz", 9, true}, IndexCase{"c7", 7, false}));

TEST(Parser, MacroConstantsInsideBrackets) {
  Program p = compileOk("#define BONES 9\n#define WVP (1 + 1)\nvs_1_1\ndcl_position v0\nmov a0.x, v0.x\nm4x4 r0, v0, c[a0.x + BONES]\nm4x4 oPos, r0, c[WVP]\n");
  EXPECT_EQ(p.instructions[1].src[1].index, 9);
  EXPECT_TRUE(p.instructions[1].src[1].relative.present);
  EXPECT_EQ(p.instructions[2].src[1].index, 2);
}

TEST(Parser, CrLfLineEndingsTabsAndByteOrderMark) {
  Program p = compileOk("\xEF\xBB\xBFvs_1_1\r\n\tdcl_position v0\r\n\tmov\toPos,\tv0 ; done\r\n");
  ASSERT_EQ(p.instructions.size(), 1u);
  EXPECT_EQ(p.instructions[0].location.line, 3u);
  EXPECT_EQ(p.instructions[0].location.column, 2u);
}

TEST(Parser, TrailingSemicolonAfterInstruction) {
  Program p = compileOk("vs_1_1;\ndcl_position v0;\nmov oPos, v0;\n");
  EXPECT_EQ(p.instructions.size(), 1u);
}

TEST(Parser, OutputRegisters) {
  Program p = compileOk(
      "vs.1.1\nmov oPos, v0\nmov oD0, v0\nmov oD1, v0\nmov oT0, v0\nmov oT7, v0\nmov oFog.x, v0\nmov oPts.x, v0\n");
  std::vector<RegisterFile> files;
  for (const auto& i : p.instructions) files.push_back(i.dst.file);
  EXPECT_EQ(files, (std::vector<RegisterFile>{RegisterFile::OutPos, RegisterFile::OutColor, RegisterFile::OutColor,
                                              RegisterFile::OutTexcoord, RegisterFile::OutTexcoord,
                                              RegisterFile::OutFog, RegisterFile::OutPointSize}));
  EXPECT_EQ(p.instructions[4].dst.index, 7);
  EXPECT_EQ(p.instructions[2].dst.index, 1);
}

TEST(Parser, OperandLocationsPointAtTheOperand) {
  Program p = compileOk("vs_1_1\ndcl_position v0\n  add r0, v0, -c3\n");
  const Instruction& i = only(p);
  EXPECT_EQ(i.location.line, 3u);
  EXPECT_EQ(i.location.column, 3u);
  EXPECT_EQ(i.dst.location.column, 7u);
  EXPECT_EQ(i.src[0].location.column, 11u);
  EXPECT_EQ(i.src[1].location.column, 15u);
}

TEST(Parser, SyntaxErrorsAreReportedAndParsingContinues) {
  CompileResult r = compileText("vs_1_1\nmov r0,\nmov r0 v0\nmov r0, [v0]\nmov r0, v0.\nmov r0, v0.q\nadd r0, v0, 1.5\nmov 1, v0\n");
  EXPECT_DIAG(r, Error, 2, 0, "expected an operand");
  EXPECT_DIAG(r, Error, 3, 8, "expected ',' or end of line");
  EXPECT_DIAG(r, Error, 4, 9, "expected an operand, found '['");
  EXPECT_DIAG(r, Error, 5, 0, "expected swizzle or write mask letters");
  EXPECT_DIAG(r, Error, 6, 11, "invalid swizzle '.q'");
  EXPECT_DIAG(r, Error, 7, 13, "expected a source register, found a number");
  EXPECT_DIAG(r, Error, 8, 5, "expected a destination register, found a number");
}

TEST(Parser, IndexExpressionErrors) {
  CompileResult r = compileText(
      "vs_1_1\ndcl_position v0\nmov a0.x, v0.x\nmov r0, c[a0.x + a0.x]\nmov r0, c[3 - a0.x]\nmov r0, c[r0.x]\nmov r0, c[1.5]\nmov r0, c\nmov r0, c[2 * a0.x]\nmov r0, c[a0.xy]\n");
  EXPECT_DIAG(r, Error, 4, 0, "only one a0.x term");
  EXPECT_DIAG(r, Error, 5, 0, "cannot be subtracted");
  EXPECT_DIAG(r, Error, 6, 11, "only a0.x can index");
  EXPECT_DIAG(r, Error, 7, 11, "must be an integer");
  EXPECT_DIAG(r, Error, 8, 9, "needs an index");
  EXPECT_DIAG(r, Error, 9, 0, "cannot be scaled");
  EXPECT_DIAG(r, Error, 10, 0, "a0 takes a single component");
}

TEST(Parser, DclAndDefSyntaxErrors) {
  CompileResult r = compileText("vs_1_1\ndcl v0\ndcl_bogus v1\ndcl_texcoord16 v2\ndcl_position r0\ndef c0, 1, 2, 3\ndef r0, 1, 2, 3, 4\ndef c1, 1, 2, 3, r0\n");
  EXPECT_DIAG(r, Error, 2, 1, "dcl needs a usage");
  EXPECT_DIAG(r, Error, 3, 1, "unknown dcl usage 'bogus'");
  EXPECT_DIAG(r, Error, 4, 1, "usage index must be 0..15");
  EXPECT_DIAG(r, Error, 5, 14, "dcl expects an input register");
  EXPECT_DIAG(r, Error, 6, 1, "def expects 5 operands");
  EXPECT_DIAG(r, Error, 7, 5, "def expects a constant register");
  EXPECT_DIAG(r, Error, 8, 18, "def expects a number");
}

}  // namespace
}  // namespace vs11
