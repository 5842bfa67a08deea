// vsskin/output_check: the per-vertex half of `skinview compare`'s verdict on
// records made by hand (the GPU runs are tests/render/skinning_check_test.cpp's).
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <vector>

#include "engine/vsskin/output_check.hpp"
#include "engine/vsskin/skinning_shader.hpp"

using namespace skinview;
using vsskin::OutputRecord;

namespace {

OutputRecord record(const vs11::Vec4& pos, const vs11::Vec4& d0 = {}, const vs11::Vec4& t0 = {}) {
  OutputRecord r{};
  r[vsskin::kRecordPosition] = pos;
  r[vsskin::kRecordColor0] = d0;
  r[vsskin::kRecordTexcoord0] = t0;
  return r;
}

TEST(OutputCheck, WrittenOutputsOfOurShader) {
  Result<vsskin::SkinningShader> shader =
      vsskin::loadSkinningShader(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "shaders/skin/skin4_dx9.vsh");
  ASSERT_TRUE(shader) << shader.error();
  const auto written = vsskin::writtenOutputs(shader->program);
  EXPECT_EQ(written[vsskin::kRecordPosition], vs11::kMaskAll);
  EXPECT_EQ(written[vsskin::kRecordColor0], vs11::kMaskAll);
  EXPECT_EQ(written[vsskin::kRecordColor0 + 1], vs11::kMaskAll);
  EXPECT_EQ(written[vsskin::kRecordTexcoord0], vs11::kMaskX | vs11::kMaskY);
  EXPECT_EQ(written[vsskin::kRecordTexcoord0 + 1], 0);
  EXPECT_EQ(written[vsskin::kRecordFogPoint], 0);
}

TEST(OutputCheck, PositionsNameTheLowestModelVertexBeyondTolerance) {
  const std::vector<glm::vec3> reference = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  // Batched vertices in another order, model vertex 1 twice (a batch seam).
  const std::vector<uint32_t> source = {3, 1, 2, 1, 0};
  std::vector<OutputRecord> got = {record({0, 0, 1.5f, 1}), record({1, 0, 0, 1}), record({0, 1, 0, 1}),
                                   record({1.25f, 0, 0, 1}), record({0, 0, 0, 1})};
  vsskin::Finding f = vsskin::checkPositions(got, source, reference, 1e-3);
  EXPECT_FALSE(f.pass());
  EXPECT_EQ(f.failing, 2u);
  EXPECT_EQ(f.first, 1);  // vertex 1's second copy, though vertex 3 comes first in batch order
  EXPECT_DOUBLE_EQ(f.got.x, 1.25);
  EXPECT_DOUBLE_EQ(f.want.x, 1.0);
  EXPECT_DOUBLE_EQ(f.max, 0.5);
  EXPECT_EQ(f.checked, 5u);
  // Within tolerance everywhere, and a NaN counted as an infinite error.
  got[0] = record({0, 0, 1.0004f, 1});
  got[3] = record({1, 0, 0, 1});
  EXPECT_TRUE(vsskin::checkPositions(got, source, reference, 1e-3).pass());
  got[2] = record({std::numeric_limits<float>::quiet_NaN(), 1, 0, 1});
  f = vsskin::checkPositions(got, source, reference, 1e-3);
  EXPECT_EQ(f.first, 2);
  EXPECT_TRUE(std::isinf(f.max));
}

TEST(OutputCheck, ClipToScreenFollowsTheEnginesViewport) {
  glm::dvec3 s = vsskin::clipToScreen({0, 0, 0.5, 1}, 320, 240);
  EXPECT_DOUBLE_EQ(s.x, 160);
  EXPECT_DOUBLE_EQ(s.y, 120);
  EXPECT_DOUBLE_EQ(s.z, 0.5);
  s = vsskin::clipToScreen({-2, 2, 1, 2}, 320, 240);  // clip y = +w is the top row
  EXPECT_DOUBLE_EQ(s.x, 0);
  EXPECT_DOUBLE_EQ(s.y, 0);
  EXPECT_TRUE(std::isnan(vsskin::clipToScreen({0, 0, 0, 0}, 320, 240).x));
  EXPECT_TRUE(std::isnan(vsskin::clipToScreen({0, 0, 0, -1}, 320, 240).x));
}

TEST(OutputCheck, ScreenAndDepthClearTheVerticesThatFail) {
  const glm::dmat4 identity(1.0);
  const std::vector<glm::vec3> reference = {{0, 0, 0.5f}, {0.5f, 0.5f, 0.25f}};
  const std::vector<glm::dvec3> screen = vsskin::projectToScreen(reference, identity, 100, 100);
  EXPECT_DOUBLE_EQ(screen[1].x, 75);
  EXPECT_DOUBLE_EQ(screen[1].y, 25);
  const std::vector<uint32_t> source = {0, 1};
  const std::vector<OutputRecord> got = {record({0, 0, 0.5f, 1}), record({0.5f, 0.5f, 0.26f, 1})};
  std::vector<uint8_t> ok(2, 1);
  const vsskin::ScreenFindings f = vsskin::checkScreen(got, source, screen, 100, 100, 0.01, 1e-4, ok);
  EXPECT_TRUE(f.screen.pass());
  EXPECT_FALSE(f.depth.pass());
  EXPECT_EQ(f.depth.first, 1);
  EXPECT_EQ(ok, (std::vector<uint8_t>{1, 0}));
}

TEST(OutputCheck, ColoursAreComparedSaturatedAndTheRestRelativeAboveOne) {
  std::array<uint8_t, vs11::kCaptureVec4sPerVertex> written{};
  written[vsskin::kRecordColor0] = vs11::kMaskAll;
  written[vsskin::kRecordTexcoord0] = vs11::kMaskX;
  const std::vector<uint32_t> gotSource = {0, 1, 2};
  const std::vector<uint32_t> wantSource = {2, 1, 0};  // the reference in another order
  // Vertex 0: a colour over 1 on both sides (the rasterizer sees 1 either way).
  // Vertex 1: a texture coordinate of 1000, 0.05 off (5e-5 relative).
  // Vertex 2: a colour 0.002 off, beyond a quarter of an 8-bit step.
  const std::vector<OutputRecord> got = {record({}, {1.5f, 0.5f, 0, 1}, {0.5f, 0, 0, 0}),
                                         record({}, {0.2f, 0.2f, 0.2f, 1}, {1000.05f, 0, 0, 0}),
                                         record({}, {0.502f, 0, 0, 1}, {0, 0, 0, 0})};
  const std::vector<OutputRecord> want = {record({}, {0.5f, 0, 0, 1}, {0, 7, 0, 0}),
                                          record({}, {0.2f, 0.2f, 0.2f, 1}, {1000.0f, 0, 0, 0}),
                                          record({}, {1.0f, 0.5f, 0, 1}, {0.5f, 0, 0, 0})};
  const std::vector<vsskin::Finding> f =
      vsskin::checkOutputs(got, gotSource, want, wantSource, 3, written, vsskin::OutputTolerances{});
  ASSERT_EQ(f.size(), 2u);  // oD0 and oT0 only: nothing else is written
  EXPECT_EQ(f[0].name, "oD0");
  EXPECT_EQ(f[0].failing, 1u);
  EXPECT_EQ(f[0].first, 2);
  EXPECT_NEAR(f[0].max, 0.002, 1e-6);
  EXPECT_EQ(f[1].name, "oT0");
  EXPECT_TRUE(f[1].pass()) << f[1].max;  // only x is written: want.y = 7 does not count
  // A model vertex the reference lacks fails.
  const std::vector<vsskin::Finding> missing =
      vsskin::checkOutputs(got, gotSource, std::span(want).first(2), std::span(wantSource).first(2), 3, written, {});
  EXPECT_EQ(missing[0].first, 0);
}

TEST(OutputCheck, TrianglesMustBeTheModelsInAnyOrderAndRotation) {
  const std::vector<uint32_t> model = {0, 1, 2, 2, 1, 3};
  vsskin::BatchedMesh batched;
  batched.sourceVertex = {3, 2, 1, 0, 2};
  batched.indices = {1, 2, 0, 2, 4, 3};  // (2, 1, 3) and (1, 2, 0) as model vertices
  EXPECT_TRUE(vsskin::checkTriangles(batched, model).pass());
  batched.indices = {1, 2, 0, 2, 3, 4};  // the second drawn backwards: (1, 0, 2)
  vsskin::Finding f = vsskin::checkTriangles(batched, model);
  EXPECT_FALSE(f.pass());
  EXPECT_EQ(f.first, 0);  // model triangle 0 is not drawn
  EXPECT_EQ(f.want, glm::dvec4(0, 1, 2, 0));
  batched.indices = {1, 2, 0};  // one missing
  f = vsskin::checkTriangles(batched, model);
  EXPECT_EQ(f.first, 0);
  EXPECT_EQ(f.failing, 1u);
}

}  // namespace
