#include <gtest/gtest.h>

#include "test_util.hpp"

namespace vs11 {
namespace {

using test::compileText;

// Each test: one error kind, checked for line, column and a message fragment.

TEST(Validator, UnknownOpcode) {
  auto r = compileText("vs_1_1\n  frob r0, v0\n");
  EXPECT_DIAG(r, Error, 2, 3, "unknown instruction 'frob'");
}

TEST(Validator, WrongOperandCount) {
  auto r = compileText("vs_1_1\ndcl_position v0\nadd r0, v0\nnop r0\n");
  EXPECT_DIAG(r, Error, 3, 1, "'add' expects 3 operands, got 2");
  EXPECT_DIAG(r, Error, 4, 1, "'nop' expects 0 operands, got 1");
}

TEST(Validator, WrongOperandKind) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r0, 2.0\n");
  EXPECT_DIAG(r, Error, 3, 9, "expected a source register, found a number");
}

TEST(Validator, RegisterIndexOutOfRange) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r12, v0\nmov r0, c96\nmov oT8, v0\nmov oD2, v0\nmov r1, v16\n");
  EXPECT_DIAG(r, Error, 3, 5, "register r12 is out of range (r0..r11)");
  EXPECT_DIAG(r, Error, 4, 9, "register c96 is out of range (c0..c95)");
  EXPECT_DIAG(r, Error, 5, 5, "register oT8 is out of range (oT0..oT7)");
  EXPECT_DIAG(r, Error, 6, 5, "register oD2 is out of range (oD0..oD1)");
  EXPECT_DIAG(r, Error, 7, 9, "register v16 is out of range (v0..v15)");
}

TEST(Validator, ConstantCountIsConfigurable) {
  CompileOptions o;
  o.constantCount = 256;
  auto ok = compileText("vs_1_1\nmov r0, c255\nmov oPos, r0\n", o);
  EXPECT_TRUE(ok.ok()) << ok.formatted();
  auto bad = compileText("vs_1_1\nmov r0, c256\n", o);
  EXPECT_DIAG(bad, Error, 2, 9, "c256 is out of range (c0..c255)");
}

TEST(Validator, RelativeBaseOutOfRange) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov a0.x, v0.x\nmov r0, c[a0.x + 96]\n");
  EXPECT_DIAG(r, Error, 4, 9, "relative base c[a0.x + 96] is out of range");
}

TEST(Validator, MatrixRowsOutOfRange) {
  auto r = compileText("vs_1_1\ndcl_position v0\nm4x4 r0, v0, c93\n");
  EXPECT_DIAG(r, Error, 3, 14, "register c93 (with the 4 rows it reads) is out of range");
}

TEST(Validator, WritingReadOnlyRegister) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov v0, c0\nmov c1, v0\n");
  EXPECT_DIAG(r, Error, 3, 5, "cannot write to input register v0");
  EXPECT_DIAG(r, Error, 4, 5, "cannot write to constant register c1");
}

TEST(Validator, ReadingWriteOnlyRegister) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov oPos, v0\nmov r0, oPos\nmov r1, oD0\nmov a0.x, v0.x\nmov r2, a0.x\n");
  EXPECT_DIAG(r, Error, 4, 9, "cannot read output register oPos");
  EXPECT_DIAG(r, Error, 5, 9, "cannot read output register oD0");
  EXPECT_DIAG(r, Error, 7, 9, "a0 cannot be read directly");
}

TEST(Validator, TwoDistinctConstantRegisters) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmad r0, v0, c1, c2\nadd r1, c3, c3.x\nmov a0.x, v0.x\nadd r2, c[a0.x + 3], c3\n");
  EXPECT_DIAG(r, Error, 3, 17, "only one constant register; 'mad' reads c1 and c2");
  EXPECT_DIAG(r, Error, 6, 22, "reads c[a0.x + 3] and c3");
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 4, 0, "constant")) << r.formatted();
}

