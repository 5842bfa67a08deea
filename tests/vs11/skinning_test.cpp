// End to end: a classic SDK-style two-bone matrix-palette skinning shader, from file through
// preprocessor, parser, validator and interpreter, checked against plain float math.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "test_util.hpp"
#include "vs11/input_mapping.hpp"

namespace vs11 {
namespace {

const std::string kDataDir = std::string(SKINVIEW_SOURCE_DIR) + "/tests/vs11/data";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

constexpr int kBones = 29;  // 9 + 3 * 29 = 96 constant registers

struct Bone {
  float m[3][4];  // rows: world = M * (p, 1)
};

struct Scene {
  std::vector<Vec4> constants = std::vector<Vec4>(96);
  std::vector<Bone> bones;
  float wvp[4][4];
  Vec4 light{0.267f, 0.535f, 0.802f, 0};

  Scene() {
    constants[0] = {0, 1, 0.5f, 765.01f};
    constants[1] = light;
    const float proj[4][4] = {{1.2f, 0, 0.1f, -0.5f}, {0, 1.6f, -0.2f, 0.25f}, {0, 0.05f, 1.01f, -0.1f}, {0, 0, 1, 3}};
    for (int r = 0; r < 4; ++r) {
      for (int c = 0; c < 4; ++c) wvp[r][c] = proj[r][c];
      constants[static_cast<std::size_t>(2 + r)] = {proj[r][0], proj[r][1], proj[r][2], proj[r][3]};
    }
    for (int b = 0; b < kBones; ++b) {
      float a = 0.2f * float(b);
      float s = 1.0f + 0.05f * float(b);
      Bone bone = {{{s * std::cos(a), -s * std::sin(a), 0, 0.1f * float(b)},
                    {s * std::sin(a), s * std::cos(a), 0, -0.2f * float(b)},
                    {0, 0, s, 0.3f}}};
      bones.push_back(bone);
      for (int r = 0; r < 3; ++r)
        constants[static_cast<std::size_t>(9 + 3 * b + r)] = {bone.m[r][0], bone.m[r][1], bone.m[r][2], bone.m[r][3]};
    }
  }
};

struct Vertex {
  float pos[3];
  float weight;
  int bone0, bone1;
  float normal[3];
  float uv[2];
};

// Register inputs as the vertex fetch would provide them (D3DCOLOR indices: B = bone0, G = bone1).
std::vector<Vec4> registers(const Vertex& v) {
  std::vector<Vec4> in(kInputRegisters, Vec4{0, 0, 0, 1});
  in[0] = {v.pos[0], v.pos[1], v.pos[2], 1};
  in[1] = {v.weight, 0, 0, 1};
  float r = 0, g = float(v.bone1), b = float(v.bone0), a = 255;
  in[2] = {r / 255.0f, g / 255.0f, b / 255.0f, a / 255.0f};
  in[3] = {v.normal[0], v.normal[1], v.normal[2], 1};
  in[7] = {v.uv[0], v.uv[1], 0, 1};
  return in;
}

struct Expected {
  Vec4 pos, d0, t0;
};

Expected reference(const Scene& s, const Vertex& v) {
  float p[3], n[3];
  for (int r = 0; r < 3; ++r) {
    const Bone& b0 = s.bones[static_cast<std::size_t>(v.bone0)];
    const Bone& b1 = s.bones[static_cast<std::size_t>(v.bone1)];
    float p0 = b0.m[r][0] * v.pos[0] + b0.m[r][1] * v.pos[1] + b0.m[r][2] * v.pos[2] + b0.m[r][3];
    float p1 = b1.m[r][0] * v.pos[0] + b1.m[r][1] * v.pos[1] + b1.m[r][2] * v.pos[2] + b1.m[r][3];
    float n0 = b0.m[r][0] * v.normal[0] + b0.m[r][1] * v.normal[1] + b0.m[r][2] * v.normal[2];
    float n1 = b1.m[r][0] * v.normal[0] + b1.m[r][1] * v.normal[1] + b1.m[r][2] * v.normal[2];
    p[r] = p0 * v.weight + p1 * (1.0f - v.weight);
    n[r] = n0 * v.weight + n1 * (1.0f - v.weight);
  }
  float len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  for (float& c : n) c /= len;
  Expected e;
  float clip[4];
  for (int r = 0; r < 4; ++r) clip[r] = s.wvp[r][0] * p[0] + s.wvp[r][1] * p[1] + s.wvp[r][2] * p[2] + s.wvp[r][3];
  e.pos = {clip[0], clip[1], clip[2], clip[3]};
  float diffuse = std::max(0.0f, n[0] * s.light.x + n[1] * s.light.y + n[2] * s.light.z);
  e.d0 = {diffuse, diffuse, diffuse, diffuse};
  e.t0 = {v.uv[0], v.uv[1], 0, 1};
  return e;
}

std::vector<Vertex> vertices() {
  std::vector<Vertex> vs;
  for (int b = 0; b < kBones; ++b) {
    float f = float(b);
    vs.push_back({{0.5f + 0.1f * f, -1.0f + 0.05f * f, 0.25f * f}, 0.1f + 0.03f * f, b, (b * 7 + 3) % kBones,
                  {0.3f, 0.9f - 0.01f * f, 0.1f}, {0.01f * f, 1.0f - 0.02f * f}});
  }
  return vs;
}

void checkAgainstReference(const Program& p, const std::vector<Vec4>& constants, const Scene& scene) {
  for (const Vertex& v : vertices()) {
    auto in = registers(v);
    VertexOutputs out = runVertex(p, {in, constants});
    Expected e = reference(scene, v);
    SCOPED_TRACE("bone0 " + std::to_string(v.bone0) + " bone1 " + std::to_string(v.bone1));
    test::expectVec(out.pos, e.pos, 1e-4f);
    test::expectVec(out.d0, e.d0, 1e-5f);
    test::expectVec(out.t[0], e.t0, 0.0f);
    EXPECT_EQ(out.written, kWrotePos | kWroteD0 | kWroteT0);
  }
}

TEST(Skinning, IndexScalingFloorsToThreeRegistersPerBone) {
  for (int i = 0; i < 256; ++i) {
    float byte = float(i) / 255.0f;
    EXPECT_EQ(addressFromFloat(byte * 765.01f), 3 * i) << i;
    EXPECT_EQ(addressFromFloat(byte * 1020.01f), 4 * i) << i;
  }
}

TEST(Skinning, FloatAndUbyte4IndexFormats) {
  // FLOAT indices pre-multiplied by 3 go straight into a0; UBYTE4 arrives as raw bytes
  // (R8G8B8A8_USCALED) and is scaled by 3 with a def.
  Program p = test::compileOk(R"(vs_1_1
dcl_position v0
dcl_blendindices v2
def c0, 0, 1, 3, 0
mov a0.x, v2.x
m4x3 oPos, v0, c[a0.x + 9]
mul r1, v2, c0.z
mov a0.x, r1.y
mov oT0, c[a0.x + 9]
)");
  Scene scene;
  std::vector<Vec4> in(kInputRegisters, Vec4{0, 0, 0, 1});
  in[0] = {1, 2, 3, 1};
  in[2] = {3.0f * 4.0f, 7.0f, 0, 0};  // x: FLOAT index already * 3 (bone 4); y: UBYTE4 byte (bone 7)
  VertexOutputs out = runVertex(p, {in, scene.constants});
  const Bone& b4 = scene.bones[4];
  test::expectVec(out.pos, {b4.m[0][0] + 2 * b4.m[0][1] + 3 * b4.m[0][2] + b4.m[0][3],
                            b4.m[1][0] + 2 * b4.m[1][1] + 3 * b4.m[1][2] + b4.m[1][3],
                            b4.m[2][0] + 2 * b4.m[2][1] + 3 * b4.m[2][2] + b4.m[2][3], 1.0f},
                  1e-5f);
  const Bone& b7 = scene.bones[7];
  test::expectVec(out.t[0], {b7.m[0][0], b7.m[0][1], b7.m[0][2], b7.m[0][3]});
}

TEST(Skinning, Dx8ShaderFromFileWithInclude) {
  std::string path = kDataDir + "/skin2_dx8.vsh";
  CompileOptions o;
  o.fileName = path;
  CompileResult r = compile(readFile(path), o);
  ASSERT_TRUE(r.ok()) << r.formatted();
  EXPECT_EQ(r.diagnostics.size(), 0u) << r.formatted();
  EXPECT_EQ(r.program.dialect, Dialect::Dx8);
  EXPECT_EQ(r.program.instructions.size(), 20u);
  EXPECT_EQ(r.program.slotCount, 31u);
  Scene scene;
  checkAgainstReference(r.program, scene.constants, scene);

  auto bindings = resolveInputBindings(r.program);
  EXPECT_EQ(bindings[0].location, 0u);
  EXPECT_EQ(bindings[2].semantic, (InputSemantic{InputUsage::BlendIndices, 0}));
  EXPECT_EQ(bindings[7].semantic, (InputSemantic{InputUsage::TexCoord, 0}));
  EXPECT_EQ(bindings[7].location, 7u);
  EXPECT_FALSE(bindings[4].used);
}

TEST(Skinning, Dx9ShaderDefOverridesTheBuffer) {
  std::string path = kDataDir + "/skin2_dx9.vsh";
  CompileOptions o;
  o.fileName = path;
  CompileResult r = compile(readFile(path), o);
  ASSERT_TRUE(r.ok()) << r.formatted();
  EXPECT_EQ(r.diagnostics.size(), 0u) << r.formatted();
  EXPECT_EQ(r.program.dialect, Dialect::Dx9);
  Scene scene;
  std::vector<Vec4> constants = scene.constants;
  constants[0] = {123, 456, 789, 1};  // the def c0 must win
  checkAgainstReference(r.program, constants, scene);

  auto bindings = resolveInputBindings(r.program);
  EXPECT_EQ(bindings[7].semantic, (InputSemantic{InputUsage::TexCoord, 0}));
  EXPECT_EQ(bindings[1].location, 1u);
  EXPECT_EQ(bindings[3].location, 3u);
}

TEST(Skinning, BatchOverAllVertices) {
  std::string path = kDataDir + "/skin2_dx9.vsh";
  CompileOptions o;
  o.fileName = path;
  CompileResult r = compile(readFile(path), o);
  ASSERT_TRUE(r.ok()) << r.formatted();
  Scene scene;
  auto vs = vertices();
  std::vector<Vec4> in;
  for (const auto& v : vs) {
    auto regs = registers(v);
    in.insert(in.end(), regs.begin(), regs.end());
  }
  std::vector<VertexOutputs> out(vs.size());
  runVertices(r.program, in, scene.constants, out);
  for (std::size_t i = 0; i < vs.size(); ++i) test::expectVec(out[i].pos, reference(scene, vs[i]).pos, 1e-4f);
}

}  // namespace
}  // namespace vs11
