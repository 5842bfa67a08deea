// Garbage in must give diagnostics, never a crash or a hang; the interpreter must stay
// memory-safe even on programs that failed validation.
#include <gtest/gtest.h>

#include <random>

#include "test_util.hpp"

namespace vs11 {
namespace {

TEST(Robustness, RandomTokenSoup) {
  const std::vector<std::string> pieces = {
      "vs_1_1", "vs.1.1", "mov", "add", "m4x4", "m3x2", "frc", "lit", "rcp", "def", "dcl_position", "dcl_", "r0", "r11",
      "r12", "v0", "v15", "v99", "c0", "c95", "c[", "]", "[", "a0.x", "a0", ".", ".x", ".xyzw", ".yx", ".q", ",", "-", "+",
      "1", "-2.5", ".5f", "1e-3", "oPos", "oD0", "oT7", "oFog", "oPts", "_sat", "_abs", "(", ")", "*", "\n", "\n", "\n",
      ";", "//", "/*", "*/", "#define X", "#if", "#endif", "#else", "#include", "\"x.h\"", "X", "\\\n", "@", "\t"};
  std::mt19937 rng(12345);
  std::uniform_int_distribution<std::size_t> pick(0, pieces.size() - 1);
  std::uniform_int_distribution<int> len(1, 200);
  MemoryIncludeResolver files;
  files.add("x.h", "#include \"x.h\"\nmov r0, v0\n");
  for (int iter = 0; iter < 400; ++iter) {
    std::string src;
    int n = len(rng);
    for (int i = 0; i < n; ++i) src += pieces[pick(rng)] + (i % 3 == 0 ? " " : "");
    CompileOptions o;
    o.resolver = &files;
    CompileResult r = compile(src, o);
    std::vector<Vec4> in(3, Vec4{1, 2, 3, 4});
    std::vector<Vec4> c(5, Vec4{1, 1, 1, 1});
    (void)runVertex(r.program, {in, c});  // must not crash whatever was parsed
    (void)r.formatted();
  }
  SUCCEED();
}

TEST(Robustness, InterpreterToleratesInvalidRegisterNumbers) {
  Program p;
  Instruction i;
  i.opcode = Opcode::Mov;
  i.sourceCount = 1;
  i.dst = {RegisterFile::Temp, 400, kMaskAll, false, {}, {}};
  i.src[0].file = RegisterFile::Const;
  i.src[0].index = -7;
  p.instructions.push_back(i);
  i.dst = {RegisterFile::OutTexcoord, 9, kMaskAll, false, {}, {}};
  i.src[0].file = RegisterFile::Input;
  i.src[0].index = 77;
  p.instructions.push_back(i);
  i.opcode = Opcode::M4x4;
  i.sourceCount = 2;
  i.dst = {RegisterFile::OutPos, 0, kMaskAll, false, {}, {}};
  i.src[1].file = RegisterFile::Const;
  i.src[1].index = 2147483600;
  p.instructions.push_back(i);
  VertexOutputs o = runVertex(p, {});
  test::expectVec(o.pos, {0, 0, 0, 0});
}

TEST(Robustness, DeepButLegalIncludeChain) {
  MemoryIncludeResolver files;
  for (int i = 0; i < 30; ++i) files.add("f" + std::to_string(i) + ".h", "#include \"f" + std::to_string(i + 1) + ".h\"\n");
  files.add("f30.h", "mov oPos, v0\n");
  CompileOptions o;
  o.resolver = &files;
  o.fileName = "main.vsh";
  CompileResult r = compile("vs.1.1\n#include \"f0.h\"\n", o);  // depth 32 including main
  EXPECT_TRUE(r.ok()) << r.formatted();
  files.add("f30.h", "#include \"f31.h\"\n");
  files.add("f31.h", "mov oPos, v0\n");
  CompileResult deep = compile("vs.1.1\n#include \"f0.h\"\n", o);
  EXPECT_DIAG(deep, Error, 0, 0, "#include nested too deeply (limit 32)");
}

}  // namespace
}  // namespace vs11
