#include <gtest/gtest.h>

#include <cfloat>
#include <cmath>

#include "test_util.hpp"

namespace vs11 {
namespace {

using test::expectVec;

// Compiles a vs_1_1 body (v0..v2 declared) and runs it for one vertex.
VertexOutputs eval(const std::string& body, std::vector<Vec4> inputs = {}, std::vector<Vec4> constants = {},
                   const char* header = "vs_1_1\ndcl_position v0\ndcl_normal v1\ndcl_texcoord0 v2\n") {
  Program p = test::compileOk(std::string(header) + body);
  return test::runWith(p, std::move(inputs), std::move(constants));
}
Vec4 t0(const std::string& body, std::vector<Vec4> inputs = {}, std::vector<Vec4> constants = {}) {
  return eval(body, std::move(inputs), std::move(constants)).t[0];
}

TEST(Interpreter, AddressConversionFloors) {
  EXPECT_EQ(addressFromFloat(-0.4f), -1);
  EXPECT_EQ(addressFromFloat(-1.6f), -2);
  EXPECT_EQ(addressFromFloat(2.999f), 2);
  EXPECT_EQ(addressFromFloat(3.0f), 3);
  EXPECT_EQ(addressFromFloat(0.0f), 0);
  EXPECT_EQ(addressFromFloat(-0.0f), 0);
  EXPECT_EQ(addressFromFloat(1e20f), INT32_MAX);
  EXPECT_EQ(addressFromFloat(-1e20f), INT32_MIN);
  EXPECT_EQ(addressFromFloat(NAN), INT32_MIN);
}

TEST(Interpreter, MovToAddressFloorsInRelativeReads) {
  std::vector<Vec4> c(8);
  for (unsigned i = 0; i < 8; ++i) c[i] = {float(i), 0, 0, 0};
  // a0 = floor(2.999) = 2 -> c[2 + 3] = c5 ; a0 = floor(-0.4) = -1 -> c[-1 + 3] = c2.
  EXPECT_EQ(t0("mov a0.x, v0.x\nmov oT0, c[a0.x + 3]\n", {{2.999f, 0, 0, 1}}, c).x, 5.0f);
  EXPECT_EQ(t0("mov a0.x, v0.x\nmov oT0, c[a0.x + 3]\n", {{-0.4f, 0, 0, 1}}, c).x, 2.0f);
  EXPECT_EQ(t0("mov a0.x, v0.x\nmov oT0, c[a0.x + 3]\n", {{-1.6f, 0, 0, 1}}, c).x, 1.0f);
}

TEST(Interpreter, RelativeReadOutsideConstantFileIsZero) {
  std::vector<Vec4> c(96, Vec4{7, 7, 7, 7});
  expectVec(t0("mov a0.x, v0.x\nmov oT0, c[a0.x + 2]\n", {{-3.0f, 0, 0, 1}}, c), {0, 0, 0, 0});
  expectVec(t0("mov a0.x, v0.x\nmov oT0, c[a0.x + 2]\n", {{94.0f, 0, 0, 1}}, c), {0, 0, 0, 0});
  expectVec(t0("mov a0.x, v0.x\nmov oT0, c[a0.x + 2]\n", {{93.0f, 0, 0, 1}}, c), {7, 7, 7, 7});
}

TEST(Interpreter, RelativeReadBeyondBufferButInsideFileIsZero) {
  std::vector<Vec4> c(4, Vec4{7, 7, 7, 7});
  expectVec(t0("mov a0.x, v0.x\nmov oT0, c[a0.x]\n", {{10.0f, 0, 0, 1}}, c), {0, 0, 0, 0});
}

TEST(Interpreter, DefOverridesBuffer) {
  std::vector<Vec4> c(8, Vec4{9, 9, 9, 9});
  expectVec(t0("def c3, 1, 2, 3, 4\nmov oT0, c3\n", {}, c), {1, 2, 3, 4});
  expectVec(t0("def c3, 1, 2, 3, 4\nmov a0.x, v0.x\nmov oT0, c[a0.x + 2]\n", {{1, 0, 0, 1}}, c), {1, 2, 3, 4});
  expectVec(t0("def c3, 1, 2, 3, 4\nmov oT0, c4\n", {}, c), {9, 9, 9, 9});
}

TEST(Interpreter, AddSubMulMadMinMax) {
  std::vector<Vec4> in = {{1, 2, 3, 4}};
  std::vector<Vec4> c = {{10, 20, 30, 40}, {-1, 0.5f, 2, -3}};
  expectVec(t0("add oT0, v0, c0\n", in, c), {11, 22, 33, 44});
  expectVec(t0("sub oT0, v0, c0\n", in, c), {-9, -18, -27, -36});
  expectVec(t0("mul oT0, v0, c1\n", in, c), {-1, 1, 6, -12});
  expectVec(t0("mov r0, c1\nmad oT0, v0, c0, r0\n", in, c), {9, 40.5f, 92, 157});
  expectVec(t0("min oT0, v0, c1\n", in, c), {-1, 0.5f, 2, -3});
  expectVec(t0("max oT0, v0, c1\n", in, c), {1, 2, 3, 4});
}

TEST(Interpreter, DotProductsReplicate) {
  std::vector<Vec4> in = {{1, 2, 3, 4}};
  std::vector<Vec4> c = {{5, 6, 7, 8}};
  expectVec(t0("dp3 oT0, v0, c0\n", in, c), {38, 38, 38, 38});
  expectVec(t0("dp4 oT0, v0, c0\n", in, c), {70, 70, 70, 70});
}

TEST(Interpreter, SgeSltIncludingEquality) {
  std::vector<Vec4> in = {{1, 2, 3, -0.0f}};
  std::vector<Vec4> c = {{1, 3, 2, 0.0f}};
  expectVec(t0("sge oT0, v0, c0\n", in, c), {1, 0, 1, 1});
  expectVec(t0("slt oT0, v0, c0\n", in, c), {0, 1, 0, 0});
}

TEST(Interpreter, RcpOfZeroIsFltMax) {
  EXPECT_EQ(reciprocal(0.0f), FLT_MAX);
  EXPECT_EQ(reciprocal(-0.0f), FLT_MAX);
  EXPECT_EQ(reciprocal(4.0f), 0.25f);
  EXPECT_EQ(reciprocal(-2.0f), -0.5f);
  expectVec(t0("rcp oT0, v0.x\n", {{0, 0, 0, 1}}), {FLT_MAX, FLT_MAX, FLT_MAX, FLT_MAX});
  expectVec(t0("rcp oT0.y, v0.w\n", {{0, 0, 0, 8}}), {0, 0.125f, 0, 1});
}

TEST(Interpreter, RsqUsesAbsoluteValueAndZeroIsFltMax) {
  EXPECT_EQ(reciprocalSqrt(0.0f), FLT_MAX);
  EXPECT_EQ(reciprocalSqrt(4.0f), 0.5f);
  EXPECT_EQ(reciprocalSqrt(-4.0f), 0.5f);
  expectVec(t0("rsq oT0, v0.z\n", {{0, 0, -16, 1}}), {0.25f, 0.25f, 0.25f, 0.25f});
}

TEST(Interpreter, LogUsesAbsoluteValueAndZeroIsMinusFltMax) {
  EXPECT_EQ(log2Abs(0.0f), -FLT_MAX);
  EXPECT_EQ(log2Abs(8.0f), 3.0f);
  EXPECT_EQ(log2Abs(-8.0f), 3.0f);
  expectVec(t0("log oT0, v0.x\n", {{-0.25f, 0, 0, 1}}), {-2, -2, -2, -2});
  expectVec(t0("log oT0, v0.y\n", {{0, 0, 0, 1}}), {-FLT_MAX, -FLT_MAX, -FLT_MAX, -FLT_MAX});
}

TEST(Interpreter, LogpReplicatesLikeLog) {
  expectVec(t0("logp oT0, v0.x\n", {{-32.0f, 0, 0, 1}}), {5, 5, 5, 5});
}

TEST(Interpreter, ExpFullPrecisionReplicated) {
  float e = std::exp2(2.5f);
  expectVec(t0("exp oT0, v0.x\n", {{2.5f, 0, 0, 1}}), {e, e, e, e});
  expectVec(t0("exp oT0.z, v0.x\n", {{-1.0f, 0, 0, 1}}), {0, 0, 0.5f, 1});
}

TEST(Interpreter, ExppVs11Layout) {
  Vec4 e = expPartial(2.75f);
  expectVec(e, {4.0f, 0.75f, std::exp2(2.75f), 1.0f});
  Vec4 n = expPartial(-1.25f);
  expectVec(n, {0.25f, 0.75f, std::exp2(-1.25f), 1.0f});
  expectVec(t0("expp oT0, v0.y\n", {{0, 2.75f, 0, 1}}), {4.0f, 0.75f, std::exp2(2.75f), 1.0f});
  expectVec(t0("expp oT0.xy, v0.y\n", {{0, 2.75f, 0, 1}}), {4.0f, 0.75f, 0, 1});
}

TEST(Interpreter, FrcYAndXy) {
  expectVec(t0("frc oT0.y, v0\n", {{1.25f, -1.25f, 3, 1}}), {0, 0.75f, 0, 1});
  expectVec(t0("frc oT0.xy, v0\n", {{1.25f, -1.25f, 3, 1}}), {0.25f, 0.75f, 0, 1});
}

TEST(Interpreter, LitBasic) {
  // x > 0, y > 0: (1, x, y^w, 1).
  expectVec(lighting({0.5f, 0.25f, 9, 2}), {1, 0.5f, 0.0625f, 1});
  expectVec(t0("lit oT0, v0\n", {{0.5f, 0.25f, 9, 2}}), {1, 0.5f, 0.0625f, 1});
}

TEST(Interpreter, LitNonPositiveXGivesNoDiffuseNoSpecular) {
  expectVec(lighting({0.0f, 0.5f, 0, 2}), {1, 0, 0, 1});  // strict > on x
  expectVec(lighting({-1.0f, 0.5f, 0, 2}), {1, 0, 0, 1});
}

TEST(Interpreter, LitNonPositiveYGivesNoSpecular) {
  expectVec(lighting({0.5f, 0.0f, 0, 0}), {1, 0.5f, 0, 1});  // never pow(0, 0)
  expectVec(lighting({0.5f, -0.5f, 0, 2}), {1, 0.5f, 0, 1});
}

TEST(Interpreter, LitPowerZeroWithPositiveY) {
  expectVec(lighting({0.5f, 0.5f, 0, 0}), {1, 0.5f, 1, 1});
}

TEST(Interpreter, LitClampsPower) {
  float y = 1.01f;
  EXPECT_EQ(lighting({1, y, 0, 500.0f}).z, std::pow(y, 127.9961f));
  EXPECT_EQ(lighting({1, y, 0, -500.0f}).z, std::pow(y, -127.9961f));
  EXPECT_EQ(lighting({1, y, 0, 100.0f}).z, std::pow(y, 100.0f));
}

TEST(Interpreter, LitReadsSwizzledComponents) {
  // .wzyx swizzle: x <- 0.5 (w), y <- 0.25 (z), w <- 2 (x).
  expectVec(t0("lit oT0, v0.wzyx\n", {{2, 9, 0.25f, 0.5f}}), {1, 0.5f, 0.0625f, 1});
}

TEST(Interpreter, Dst) {
  expectVec(distanceVector({9, 2, 3, 9}, {9, 5, 9, 7}), {1, 10, 3, 7});
  expectVec(t0("dst oT0, v0, c0\n", {{9, 2, 3, 9}}, {{9, 5, 9, 7}}), {1, 10, 3, 7});
}

std::vector<Vec4> matrixConstants() {
  // c0..c3 rows of a matrix, c4.. more rows.
  std::vector<Vec4> c;
  for (int r = 0; r < 8; ++r) c.push_back({float(r + 1), float(10 * (r + 1)), float(100 * (r + 1)), float(1000 * (r + 1))});
  return c;
}

TEST(Interpreter, MatrixMacros) {
  std::vector<Vec4> in = {{1, 2, 3, 4}};
  auto c = matrixConstants();
  auto row = [&](int r, bool four) {
    const Vec4& m = c[static_cast<std::size_t>(r)];
    return 1 * m.x + 2 * m.y + 3 * m.z + (four ? 4 * m.w : 0.0f);
  };
  expectVec(t0("m4x4 oT0, v0, c0\n", in, c), {row(0, true), row(1, true), row(2, true), row(3, true)});
  expectVec(t0("m4x3 oT0, v0, c1\n", in, c), {row(1, true), row(2, true), row(3, true), 1});
  expectVec(t0("m3x4 oT0, v0, c2\n", in, c), {row(2, false), row(3, false), row(4, false), row(5, false)});
  expectVec(t0("m3x3 oT0, v0, c0\n", in, c), {row(0, false), row(1, false), row(2, false), 1});
  expectVec(t0("m3x2 oT0, v0, c0\n", in, c), {row(0, false), row(1, false), 0, 1});
}

TEST(Interpreter, MatrixWithRelativeSourceStepsTheRegister) {
  std::vector<Vec4> in = {{1, 2, 3, 4}, {2.5f, 0, 0, 1}};
  auto c = matrixConstants();
  auto row = [&](int r) {
    const Vec4& m = c[static_cast<std::size_t>(r)];
    return 1 * m.x + 2 * m.y + 3 * m.z + 4 * m.w;
  };
  // a0 = floor(2.5) = 2; rows c[2 + 1], c[2 + 2], c[2 + 3].
  expectVec(t0("mov a0.x, v1.x\nm4x3 oT0, v0, c[a0.x + 1]\n", in, c), {row(3), row(4), row(5), 1});
  // Rows past the end of the file read zero.
  std::vector<Vec4> small(c.begin(), c.begin() + 5);
  CompileOptions o;
  o.constantCount = 5;
  Program p = test::compileOk("vs_1_1\ndcl_position v0\ndcl_normal v1\nmov a0.x, v1.x\nm4x4 oT0, v0, c[a0.x + 1]\n", o);
  expectVec(test::runWith(p, in, small).t[0], {row(3), row(4), 0, 0});
}

TEST(Interpreter, ShortSwizzleRepeatsLastLetter) {
  std::vector<Vec4> in = {{1, 2, 3, 4}};
  expectVec(t0("mov oT0, v0.xzz\n", in), {1, 3, 3, 3});
  expectVec(t0("mov oT0, v0.w\n", in), {4, 4, 4, 4});
  expectVec(t0("mov oT0, v0.yx\n", in), {2, 1, 1, 1});
  expectVec(t0("mov oT0, v0.abgr\n", in), {4, 3, 2, 1});
}

TEST(Interpreter, Negation) {
  std::vector<Vec4> in = {{1, -2, 3, -4}};
  expectVec(t0("mov oT0, -v0\n", in), {-1, 2, -3, 4});
  expectVec(t0("add oT0, -v0.x, c0\n", in, {{1, 1, 1, 1}}), {0, 0, 0, 0});
}

TEST(Interpreter, WriteMaskPreservesOtherComponents) {
  std::vector<Vec4> in = {{1, 2, 3, 4}};
  expectVec(t0("mov r0, c0\nmov r0.yw, v0\nmov oT0, r0\n", in, {{9, 9, 9, 9}}), {9, 2, 9, 4});
  expectVec(t0("mov oT0.xz, v0\n", in), {1, 0, 3, 1});
}

TEST(Interpreter, DestinationMayAliasSource) {
  std::vector<Vec4> in = {{1, 2, 3, 4}};
  expectVec(t0("mov r0, v0\nadd r0, r0.wzyx, r0\nmov oT0, r0\n", in), {5, 5, 5, 5});
}

TEST(Interpreter, ZeroTimesInfinityFollowsIeee) {
  Vec4 r = t0("mul oT0, v0, c0\n", {{0, 0, 1, 1}}, {{INFINITY, 1, INFINITY, 1}});
  EXPECT_TRUE(std::isnan(r.x));
  EXPECT_EQ(r.y, 0.0f);
  EXPECT_TRUE(std::isinf(r.z));
}

TEST(Interpreter, DefaultOutputs) {
  VertexOutputs o = eval("mov oPos, v0\n", {{1, 2, 3, 4}});
  expectVec(o.pos, {1, 2, 3, 4});
  expectVec(o.d0, {1, 1, 1, 1});
  expectVec(o.d1, {0, 0, 0, 1});
  for (const auto& t : o.t) expectVec(t, {0, 0, 0, 1});
  EXPECT_EQ(o.fog, 0.0f);
  EXPECT_EQ(o.pts, 0.0f);
  EXPECT_EQ(o.written, static_cast<uint32_t>(kWrotePos));
  VertexOutputs none = eval("nop\n");
  expectVec(none.pos, {0, 0, 0, 1});
  EXPECT_EQ(none.written, 0u);
}

TEST(Interpreter, AllOutputsAndWrittenFlags) {
  VertexOutputs o = eval("mov oPos, v0\nmov oD0, v0.x\nmov oD1, v0.y\nmov oT3, v0.z\nmov oT7, v0\nmov oFog, v0.w\nmov oPts, v0.z\n",
                         {{1, 2, 3, 4}});
  expectVec(o.d0, {1, 1, 1, 1});
  expectVec(o.d1, {2, 2, 2, 2});
  expectVec(o.t[3], {3, 3, 3, 3});
  expectVec(o.t[7], {1, 2, 3, 4});
  EXPECT_EQ(o.fog, 4.0f);
  EXPECT_EQ(o.pts, 3.0f);
  EXPECT_EQ(o.written, kWrotePos | kWroteD0 | kWroteD1 | kWroteFog | kWrotePts | (kWroteT0 << 3) | (kWroteT0 << 7));
}

TEST(Interpreter, DefaultColorsUnclampedWhenWritten) {
  VertexOutputs o = eval("mov oD0, v0\n", {{2, -1, 0.5f, 3}});
  expectVec(o.d0, {2, -1, 0.5f, 3});
}

TEST(Interpreter, UnprovidedInputsDefaultToZeroZeroZeroOne) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\nmov oT0, v9\n");
  VertexOutputs o = runVertex(p, {});
  expectVec(o.pos, {0, 0, 0, 1});
  expectVec(o.t[0], {0, 0, 0, 1});
}

TEST(Interpreter, ShortAttributesExpandWithZeroZeroZeroOne) {
  std::vector<float> two = {0.25f, 0.5f};
  test::expectVec(attributeValue(two), {0.25f, 0.5f, 0, 1});
  std::vector<float> three = {1, 2, 3};
  test::expectVec(attributeValue(three), {1, 2, 3, 1});
  test::expectVec(attributeValue({}), {0, 0, 0, 1});
  std::vector<float> five = {1, 2, 3, 4, 5};
  test::expectVec(attributeValue(five), {1, 2, 3, 4});
}

TEST(Interpreter, UnprovidedConstantsAreZero) {
  Program p = test::compileOk("vs.1.1\nmov oPos, c50\n");
  expectVec(runVertex(p, {}).pos, {0, 0, 0, 0});
}

TEST(Interpreter, Dx8UninitialisedTempReadsZero) {
  Program p = test::compileOk("vs.1.1\nadd oPos, r5, v0\n");
  std::vector<Vec4> in = {{1, 2, 3, 4}};
  expectVec(runVertex(p, {in, {}}).pos, {1, 2, 3, 4});
}

TEST(Interpreter, BatchWithShortInputSpanUsesDefaults) {
  Program p = test::compileOk("vs_1_1\ndcl_position v0\nmov oPos, v0\n");
  std::vector<Vec4> in = {{5, 6, 7, 8}};
  std::vector<VertexOutputs> out(2);
  runVertices(p, in, {}, out);
  expectVec(out[0].pos, {5, 6, 7, 8});
  expectVec(out[1].pos, {0, 0, 0, 1});
}

TEST(Interpreter, BatchMatchesSingleVertex) {
  Program p = test::compileOk("vs_1_1\ndcl_position v0\nmul oPos, v0, c0\n");
  std::vector<Vec4> c = {{2, 3, 4, 5}};
  std::vector<Vec4> in(3 * kInputRegisters, Vec4{0, 0, 0, 1});
  for (unsigned i = 0; i < 3; ++i) in[i * kInputRegisters] = {float(i), 1, 2, 3};
  std::vector<VertexOutputs> out(3);
  runVertices(p, in, c, out);
  for (unsigned i = 0; i < 3; ++i) {
    expectVec(out[i].pos, {2.0f * float(i), 3, 8, 15});
    VertexOutputs single = runVertex(p, {std::span<const Vec4>(in).subspan(i * kInputRegisters, kInputRegisters), c});
    expectVec(single.pos, out[i].pos);
  }
}

}  // namespace
}  // namespace vs11
