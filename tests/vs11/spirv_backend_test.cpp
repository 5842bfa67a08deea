// The in-process glslang back end: GLSL -> SPIR-V, and the emitter's output capture buffer.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

#include "test_util.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/spirv_backend.hpp"

namespace vs11 {
namespace {

constexpr uint32_t kSpirvMagic = 0x07230203u;

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Every end-to-end test shader in tests/vs11/data.
std::vector<std::filesystem::path> dataShaders() {
  std::vector<std::filesystem::path> v;
  for (const auto& e : std::filesystem::directory_iterator(std::string(SKINVIEW_SOURCE_DIR) + "/tests/vs11/data"))
    if (e.path().extension() == ".vsh") v.push_back(e.path());
  std::sort(v.begin(), v.end());
  return v;
}

Program compileFile(const std::filesystem::path& path) {
  CompileOptions o;
  o.fileName = path.string();
  CompileResult r = compile(readFile(path.string()), o);
  EXPECT_TRUE(r.ok()) << r.formatted();
  return r.program;
}

constexpr const char* kFragment = R"(#version 450
layout(location = 0) in vec4 inColor;
layout(location = 0) out vec4 outColor;
void main() { outColor = clamp(inColor, 0.0, 1.0); }
)";

TEST(SpirvBackend, DataShadersCompile) {
  auto shaders = dataShaders();
  ASSERT_GE(shaders.size(), 3u);
  for (const auto& path : shaders) {
    SCOPED_TRACE(path.filename().string());
    Program p = compileFile(path);
    SpirvResult r = emitSpirv(p);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.words[0], kSpirvMagic);
    EXPECT_GT(r.words.size(), 5u);
  }
}

TEST(SpirvBackend, BrokenGlslReportsGlslangMessage) {
  const std::string broken = "#version 450\nvoid main() {\n  gl_Position = vec4(1.0) +;\n}\n";
  SpirvResult r = compileGlslToSpirv(broken, ShaderStage::Vertex, "broken.vert");
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(r.words.empty());
  EXPECT_TRUE(contains(r.error, "broken.vert:3")) << r.error;
  EXPECT_TRUE(contains(r.error, "ERROR")) << r.error;
}

TEST(SpirvBackend, LinkErrorIsReported) {
  // Parses, but a vertex shader without main fails at link time.
  SpirvResult r = compileGlslToSpirv("#version 450\nvoid f() {}\n", ShaderStage::Vertex);
  EXPECT_FALSE(r.ok());
  EXPECT_FALSE(r.error.empty());
}

TEST(SpirvBackend, FragmentAndComputeCompile) {
  SpirvResult f = compileGlslToSpirv(kFragment, ShaderStage::Fragment, "frag");
  ASSERT_TRUE(f.ok()) << f.error;
  EXPECT_EQ(f.words[0], kSpirvMagic);
  SpirvResult c = compileGlslToSpirv(
      "#version 450\nlayout(local_size_x = 1) in;\nlayout(std430, binding = 0) buffer B { uint v[]; };\n"
      "void main() { v[gl_GlobalInvocationID.x] = 1u; }\n",
      ShaderStage::Compute, "comp");
  ASSERT_TRUE(c.ok()) << c.error;
  EXPECT_EQ(c.words[0], kSpirvMagic);
}

TEST(SpirvBackend, VertexSourceAsFragmentFails) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\n");
  GlslResult g = emitGlsl(p);
  ASSERT_TRUE(g.error.empty()) << g.error;
  SpirvResult r = compileGlslToSpirv(g.source, ShaderStage::Fragment);
  EXPECT_FALSE(r.ok());  // gl_PerVertex output block is not a fragment interface
}

TEST(SpirvBackend, EmitSpirvNamesTheFailingStep) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\n");
  std::array<InputBinding, kInputRegisters> b{};
  b[0] = {true, {InputUsage::TexCoord, 12}, std::nullopt};
  GlslOptions o;
  o.inputs = b;
  SpirvResult r = emitSpirv(p, o);
  EXPECT_FALSE(r.ok());
  EXPECT_TRUE(contains(r.error, "GLSL emission failed: v0 (texcoord12)")) << r.error;
}