TEST(Validator, TwoDistinctInputRegisters) {
  auto r = compileText("vs_1_1\ndcl_position v0\ndcl_normal v1\nadd r0, v0, v1\nmul r1, v0.x, v0\n");
  EXPECT_DIAG(r, Error, 4, 13, "only one input register; 'add' reads v0 and v1");
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 5, 0, "input")) << r.formatted();
}

TEST(Validator, UnorderedOrRepeatedWriteMask) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r0.yx, v0\nmov r1.xx, v0\n");
  EXPECT_DIAG(r, Error, 3, 7, "write mask '.yx' must list components in xyzw order");
  EXPECT_DIAG(r, Error, 4, 7, "write mask '.xx'");
}

TEST(Validator, SourceModifiersOtherThanNegation) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r0, v0_abs\nmov r1, v0_bias.x\nmov r2, v0_x2\n");
  EXPECT_DIAG(r, Error, 3, 11, "source modifier '_abs' is not supported in vs_1_1");
  EXPECT_DIAG(r, Error, 4, 11, "'_bias'");
  EXPECT_DIAG(r, Error, 5, 11, "'_x2'");
}

TEST(Validator, InstructionAndDestinationModifiers) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov_sat r0, v0\nmov r1_sat, v0\n");
  EXPECT_DIAG(r, Error, 3, 1, "instruction modifier '_sat' is not supported");
  EXPECT_DIAG(r, Error, 4, 7, "destination modifier '_sat'");
}

TEST(Validator, DestinationNegatedOrIndexed) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov -r0, v0\nmov r0[1], v0\n");
  EXPECT_DIAG(r, Error, 3, 5, "cannot be negated");
  EXPECT_DIAG(r, Error, 4, 5, "cannot be indexed");
}

TEST(Validator, AddressComponentOtherThanX) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov a0.y, v0.x\nmov a0.x, v0.x\nmov r0, c[a0.y + 1]\nmov a0, v0.x\n");
  EXPECT_DIAG(r, Error, 3, 7, "a0 has only an .x component in vs_1_1; write a0.x");
  EXPECT_DIAG(r, Error, 5, 11, "a0 has only an .x component in vs_1_1; use a0.x");
  EXPECT_DIAG(r, Error, 6, 5, "write a0.x");
}

TEST(Validator, AddressWrittenByNonMov) {
  auto r = compileText("vs_1_1\ndcl_position v0\nadd a0.x, v0.x, v0.y\n");
  EXPECT_DIAG(r, Error, 3, 5, "only mov can write a0");
}

TEST(Validator, RelativeAddressingOnNonConstant) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov a0.x, v0.x\nmov r0, v[a0.x]\nmov r1, r0[a0.x + 1]\n");
  EXPECT_DIAG(r, Error, 4, 9, "relative addressing is only allowed on constant registers");
  EXPECT_DIAG(r, Error, 5, 9, "relative addressing is only allowed on constant registers");
}

TEST(Validator, AbsoluteIndexOnNonConstant) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r0, v0[1]\n");
  EXPECT_DIAG(r, Error, 3, 9, "only constant registers can be indexed");
}

TEST(Validator, MatrixDestinationEqualsFirstSource) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r0, v0\nm4x4 r0, r0, c4\nm3x3 r1.xyz, r0, c4\n");
  EXPECT_DIAG(r, Error, 4, 6, "the destination of 'm4x4' must not be its first source (r0)");
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 5, 0, "destination")) << r.formatted();
}

TEST(Validator, MatrixSecondSourceSwizzleOrNegation) {
  auto r = compileText("vs_1_1\ndcl_position v0\nm4x4 r0, v0, c4.yxzw\nm4x4 r1, v0, -c4\nm4x4 r2, v0, c4.xyzw\n");
  EXPECT_DIAG(r, Error, 3, 14, "src1 of 'm4x4' takes no swizzle or negation");
  EXPECT_DIAG(r, Error, 4, 14, "src1 of 'm4x4' takes no swizzle or negation");
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 5, 0, "src1")) << r.formatted();
}

