#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_util.hpp"
#include "vs11/disassembler.hpp"

namespace vs11 {
namespace {

// Compare programs ignoring source positions.
void expectSameProgram(const Program& a, const Program& b) {
  EXPECT_EQ(a.dialect, b.dialect);
  EXPECT_EQ(a.slotCount, b.slotCount);
  ASSERT_EQ(a.declarations.size(), b.declarations.size());
  for (std::size_t i = 0; i < a.declarations.size(); ++i) {
    EXPECT_EQ(a.declarations[i].usage, b.declarations[i].usage);
    EXPECT_EQ(a.declarations[i].usageIndex, b.declarations[i].usageIndex);
    EXPECT_EQ(a.declarations[i].reg, b.declarations[i].reg);
  }
  ASSERT_EQ(a.defs.size(), b.defs.size());
  for (std::size_t i = 0; i < a.defs.size(); ++i) {
    EXPECT_EQ(a.defs[i].reg, b.defs[i].reg);
    EXPECT_EQ(a.defs[i].value, b.defs[i].value);
  }
  ASSERT_EQ(a.instructions.size(), b.instructions.size());
  for (std::size_t i = 0; i < a.instructions.size(); ++i) {
    const Instruction& x = a.instructions[i];
    const Instruction& y = b.instructions[i];
    SCOPED_TRACE(instructionText(x));
    EXPECT_EQ(x.opcode, y.opcode);
    EXPECT_EQ(x.sourceCount, y.sourceCount);
    EXPECT_EQ(x.dst.file, y.dst.file);
    EXPECT_EQ(x.dst.index, y.dst.index);
    EXPECT_EQ(x.dst.mask, y.dst.mask);
    for (unsigned s = 0; s < x.sourceCount; ++s) {
      EXPECT_EQ(x.src[s].file, y.src[s].file);
      EXPECT_EQ(x.src[s].index, y.src[s].index);
      EXPECT_EQ(x.src[s].relative.present, y.src[s].relative.present);
      EXPECT_EQ(x.src[s].swizzle, y.src[s].swizzle);
      EXPECT_EQ(x.src[s].negate, y.src[s].negate);
    }
  }
}

TEST(Disassembler, InstructionText) {
  Program p = test::compileOk(
      "vs_1_1\ndcl_position v0\nmov a0.x, v0.x\nMAD r0.xz, -c[9 + a0.x].wzyx, v0.xyy, v0\nm4x4 oPos, v0, c10\nmov oFog, v0.y\nmov r1, c4[2]\n");
  EXPECT_EQ(instructionText(p.instructions[0]), "mov a0.x, v0.x");
  EXPECT_EQ(instructionText(p.instructions[1]), "mad r0.xz, -c[a0.x + 9].wzyx, v0.xy, v0");
  EXPECT_EQ(instructionText(p.instructions[2]), "m4x4 oPos, v0, c10");
  EXPECT_EQ(instructionText(p.instructions[3]), "mov oFog, v0.y");
  EXPECT_EQ(instructionText(p.instructions[4]), "mov r1, c6");
}

TEST(Disassembler, RoundTripsTheSkinningShaders) {
  for (const char* name : {"skin2_dx8", "skin2_dx9"}) {
    std::string path = std::string(SKINVIEW_SOURCE_DIR) + "/tests/vs11/data/" + name + ".vsh";
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    CompileOptions o;
    o.fileName = path;
    CompileResult first = compile(text.str(), o);
    ASSERT_TRUE(first.ok()) << first.formatted();
    std::string printed = programText(first.program);
    CompileResult second = test::compileText(printed);
    ASSERT_TRUE(second.ok()) << second.formatted() << printed;
    expectSameProgram(first.program, second.program);
    EXPECT_EQ(programText(second.program), printed);
  }
}

TEST(Disassembler, RoundTripsEveryOperandForm) {
  const char* src = R"(vs_1_1
dcl_position v0
dcl_texcoord3 v9
def c0, 1, -0.5, 0.04, 0.001
mov a0.x, v0.x
add r0.xw, -v0.zyxw, c[a0.x + 2].w
mov r1, c7.yx
frc r2.y, v0
m3x2 r3, v0, c[a0.x]
mov r4, v9.xyzz
rcp r5.z, -c1.w
mov oT3.zw, r4
mov oPos, r0.x
)";
  Program a = test::compileOk(src);
  Program b = test::compileOk(programText(a));
  expectSameProgram(a, b);
}

}  // namespace
}  // namespace vs11
