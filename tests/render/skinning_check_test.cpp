// render::SkinningCheck, the verdict of `skinview compare`, on lavapipe:
// - it never fails correct work: the reference positions perturbed by random
//   offsets up to 1e-6 of the diagonal (ten times what lavapipe's float
//   skinning differs by, and more than -O3 or -march=native rounding moves a
//   CPU reference) pass every frame of every animation, for the arm,
//   CesiumMan, RiggedSimple and the 64-bone chain, at the default 320x240 and
//   at 640x480, although the perturbation flips the coverage of edge pixels;
// - it still fails a real error: one wrong bone index on one vertex of the
//   model is reported in the frames where it matters, naming that vertex.
// - pipelined (advance), its verdicts and pictures are those of one frame at
//   a time, and a check dropped with a frame in flight waits for it.
// The shader-side errors (swapped weights, palette base, transposed matrix,
// normals of the wrong bone) are tests/app/compare_cli_test.cpp's.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <random>
#include <string>

#include "engine/model/gltf_loader.hpp"
#include "engine/render/skinning_check.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/chain_rig.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/render/test_models.hpp"
#include "tests/support/gpu_test_context.hpp"

using namespace skinview;

namespace {

Result<scene::SkinnedModel> loadCase(const std::string& name) { return skinview::testing::loadTestModel(name); }

// The runtime of test model `name` (loadCase, then buildSkinnedRuntime).
Result<scene::SkinnedRuntime> loadRuntime(const std::string& name) {
  Result<scene::SkinnedModel> model = loadCase(name);
  if (!model) return model.failure();
  return scene::buildSkinnedRuntime(*model);
}

Result<vsskin::SkinningShader> loadShader(const std::string& name) {
  return vsskin::loadSkinningShader(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "shaders/skin" / name);
}

// Every frame of the first animation at 30 frames per second, ends included.
std::vector<float> frameTimes(const scene::SkinnedRuntime& runtime) {
  const float duration = runtime.animations.empty() ? 0.0f : runtime.animations[0].duration;
  std::vector<float> times;
  const int frames = static_cast<int>(std::floor(duration * 30.0f + 1e-4f));
  for (int f = 0; f <= frames; ++f) times.push_back(std::min(duration, static_cast<float>(f) / 30.0f));
  return times;
}

struct PerturbCase {
  const char* model;
  const char* shader;
  uint32_t width;
  uint32_t height;
};

std::string caseName(const ::testing::TestParamInfo<PerturbCase>& p) {
  std::string name = std::string(p.param.model) + "_" + std::to_string(p.param.width) + "x" + std::to_string(p.param.height);
  for (char& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return name;
}

class SkinningCheckPerturbed : public ::testing::TestWithParam<PerturbCase> {};

TEST_P(SkinningCheckPerturbed, EveryFramePassesWithTheReferenceMovedByUpTo1e6OfTheDiagonal) {
  const PerturbCase& c = GetParam();
  SKINVIEW_REQUIRE_GPU(ctx);
  Result<scene::SkinnedRuntime> runtime = loadRuntime(c.model);
  ASSERT_TRUE(runtime) << runtime.error();
  Result<vsskin::SkinningShader> shader = loadShader(c.shader);
  ASSERT_TRUE(shader) << shader.error();
  Result<scene::Bounds> bounds = scene::animationBounds(*runtime, size_t{0});
  ASSERT_TRUE(bounds) << bounds.error();
  render::SkinningCheckOptions options;
  options.size = {c.width, c.height};
  Result<render::SkinningCheck> check = render::SkinningCheck::create(ctx->device, *shader, *runtime, *bounds, options);
  ASSERT_TRUE(check) << check.error();
  EXPECT_TRUE(check->triangles().pass());

  // Offsets uniform in a ball of radius 1e-6 of the diagonal, fixed seed.
  const double radius = 1e-6 * check->diagonal();
  std::mt19937 random(12345);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  uint64_t forgiven = 0, strictFailures = 0;
  double largest = 0.0;
  const std::vector<float> times = frameTimes(*runtime);
  ASSERT_GE(times.size(), 30u);
  for (float t : times) {
    Result<std::vector<glm::mat4>> palette = scene::samplePalette(*runtime, size_t{0}, t);
    Result<scene::PosedMesh> reference = scene::poseShaderReference(*runtime, size_t{0}, t);
    ASSERT_TRUE(palette && reference);
    for (glm::vec3& p : reference->positions) {
      glm::dvec3 d;
      do {
        d = glm::dvec3(unit(random), unit(random), unit(random));
      } while (glm::length(d) > 1.0);
      p = glm::vec3(glm::dvec3(p) + radius * d);
    }
    Result<render::FrameVerdict> v = check->check(*palette, *reference);
    ASSERT_TRUE(v) << v.error();
    EXPECT_TRUE(v->pass()) << c.model << " at t=" << t << ": positions " << v->positions.max << " (tolerance "
                           << v->positions.tolerance << "), screen " << v->screen.max << " px, picture "
                           << v->picture->whole.summary() << ", off the edges " << v->picture->differingOffMask
                           << " differing, " << v->picture->unmatchedOffMask << " unmatched, first at ("
                           << v->picture->firstFailureX << ", " << v->picture->firstFailureY << ")";
    // The perturbation is really there (and below the tolerance).
    EXPECT_GT(v->positions.max, 0.1 * radius);
    largest = std::max(largest, v->positions.max);
    forgiven += v->picture->forgivenPixels;
    if (!v->picture->whole.pass) ++strictFailures;
  }
  // Figures for the log: how often the plain golden metric, which knows
  // nothing of edges, would have failed these correct frames.
  std::printf("%s %ux%u: %zu frames, largest position error %.3g (%.3g of the diagonal), %llu edge pixels forgiven, "
              "%llu frames the plain golden metric fails\n",
              c.model, c.width, c.height, times.size(), largest, largest / check->diagonal(),
              static_cast<unsigned long long>(forgiven), static_cast<unsigned long long>(strictFailures));
}

INSTANTIATE_TEST_SUITE_P(
    Models, SkinningCheckPerturbed,
    ::testing::Values(PerturbCase{"arm", "skin2_dx9.vsh", 320, 240}, PerturbCase{"arm", "skin2_dx9.vsh", 640, 480},
                      PerturbCase{"chain64", "skin2_dx9.vsh", 320, 240},
                      PerturbCase{"chain64", "skin4_dx8.vsh", 640, 480},
                      PerturbCase{"CesiumMan/CesiumMan.gltf", "skin4_dx9.vsh", 320, 240},
                      PerturbCase{"CesiumMan/CesiumMan.gltf", "skin4_dx8.vsh", 640, 480},
                      PerturbCase{"RiggedSimple/RiggedSimple.gltf", "skin2_dx9.vsh", 320, 240},
                      PerturbCase{"RiggedSimple/RiggedSimple.gltf", "skin2_dx8.vsh", 640, 480}),
    caseName);

TEST(SkinningCheckInjected, OneWrongBoneIndexOnOneVertexFailsNamingIt) {
  SKINVIEW_REQUIRE_GPU(ctx);
  Result<scene::SkinnedRuntime> runtime = loadRuntime("CesiumMan/CesiumMan.gltf");
  ASSERT_TRUE(runtime) << runtime.error();
  // The GPU gets a model whose vertex 1000 names, in its heaviest slot, a
  // bone three entries further on; the reference keeps the right one.
  constexpr size_t kVertex = 1000;
  scene::SkinnedRuntime wrong = *runtime;
  size_t heaviest = 0;
  for (size_t i = 1; i < wrong.influences; ++i) {
    if (wrong.weights[kVertex * wrong.influences + i] > wrong.weights[kVertex * wrong.influences + heaviest]) {
      heaviest = i;
    }
  }
  uint16_t& joint = wrong.joints[kVertex * wrong.influences + heaviest];
  joint = static_cast<uint16_t>((joint + 3) % wrong.paletteSize());
  Result<vsskin::SkinningShader> shader = loadShader("skin4_dx9.vsh");
  ASSERT_TRUE(shader) << shader.error();
  Result<scene::Bounds> bounds = scene::animationBounds(*runtime, size_t{0});
  ASSERT_TRUE(bounds);
  Result<render::SkinningCheck> check = render::SkinningCheck::create(ctx->device, *shader, wrong, *bounds);
  ASSERT_TRUE(check) << check.error();
  size_t failed = 0;
  const std::vector<float> times = frameTimes(*runtime);
  for (float t : times) {
    Result<std::vector<glm::mat4>> palette = scene::samplePalette(wrong, size_t{0}, t);
    Result<scene::PosedMesh> reference = scene::poseShaderReference(*runtime, size_t{0}, t);
    ASSERT_TRUE(palette && reference);
    Result<render::FrameVerdict> v = check->check(*palette, *reference);
    ASSERT_TRUE(v) << v.error();
    if (v->pass()) continue;
    ++failed;
    // Only that vertex is wrong, and it is the one named.
    EXPECT_FALSE(v->positions.pass()) << "t=" << t;
    EXPECT_EQ(v->positions.first, static_cast<int64_t>(kVertex)) << "t=" << t;
    EXPECT_EQ(v->positions.failing, 1u) << "t=" << t;  // it is in one batch, once
  }
  EXPECT_GT(failed, times.size() / 2) << "the wrong bone should be caught in most frames";
}

// Every figure of a verdict, and the pictures' bytes, as one comparable row.
struct VerdictRow {
  std::vector<double> figures;
  std::vector<uint8_t> gpuPixels, cpuPixels;
  bool operator==(const VerdictRow&) const = default;
};

VerdictRow rowOf(const render::FrameVerdict& v, const render::SkinningCheck& check) {
  VerdictRow row;
  for (const vsskin::Finding* f : {&v.positions, &v.screen, &v.depth}) {
    row.figures.insert(row.figures.end(), {f->max, f->rms, static_cast<double>(f->failing), static_cast<double>(f->first)});
  }
  for (const vsskin::Finding& f : v.outputs) row.figures.insert(row.figures.end(), {f.max, f.rms});
  row.figures.insert(row.figures.end(), {static_cast<double>(v.picture->differingOffMask),
                                         static_cast<double>(v.picture->unmatchedOffMask),
                                         static_cast<double>(v.picture->forgivenPixels)});
  row.gpuPixels = check.gpuPicture().pixels;
  row.cpuPixels = check.cpuPicture().pixels;
  return row;
}

TEST(SkinningCheckPipelined, VerdictsAreThoseOfOneFrameAtATime) {
  SKINVIEW_REQUIRE_GPU(ctx);
  Result<scene::SkinnedRuntime> runtime = loadRuntime("CesiumMan/CesiumMan.gltf");
  ASSERT_TRUE(runtime) << runtime.error();
  Result<vsskin::SkinningShader> shader = loadShader("skin4_dx9.vsh");
  ASSERT_TRUE(shader) << shader.error();
  Result<scene::Bounds> bounds = scene::animationBounds(*runtime, size_t{0});
  ASSERT_TRUE(bounds);
  // Each frame's inputs, made once and kept (advance reads them late).
  const std::vector<float> times = frameTimes(*runtime);
  std::vector<std::vector<glm::mat4>> palettes;
  std::vector<scene::PosedMesh> references;
  for (float t : times) {
    Result<std::vector<glm::mat4>> palette = scene::samplePalette(*runtime, size_t{0}, t);
    Result<scene::PosedMesh> reference = scene::poseShaderReference(*runtime, size_t{0}, t);
    ASSERT_TRUE(palette && reference);
    palettes.push_back(std::move(palette).value());
    references.push_back(std::move(reference).value());
  }
  Result<render::SkinningCheck> check = render::SkinningCheck::create(ctx->device, *shader, *runtime, *bounds);
  ASSERT_TRUE(check) << check.error();
  std::vector<VerdictRow> alone;
  for (size_t i = 0; i < times.size(); ++i) {
    Result<render::FrameVerdict> v = check->check(palettes[i], references[i]);
    ASSERT_TRUE(v) << v.error();
    alone.push_back(rowOf(*v, *check));
  }
  std::vector<VerdictRow> pipelined;
  for (size_t i = 0; i <= times.size(); ++i) {
    const render::FrameInput input{i < times.size() ? std::span<const glm::mat4>(palettes[i]) : std::span<const glm::mat4>(),
                                   i < times.size() ? &references[i] : nullptr, {}};
    Result<std::optional<render::FrameVerdict>> v = check->advance(i < times.size() ? &input : nullptr);
    ASSERT_TRUE(v) << v.error();
    ASSERT_EQ(v->has_value(), i > 0) << "frame " << i;
    if (i == 1) {
      // Not one frame at a time while one is in flight.
      Result<render::FrameVerdict> refused = check->check(palettes[0], references[0]);
      ASSERT_FALSE(refused);
      EXPECT_NE(refused.error().find("in flight"), std::string::npos) << refused.error();
    }
    if (*v) pipelined.push_back(rowOf(**v, *check));
  }
  ASSERT_EQ(pipelined.size(), alone.size());
  for (size_t i = 0; i < alone.size(); ++i) EXPECT_TRUE(pipelined[i] == alone[i]) << "frame " << i;
  // The frames differ from each other: the comparison above could fail.
  EXPECT_FALSE(alone.front().gpuPixels == alone[alone.size() / 2].gpuPixels);
}

TEST(SkinningCheckPipelined, ACheckDroppedWithAFrameInFlightWaitsForIt) {
  SKINVIEW_REQUIRE_GPU(ctx);
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(scene::makeArmModel());
  ASSERT_TRUE(runtime) << runtime.error();
  Result<vsskin::SkinningShader> shader = loadShader("skin2_dx9.vsh");
  ASSERT_TRUE(shader) << shader.error();
  Result<scene::Bounds> bounds = scene::animationBounds(*runtime, size_t{0});
  ASSERT_TRUE(bounds);
  Result<std::vector<glm::mat4>> palette = scene::samplePalette(*runtime, size_t{0}, 0.5f);
  Result<scene::PosedMesh> reference = scene::poseShaderReference(*runtime, size_t{0}, 0.5f);
  ASSERT_TRUE(palette && reference);
  {
    Result<render::SkinningCheck> check = render::SkinningCheck::create(ctx->device, *shader, *runtime, *bounds);
    ASSERT_TRUE(check) << check.error();
    const render::FrameInput input{*palette, &*reference, {}};
    Result<std::optional<render::FrameVerdict>> started = check->advance(&input);
    ASSERT_TRUE(started) << started.error();
    EXPECT_FALSE(started->has_value());
    // Moved while in flight: only the new owner waits.
    render::SkinningCheck moved = std::move(*check);
  }  // destroyed in flight: the validation layer reports a destroyed object still in use, failing the test
  const render::FrameInput bad{*palette, nullptr, {}};
  Result<render::SkinningCheck> again = render::SkinningCheck::create(ctx->device, *shader, *runtime, *bounds);
  ASSERT_TRUE(again) << again.error();
  Result<std::optional<render::FrameVerdict>> refused = again->advance(&bad);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("without its reference"), std::string::npos) << refused.error();
}

}  // namespace