TEST(Validator, MatrixWriteMask) {
  auto r = compileText("vs_1_1\ndcl_position v0\nm4x3 r0.xy, v0, c4\nm3x2 r1.xyz, v0, c4\nm4x4 r2.xyz, v0, c4\nm4x3 r3.xyz, v0, c4\n");
  EXPECT_DIAG(r, Error, 3, 8, "'m4x3' writes .xyz: its write mask must be .xyz or omitted");
  EXPECT_DIAG(r, Error, 4, 8, "'m3x2' writes .xy");
  EXPECT_DIAG(r, Error, 5, 8, "'m4x4' writes .xyzw");
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 6, 0, "writes")) << r.formatted();
}

TEST(Validator, FrcMaskRule) {
  auto r = compileText("vs_1_1\ndcl_position v0\nfrc r0, v0\nfrc r1.x, v0\nfrc r2.xyz, v0\nfrc r3.y, v0\nfrc r4.xy, v0\n");
  EXPECT_DIAG(r, Error, 3, 5, "frc in vs_1_1 needs a write mask of .y or .xy");
  EXPECT_DIAG(r, Error, 4, 7, "frc in vs_1_1 needs a write mask");
  EXPECT_DIAG(r, Error, 5, 7, "frc in vs_1_1 needs a write mask");
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 6, 0, "frc")) << r.formatted();
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 7, 0, "frc")) << r.formatted();
}

TEST(Validator, TooManyInstructionSlots) {
  std::string src = "vs_1_1\ndcl_position v0\nmov r0, v0\n";
  for (int i = 0; i < 12; ++i) src += "exp r0, v0.x\n";  // 1 + 120 slots
  src += "m4x4 oPos, v0, c0\n";                          // +4 = 125
  src += "m4x4 r1, v0, c0\n";                            // +4 = 129 (line 17)
  auto r = compileText(src);
  EXPECT_DIAG(r, Error, 17, 1, "program uses 129 instruction slots; vs_1_1 allows at most 128");
  EXPECT_EQ(test::countSeverity(r, Severity::Error), 1u) << r.formatted();
}

TEST(Validator, ExactlyMaxSlotsIsAccepted) {
  std::string src = "vs_1_1\ndcl_position v0\n";
  for (int i = 0; i < 127; ++i) src += "mov r0, v0\n";
  src += "mov oPos, r0\n";
  auto r = compileText(src);
  EXPECT_TRUE(r.ok()) << r.formatted();
  EXPECT_EQ(r.program.slotCount, 128u);
}

TEST(Validator, DclAfterInstruction) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov oPos, v0\ndcl_normal v1\n");
  EXPECT_DIAG(r, Error, 4, 1, "dcl must come before the first instruction");
}

TEST(Validator, DuplicateDcl) {
  auto r = compileText("vs_1_1\ndcl_position v0\ndcl_normal v0\ndcl_position v1\n");
  EXPECT_DIAG(r, Error, 3, 1, "v0 is declared twice");
  EXPECT_DIAG(r, Error, 4, 1, "dcl_position0 is already declared for v0");
}

TEST(Validator, DclWithoutAttributeLocation) {
  auto r = compileText("vs_1_1\ndcl_texcoord9 v0\n");
  EXPECT_DIAG(r, Error, 2, 1, "dcl_texcoord9 has no vertex attribute location");
}

TEST(Validator, MissingVersionHeader) {
  auto r = compileText("; only a comment\nmov oPos, v0\n");
  EXPECT_DIAG(r, Error, 2, 1, "missing version header");
  auto empty = compileText("");
  EXPECT_DIAG(empty, Error, 0, 0, "missing version header");
}

TEST(Validator, UnknownVersionHeader) {
  auto r = compileText("vs_2_0\nmov oPos, v0\n");
  EXPECT_DIAG(r, Error, 1, 1, "unsupported shader version 'vs_2_0'");
  auto ps = compileText("ps.1.4\n");
  EXPECT_DIAG(ps, Error, 1, 1, "unsupported shader version 'ps.1.4'");
}

