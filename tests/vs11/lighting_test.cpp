// End to end: a DX8-style point-light shader using dst, lit, rcp, rsq and oFog, checked
// against plain float math.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>

#include "test_util.hpp"
#include "vs11/glsl_emitter.hpp"

namespace vs11 {
namespace {

struct V3 {
  float x, y, z;
};
V3 sub(V3 a, V3 b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
float dot(V3 a, V3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
V3 scale(V3 a, float s) { return {a.x * s, a.y * s, a.z * s}; }
V3 normalize(V3 a) { return scale(a, 1.0f / std::sqrt(dot(a, a))); }

TEST(PointLight, MatchesReference) {
  std::string path = std::string(SKINVIEW_SOURCE_DIR) + "/tests/vs11/data/point_light_dx8.vsh";
  std::ifstream file(path);
  std::ostringstream text;
  text << file.rdbuf();
  CompileOptions o;
  o.fileName = path;
  CompileResult r = compile(text.str(), o);
  ASSERT_TRUE(r.ok()) << r.formatted();
  EXPECT_EQ(r.diagnostics.size(), 0u) << r.formatted();

  const V3 light{2, 3, -1}, eye{0, 1, -5};
  const float k[3] = {1.0f, 0.2f, 0.05f};
  const float power = 16.0f, fogEnd = 20.0f, fogStart = 2.0f;
  std::vector<Vec4> c(96);
  c[4] = {1, 0, 0, 0.5f};
  c[5] = {0, 1, 0, -0.25f};
  c[6] = {0, 0, 0.5f, 0.1f};
  c[7] = {0, 0, 1, 2};
  c[10] = {light.x, light.y, light.z, 1};
  c[11] = {k[0], k[1], k[2], 0};
  c[12] = {eye.x, eye.y, eye.z, 1};
  c[13] = {0, 1, fogEnd, 1.0f / (fogEnd - fogStart)};
  c[14] = {power, 0, 0, 0};

  const V3 positions[] = {{0, 0, 0}, {1, 2, 0.5f}, {-2, 0.5f, 3}, {4, -1, -2}};
  const V3 normals[] = {{0, 1, 0}, normalize({1, 1, 0}), normalize({-1, 0.2f, 0.3f}), normalize({0.1f, -1, 0.1f})};
  int specularSamples = 0, shadowedSamples = 0;
  for (std::size_t i = 0; i < 4; ++i) {
    V3 p = positions[i];
    V3 n = normals[i];
    std::vector<Vec4> in(kInputRegisters, Vec4{0, 0, 0, 1});
    in[0] = {p.x, p.y, p.z, 1};
    in[3] = {n.x, n.y, n.z, 1};
    VertexOutputs out = runVertex(r.program, {in, c});

    V3 l = sub(light, p);
    float d = std::sqrt(dot(l, l));
    float atten = 1.0f / (k[0] + k[1] * d + k[2] * d * d);
    V3 ln = normalize(l);
    V3 v = sub(eye, p);
    float eyeDist = std::sqrt(dot(v, v));
    V3 h = normalize({ln.x + v.x / eyeDist, ln.y + v.y / eyeDist, ln.z + v.z / eyeDist});
    float ndl = dot(n, ln), ndh = dot(n, h);
    float diffuse = ndl > 0 ? ndl : 0.0f;
    float specular = (ndl > 0 && ndh > 0) ? std::pow(ndh, power) : 0.0f;
    specularSamples += specular > 1e-4f ? 1 : 0;
    shadowedSamples += ndl <= 0 ? 1 : 0;
    SCOPED_TRACE(i);
    test::expectVec(out.pos, {p.x + 0.5f, p.y - 0.25f, 0.5f * p.z + 0.1f, p.z + 2}, 1e-6f);
    float e = diffuse * atten, s = specular * atten;
    test::expectVec(out.d0, {e, e, e, e}, 1e-5f);
    test::expectVec(out.d1, {s, s, s, s}, 1e-5f);
    EXPECT_NEAR(out.fog, (fogEnd - eyeDist) / (fogEnd - fogStart), 1e-5f);
    EXPECT_EQ(out.written, kWrotePos | kWroteD0 | kWroteD1 | kWroteFog);
  }
  // The samples exercise both lit branches: a visible highlight and a light behind the surface.
  EXPECT_GE(specularSamples, 1);
  EXPECT_GE(shadowedSamples, 1);
  GlslResult g = emitGlsl(r.program);
  EXPECT_TRUE(g.error.empty());
  EXPECT_NE(g.source.find("vs11_lit("), std::string::npos);
}

}  // namespace
}  // namespace vs11