TEST(SpirvBackend, TwoThreadsCompileAtOnce) {
  auto shaders = dataShaders();
  ASSERT_FALSE(shaders.empty());
  Program p = compileFile(shaders.front());
  GlslResult g = emitGlsl(p);
  ASSERT_TRUE(g.error.empty()) << g.error;
  SpirvResult reference = compileGlslToSpirv(g.source, ShaderStage::Vertex);
  ASSERT_TRUE(reference.ok()) << reference.error;

  constexpr int kRounds = 8;
  SpirvResult vertex[kRounds], fragment[kRounds];
  std::thread a([&] {
    for (int i = 0; i < kRounds; ++i) vertex[i] = compileGlslToSpirv(g.source, ShaderStage::Vertex, "a");
  });
  std::thread b([&] {
    for (int i = 0; i < kRounds; ++i) fragment[i] = compileGlslToSpirv(kFragment, ShaderStage::Fragment, "b");
  });
  a.join();
  b.join();
  for (int i = 0; i < kRounds; ++i) {
    ASSERT_TRUE(vertex[i].ok()) << vertex[i].error;
    ASSERT_TRUE(fragment[i].ok()) << fragment[i].error;
    EXPECT_EQ(vertex[i].words, reference.words);  // deterministic
  }
}

TEST(Capture, DeclaredAndWrittenWhenEnabled) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\nmov oD0, v5\nmov oT3.xy, v7\nmov oFog, v0.z\nmov oPts, v4.x\n");
  GlslOptions o;
  o.captureBinding = 5;
  o.captureSet = 1;
  o.flipY = true;
  GlslResult g = emitGlsl(p, o);
  ASSERT_TRUE(g.error.empty()) << g.error;
  const std::string& s = g.source;
  EXPECT_TRUE(contains(s, "layout(std430, set = 1, binding = 5) writeonly buffer Vs11Capture { vec4 vs11_capture[]; };")) << s;
  EXPECT_TRUE(contains(s, "int vs11_base = gl_VertexIndex * 12;")) << s;
  EXPECT_TRUE(contains(s, "vs11_capture[vs11_base + 0] = oPos;")) << s;  // not the flipped gl_Position
  EXPECT_TRUE(contains(s, "gl_Position = vec4(oPos.x, -oPos.y, oPos.z, oPos.w);")) << s;
  EXPECT_TRUE(contains(s, "vs11_capture[vs11_base + 1] = oD0;")) << s;
  EXPECT_TRUE(contains(s, "vs11_capture[vs11_base + 2] = oD1;")) << s;
  EXPECT_TRUE(contains(s, "vs11_capture[vs11_base + 3] = oT0;")) << s;
  EXPECT_TRUE(contains(s, "vs11_capture[vs11_base + 10] = oT7;")) << s;
  EXPECT_TRUE(contains(s, "vs11_capture[vs11_base + 11] = vec4(oFog, oPts, 0.0, 0.0);")) << s;
  EXPECT_TRUE(contains(s, "gl_PointSize = oPts;")) << s;
  // The stores come after every instruction.
  EXPECT_LT(s.find("oPts = v4.x;"), s.find("vs11_capture[vs11_base + 0]")) << s;
  SpirvResult r = compileGlslToSpirv(s, ShaderStage::Vertex, "capture");
  ASSERT_TRUE(r.ok()) << r.error << "\n" << s;
  EXPECT_EQ(r.words[0], kSpirvMagic);
}

TEST(Capture, DataShadersCompileWithCapture) {
  GlslOptions o;
  o.captureBinding = 1;
  for (const auto& path : dataShaders()) {
    SCOPED_TRACE(path.filename().string());
    SpirvResult r = emitSpirv(compileFile(path), o);
    ASSERT_TRUE(r.ok()) << r.error;
    EXPECT_EQ(r.words[0], kSpirvMagic);
  }
}

