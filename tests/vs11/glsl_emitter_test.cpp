#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "test_util.hpp"
#include "vs11/glsl_emitter.hpp"

namespace vs11 {
namespace {

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Compiles GLSL with glslangValidator (when the build found it) to SPIR-V for Vulkan.
void expectGlslCompiles(const std::string& glsl, const std::string& name) {
#ifdef VS11_GLSLANG_VALIDATOR
  std::filesystem::path dir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / "glsl";
  std::filesystem::create_directories(dir);
  std::filesystem::path src = dir / (name + ".vert");
  std::ofstream(src) << glsl;
  std::string cmd = std::string(VS11_GLSLANG_VALIDATOR) + " --quiet --target-env vulkan1.1 -o \"" +
                    (dir / (name + ".spv")).string() + "\" \"" + src.string() + "\" > \"" +
                    (dir / (name + ".log")).string() + "\" 2>&1";
  int rc = std::system(cmd.c_str());
  EXPECT_EQ(rc, 0) << readFile((dir / (name + ".log")).string()) << "\n" << glsl;
#else
  (void)glsl;
  (void)name;
  GTEST_SKIP() << "glslangValidator not configured";
#endif
}

TEST(GlslEmitter, FloatLiteralsRoundTrip) {
  EXPECT_EQ(glslFloat(1.0f), "1.0");
  EXPECT_EQ(glslFloat(-0.5f), "-0.5");
  EXPECT_EQ(glslFloat(765.01f), "765.01");
  EXPECT_EQ(glslFloat(0.0f), "0.0");
  EXPECT_EQ(glslFloat(1e-7f), "1e-07");
  EXPECT_EQ(glslFloat(INFINITY), "uintBitsToFloat(0x7f800000u)");
}

TEST(GlslEmitter, InterfaceAndSemantics) {
  Program p = test::compileOk(R"(vs_1_1
dcl_position v0
dcl_texcoord1 v3
def c4, 1, 2, 3, 4
mov a0.x, v0.x
mov r0, c[a0.x + 9]
add r0.xz, r0, -c4.wzyx
rcp r1, v0.w
m4x3 r2, v0, c10
m4x4 oPos, v0, c10
mov oT1.xy, v3
mov oFog, r0.x
)");
  GlslResult g = emitGlsl(p);
  ASSERT_TRUE(g.error.empty()) << g.error;
  const std::string& s = g.source;
  EXPECT_TRUE(contains(s, "#version 450")) << s;
  EXPECT_TRUE(contains(s, "layout(location = 0) in vec4 v0;  // position0")) << s;
  EXPECT_TRUE(contains(s, "layout(location = 8) in vec4 v3;  // texcoord1")) << s;
  EXPECT_TRUE(contains(s, "uniform Vs11Constants { vec4 c[96]; } vs11_cb;")) << s;
  EXPECT_TRUE(contains(s, "layout(location = 3) out vec4 out_oT1;")) << s;
  EXPECT_TRUE(contains(s, "layout(location = 10) out float out_oFog;")) << s;
  EXPECT_TRUE(contains(s, "const vec4 vs11_def4 = vec4(1.0, 2.0, 3.0, 4.0);")) << s;
  EXPECT_TRUE(contains(s, "a0 = int(floor(v0.x));")) << s;
  EXPECT_TRUE(contains(s, "r0 = vs11_crel(a0 + 9);")) << s;
  EXPECT_TRUE(contains(s, "if (i == 4) return vs11_def4;")) << s;
  EXPECT_TRUE(contains(s, "r0.xz = (r0 + (-vs11_def4.wzyx)).xz;")) << s;
  EXPECT_TRUE(contains(s, "r1 = vec4(vs11_rcp(v0.w));")) << s;
  EXPECT_TRUE(contains(s, "r2.xyz = (vec4(dot(v0, vs11_cb.c[10]), dot(v0, vs11_cb.c[11]), dot(v0, vs11_cb.c[12]), 0.0)).xyz;")) << s;
  EXPECT_TRUE(contains(s, "oFog = r0.x;")) << s;
  EXPECT_TRUE(contains(s, "gl_Position = oPos;")) << s;  // the engine's viewport flips y
  EXPECT_FALSE(contains(s, "gl_PointSize")) << s;
  expectGlslCompiles(s, "interface");
}

TEST(GlslEmitter, FlipAndPointSizeOptions) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\nmov oPts, v4.x\n");
  GlslOptions o;
  o.flipY = true;
  o.constantBinding = 3;
  GlslResult g = emitGlsl(p, o);
  EXPECT_TRUE(contains(g.source, "gl_Position = vec4(oPos.x, -oPos.y, oPos.z, oPos.w);"));
  EXPECT_TRUE(contains(g.source, "gl_PointSize = oPts;"));
  EXPECT_TRUE(contains(g.source, "binding = 3)"));
  expectGlslCompiles(g.source, "pointsize");
}

TEST(GlslEmitter, UnmappableInputIsAnError) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\n");
  std::array<InputBinding, kInputRegisters> b{};
  b[0] = {true, {InputUsage::TexCoord, 12}, std::nullopt};
  GlslOptions o;
  o.inputs = b;
  GlslResult g = emitGlsl(p, o);
  EXPECT_TRUE(g.source.empty());
  EXPECT_TRUE(contains(g.error, "v0 (texcoord12) has no attribute location")) << g.error;
}

TEST(GlslEmitter, EveryInstructionCompiles) {
  Program p = test::compileOk(R"(vs_1_1
dcl_position v0
def c0, 1, 2, 3, 4
add r0, v0, c0
sub r1, v0, -c0.x
mul r2, v0, c0
mad r3, v0, c0, r0
min r4, v0, c0
max r5, v0, c0
mov r6, v0.xzz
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
mov oD0, r2
mov oD1, r3
mov oT7, r4
)");
  GlslResult g = emitGlsl(p);
  ASSERT_TRUE(g.error.empty());
  expectGlslCompiles(g.source, "every_instruction");
}

TEST(GlslEmitter, SkinningShadersCompile) {
  for (const char* name : {"skin2_dx8", "skin2_dx9"}) {
    std::string path = std::string(SKINVIEW_SOURCE_DIR) + "/tests/vs11/data/" + name + ".vsh";
    CompileOptions o;
    o.fileName = path;
    CompileResult r = compile(readFile(path), o);
    ASSERT_TRUE(r.ok()) << r.formatted();
    GlslResult g = emitGlsl(r.program);
    ASSERT_TRUE(g.error.empty()) << g.error;
    EXPECT_TRUE(contains(g.source, "vs11_crel(a0 + 9)")) << g.source;
    expectGlslCompiles(g.source, name);
  }
}

}  // namespace
}  // namespace vs11