TEST(Validator, TokensAfterVersionHeader) {
  auto r = compileText("vs_1_1 mov r0, v0\n");
  EXPECT_DIAG(r, Error, 1, 8, "unexpected 'mov' after the version header");
  EXPECT_EQ(r.program.dialect, Dialect::Dx9);
  auto dx8 = compileText("vs.1.1 x\nmov oPos, v0\n");
  EXPECT_DIAG(dx8, Error, 1, 8, "unexpected 'x' after the version header");
  EXPECT_EQ(dx8.program.dialect, Dialect::Dx8);
}

TEST(Validator, DuplicateVersionHeader) {
  auto r = compileText("vs_1_1\nvs_1_1\n");
  EXPECT_DIAG(r, Error, 2, 1, "duplicate version header");
}

TEST(Validator, UninitialisedTempIsErrorInDx9) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r0.xy, v0\nadd r1, r0.xyyy, v0\nadd r2, r0, v0\n");
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 4, 0, "uninitialized")) << r.formatted();
  EXPECT_DIAG(r, Error, 5, 9, "reading uninitialized temporary register r0.zw");
}

TEST(Validator, UninitialisedTempIsWarningInDx8) {
  auto r = compileText("vs.1.1\nadd oPos, r3, v0\n");
  EXPECT_DIAG(r, Warning, 2, 11, "reading uninitialized temporary register r3.xyzw");
  EXPECT_TRUE(r.ok()) << r.formatted();
}

TEST(Validator, UninitialisedCheckUsesComponentsActuallyRead) {
  // dp3 reads .xyz; rcp reads one component; the written .xyz suffices.
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r0.xyz, v0\ndp3 r1, r0, r0\nrcp r2, r0.z\nmov oPos, v0\n");
  EXPECT_TRUE(r.ok()) << r.formatted();
}

TEST(Validator, UndeclaredInputIsErrorInDx9) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov oPos, v0\nmov oD0, v3\n");
  EXPECT_DIAG(r, Error, 4, 10, "input register v3 is read but not declared");
}

TEST(Validator, UndeclaredInputInDx8) {
  auto none = compileText("vs.1.1\nmov oPos, v0\nmov oD0, v5\n");
  EXPECT_TRUE(none.ok());
  EXPECT_EQ(none.diagnostics.size(), 0u) << none.formatted();
  auto some = compileText("vs.1.1\ndcl_position v0\nmov oPos, v0\nmov oD0, v5\n");
  EXPECT_DIAG(some, Warning, 2, 1, "dcl is not part of the DX8");
  EXPECT_DIAG(some, Warning, 4, 10, "input register v5 is read but not declared");
  EXPECT_TRUE(some.ok());
}

TEST(Validator, AddressReadBeforeWritten) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r0, c[a0.x + 4]\nmov a0.x, v0.x\nmov oPos, c[a0.x + 4]\n");
  EXPECT_DIAG(r, Error, 3, 11, "a0.x is read before it is written");
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 5, 0, "before it is written")) << r.formatted();
  auto dx8 = compileText("vs.1.1\nmov oPos, c[a0.x + 4]\n");
  EXPECT_DIAG(dx8, Warning, 2, 13, "a0.x is read before it is written");
}

TEST(Validator, FogMaskInDx9) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov oFog.x, v0.x\nmov oFog, v0.x\nmov oPts.x, v0.x\n");
  EXPECT_DIAG(r, Error, 3, 9, "oFog is scalar and takes no write mask in vs_1_1");
  EXPECT_FALSE(test::hasDiag(r, Severity::Error, 4, 0, "oFog")) << r.formatted();
  EXPECT_DIAG(r, Error, 5, 9, "oPts is scalar and takes no write mask");
}