// A capture draws points (engine/render/vertex_capture.hpp), and a point
// list's vertex stage must write a point size even when the program does not.
TEST(Capture, WritesAPointSizeWithoutOPts) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\n");
  GlslOptions o;
  o.captureBinding = 1;
  GlslResult g = emitGlsl(p, o);
  ASSERT_TRUE(g.error.empty()) << g.error;
  EXPECT_TRUE(contains(g.source, "out gl_PerVertex { vec4 gl_Position; float gl_PointSize; };")) << g.source;
  EXPECT_TRUE(contains(g.source, "gl_PointSize = 1.0;")) << g.source;
  EXPECT_FALSE(contains(emitGlsl(p).source, "gl_PointSize")) << "only a capture writes it";
  EXPECT_TRUE(compileGlslToSpirv(g.source, ShaderStage::Vertex, "capture").ok());
}

TEST(Capture, AbsentByDefault) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\n");
  GlslResult g = emitGlsl(p);
  ASSERT_TRUE(g.error.empty()) << g.error;
  EXPECT_FALSE(contains(g.source, "Vs11Capture")) << g.source;
  EXPECT_FALSE(contains(g.source, "vs11_capture")) << g.source;
  EXPECT_FALSE(contains(g.source, "gl_VertexIndex")) << g.source;
}

TEST(Capture, BindingClashWithConstantsIsAnError) {
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\n");
  GlslOptions o;
  o.captureBinding = 0;  // constants are set 0, binding 0 by default
  GlslResult g = emitGlsl(p, o);
  EXPECT_TRUE(g.source.empty());
  EXPECT_TRUE(contains(g.error, "constant buffer")) << g.error;
  o.captureSet = 1;  // same binding, other set: fine
  EXPECT_TRUE(emitGlsl(p, o).error.empty());
}

TEST(Capture, LayoutPacksInterpreterOutputs) {
  VertexOutputs v;
  v.pos = {1, 2, 3, 4};
  v.d0 = {5, 6, 7, 8};
  v.d1 = {-1, 2.5f, 9, 10};
  for (uint32_t t = 0; t < kTexcoordOutputs; ++t) v.t[t] = {float(t), float(t) + 0.5f, -float(t), 100.0f + float(t)};
  v.fog = 0.25f;
  v.pts = 7.5f;
  v.written = 0xffffffffu;  // not part of the layout
  auto c = captureLayout(v);
  static_assert(std::tuple_size_v<decltype(c)> == kCaptureVec4sPerVertex);
  EXPECT_EQ(c[0], (Vec4{1, 2, 3, 4}));
  EXPECT_EQ(c[1], (Vec4{5, 6, 7, 8}));
  EXPECT_EQ(c[2], (Vec4{-1, 2.5f, 9, 10}));
  for (uint32_t t = 0; t < kTexcoordOutputs; ++t) EXPECT_EQ(c[3 + t], v.t[t]) << "oT" << t;
  EXPECT_EQ(c[11], (Vec4{0.25f, 7.5f, 0, 0}));
}

TEST(Capture, LayoutOfDefaultsMatchesEmittedDefaults) {
  // An empty-output program: the interpreter's defaults are what the shader stores.
  Program p = test::compileOk("vs.1.1\nmov oPos, v0\n");
  VertexOutputs v = test::runWith(p, {{1, 2, 3, 1}});
  auto c = captureLayout(v);
  EXPECT_EQ(c[0], (Vec4{1, 2, 3, 1}));
  EXPECT_EQ(c[1], (Vec4{1, 1, 1, 1}));
  EXPECT_EQ(c[2], (Vec4{0, 0, 0, 1}));
  for (uint32_t t = 0; t < kTexcoordOutputs; ++t) EXPECT_EQ(c[3 + t], (Vec4{0, 0, 0, 1}));
  EXPECT_EQ(c[11], (Vec4{0, 0, 0, 0}));
  std::string s = emitGlsl(p).source;
  EXPECT_TRUE(contains(s, "vec4 oD0 = vec4(1.0);")) << s;
  EXPECT_TRUE(contains(s, "vec4 oD1 = vec4(0.0, 0.0, 0.0, 1.0);")) << s;
  EXPECT_TRUE(contains(s, "vec4 oT7 = vec4(0.0, 0.0, 0.0, 1.0);")) << s;
  EXPECT_TRUE(contains(s, "float oFog = 0.0;\n  float oPts = 0.0;")) << s;
}

}  // namespace
}  // namespace vs11