TEST(Validator, FogMaskInDx8) {
  auto ok = compileText("vs.1.1\nmov oPos, v0\nmov oFog.x, v0.x\n");
  EXPECT_TRUE(ok.ok()) << ok.formatted();
  auto bad = compileText("vs.1.1\nmov oPos, v0\nmov oFog.y, v0.x\n");
  EXPECT_DIAG(bad, Error, 3, 9, "oFog is scalar: only its .x component can be written");
}

TEST(Validator, ScalarWithoutReplicateSwizzleWarns) {
  auto r = compileText("vs_1_1\ndcl_position v0\nrcp r0, v0\nrsq r1, v0.yx\nexp r2, v0.w\nmov oPos, v0\n");
  EXPECT_DIAG(r, Warning, 3, 9, "'rcp' reads one component; without a replicate swizzle (.x, .y, .z or .w) it uses .x");
  EXPECT_DIAG(r, Warning, 4, 9, "it uses .y");
  EXPECT_FALSE(test::hasDiag(r, Severity::Warning, 5, 0, "replicate")) << r.formatted();
  EXPECT_TRUE(r.ok());
}

TEST(Validator, DefErrors) {
  auto r = compileText("vs_1_1\ndef c96, 0, 0, 0, 0\ndef c1, 0, 0, 0, 0\ndef c1, 1, 1, 1, 1\n");
  EXPECT_DIAG(r, Error, 2, 5, "register c96 is out of range");
  EXPECT_DIAG(r, Error, 4, 5, "c1 is defined twice");
}

TEST(Validator, UnwrittenPositionWarns) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov oPos.xy, v0\n");
  EXPECT_DIAG(r, Warning, 3, 1, "oPos.zw is never written");
  EXPECT_TRUE(r.ok());
}

TEST(Validator, NeverWrittenPositionWarns) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov oD0, v0\n");
  EXPECT_DIAG(r, Warning, 3, 1, "oPos is never written");
}

TEST(Validator, DiagnosticsAreSortedByPosition) {
  auto r = compileText("vs_1_1\nmov r0, r5\nfoo\nmov r1, v0_abs\n");
  ASSERT_GE(r.diagnostics.size(), 3u) << r.formatted();
  for (std::size_t i = 1; i < r.diagnostics.size(); ++i)
    EXPECT_LE(r.diagnostics[i - 1].line, r.diagnostics[i].line) << r.formatted();
}

TEST(Validator, AllErrorsOfAFileAreReported) {
  auto r = compileText("vs_1_1\nfoo\nbar\nmov r0, v99\nmov r12, c0\nadd r0.yx, c0, c0\n");
  EXPECT_DIAG(r, Error, 2, 1, "unknown instruction 'foo'");
  EXPECT_DIAG(r, Error, 3, 1, "unknown instruction 'bar'");
  EXPECT_DIAG(r, Error, 4, 9, "v99");
  EXPECT_DIAG(r, Error, 5, 5, "r12");
  EXPECT_DIAG(r, Error, 6, 7, "write mask");
}

TEST(Validator, ErrorLimitStopsRecording) {
  std::string src = "vs_1_1\n";
  for (int i = 0; i < 150; ++i) src += "frob\n";
  auto r = compileText(src);
  EXPECT_EQ(test::countSeverity(r, Severity::Error), 100u);
  EXPECT_TRUE(r.diagnostics.back().message.find("too many errors") != std::string::npos);
  CompileOptions o;
  o.errorLimit = 5;
  auto few = compileText(src, o);
  EXPECT_EQ(test::countSeverity(few, Severity::Error), 5u);
}

TEST(Validator, MessagesKeepD3DSpellings) {
  auto r = compileText("vs_1_1\ndcl_position v0\nmov r0, OPOS\nmov r0, od1\n");
  EXPECT_DIAG(r, Error, 3, 0, "oPos");
  EXPECT_DIAG(r, Error, 4, 0, "oD1");
}

}  // namespace
}  // namespace vs11
