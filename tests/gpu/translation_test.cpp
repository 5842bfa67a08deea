// The translation checked on the GPU: every vs_1_1 test shader, translated to
// GLSL and SPIR-V by vs11, runs on lavapipe through VertexCapture, and every
// output of every vertex is compared with the CPU interpreter.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "engine/render/vertex_capture.hpp"
#include "tests/support/gpu_test_context.hpp"
#include "vs11/assemble.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/input_mapping.hpp"
#include "vs11/interpreter.hpp"
#include "vs11/spirv_backend.hpp"

using namespace skinview;

namespace {

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Inputs that exercise the skinning shaders as their authors meant them: blend
// indices are D3DCOLOR-like multiples of 1/255 naming in-range bones (the
// shaders scale them by 765.01 = 3 registers per bone), weights in [0, 1],
// everything else in [-1, 1].
vs11::Vec4 randomInput(std::mt19937& rng, uint32_t reg, vs11::InputUsage usage) {
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  auto k = [&] { return static_cast<float>(std::uniform_int_distribution<int>(0, 27)(rng)) / 255.0f; };
  if (usage == vs11::InputUsage::BlendIndices || reg == 2) return {k(), k(), k(), k()};
  if (usage == vs11::InputUsage::BlendWeight) {
    std::uniform_real_distribution<float> w(0.0f, 1.0f);
    return {w(rng), w(rng), w(rng), w(rng)};
  }
  return {u(rng), u(rng), u(rng), usage == vs11::InputUsage::Position ? 1.0f : u(rng)};
}

struct Mismatch {
  double worst = 0.0;
  std::string where;
};

void checkShader(const std::filesystem::path& file) {
  SKINVIEW_REQUIRE_GPU(ctx);
  vs11::CompileOptions options;
  options.fileName = file.string();
  vs11::CompileResult compiled = vs11::compile(readFile(file), options);
  ASSERT_TRUE(compiled.ok()) << compiled.formatted();
  const vs11::Program& program = compiled.program;
  const auto bindings = vs11::resolveInputBindings(program);

  vs11::GlslOptions glsl;
  glsl.constantBinding = 0;
  glsl.captureBinding = 1;
  vs11::SpirvResult spirv = vs11::emitSpirv(program, glsl);
  ASSERT_TRUE(spirv.ok()) << spirv.error;

  constexpr uint32_t kVertices = 300;
  std::mt19937 rng(2024);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  std::vector<glm::vec4> constants(vs11::kDefaultConstants);
  for (glm::vec4& c : constants) c = {u(rng), u(rng), u(rng), u(rng)};

  // Per used input register: one float4 stream; the interpreter reads the same values.
  std::vector<vs11::Vec4> registers(size_t{kVertices} * vs11::kInputRegisters, vs11::Vec4{0, 0, 0, 1});
  std::vector<std::vector<vs11::Vec4>> streams;
  render::VertexCaptureJob job;
  for (uint32_t r = 0; r < vs11::kInputRegisters; ++r) {
    if (!bindings[r].used || !bindings[r].location) continue;
    std::vector<vs11::Vec4>& stream = streams.emplace_back(kVertices);
    for (uint32_t v = 0; v < kVertices; ++v) {
      stream[v] = randomInput(rng, r, bindings[r].semantic.usage);
      registers[size_t{v} * vs11::kInputRegisters + r] = stream[v];
    }
  }
  size_t s = 0;
  for (uint32_t r = 0; r < vs11::kInputRegisters; ++r) {
    if (!bindings[r].used || !bindings[r].location) continue;
    job.attributes.push_back({*bindings[r].location, VK_FORMAT_R32G32B32A32_SFLOAT, 16,
                              std::as_bytes(std::span<const vs11::Vec4>(streams[s++]))});
  }
  job.vertexSpirv = spirv.words;
  job.constants = constants;
  job.constantBinding = 0;
  job.captureBinding = 1;
  job.vertexCount = kVertices;
  job.vec4sPerVertex = vs11::kCaptureVec4sPerVertex;
  Result<std::vector<glm::vec4>> gpu = render::captureVertices(ctx->device, job);
  ASSERT_TRUE(gpu) << gpu.error();

  std::vector<vs11::VertexOutputs> cpu(kVertices);
  std::vector<vs11::Vec4> cpuConstants;
  for (const glm::vec4& c : constants) cpuConstants.push_back({c.x, c.y, c.z, c.w});
  vs11::runVertices(program, registers, cpuConstants, cpu);

  // Not a vacuous comparison: the shader really computed per-vertex positions.
  std::vector<float> xs;
  for (uint32_t v = 0; v < kVertices; ++v) xs.push_back((*gpu)[size_t{v} * vs11::kCaptureVec4sPerVertex].x);
  std::sort(xs.begin(), xs.end());
  EXPECT_GT(std::unique(xs.begin(), xs.end()) - xs.begin(), kVertices / 2) << "oPos hardly varies";

  Mismatch m;
  for (uint32_t v = 0; v < kVertices; ++v) {
    const auto expected = vs11::captureLayout(cpu[v]);
    for (uint32_t slot = 0; slot < vs11::kCaptureVec4sPerVertex; ++slot) {
      const glm::vec4 got = (*gpu)[size_t{v} * vs11::kCaptureVec4sPerVertex + slot];
      const float want[4] = {expected[slot].x, expected[slot].y, expected[slot].z, expected[slot].w};
      for (int c = 0; c < 4; ++c) {
        // Relative to the magnitude, absolute near zero (rsq, pow and exp are
        // not correctly rounded on either side).
        const double w = static_cast<double>(want[c]);
        const double err = std::abs(static_cast<double>(got[c]) - w) / std::max(1.0, std::abs(w));
        if (err > m.worst) {
          m.worst = err;
          m.where = "vertex " + std::to_string(v) + " slot " + std::to_string(slot) + " component " +
                    std::to_string(c) + ": gpu " + std::to_string(got[c]) + " cpu " + std::to_string(want[c]);
        }
      }
    }
  }
  std::printf("%s: %u vertices, largest relative difference GPU vs interpreter %.3g (%s)\n",
              file.filename().c_str(), kVertices, m.worst, m.where.c_str());
  EXPECT_LT(m.worst, 1e-5) << m.where;
}

const std::filesystem::path kData = std::filesystem::path(SKINVIEW_SOURCE_DIR) / "tests/vs11/data";

}  // namespace

TEST(TranslationOnGpu, SkinningShaderDx9) { checkShader(kData / "skin2_dx9.vsh"); }
TEST(TranslationOnGpu, SkinningShaderDx8) { checkShader(kData / "skin2_dx8.vsh"); }
TEST(TranslationOnGpu, PointLightDx8) { checkShader(kData / "point_light_dx8.vsh"); }

TEST(VertexCapture, RefusesAJobItCannotRun) {
  SKINVIEW_REQUIRE_GPU(ctx);
  render::VertexCaptureJob job;
  EXPECT_FALSE(render::captureVertices(ctx->device, job));
  std::vector<uint32_t> words = {0x07230203};
  job.vertexSpirv = words;
  job.vertexCount = 10;
  std::vector<std::byte> shortStream(16);
  job.attributes.push_back({0, VK_FORMAT_R32G32B32A32_SFLOAT, 16, shortStream});
  Result<std::vector<glm::vec4>> r = render::captureVertices(ctx->device, job);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().find("attribute 0 (location 0) holds 16 bytes"), std::string::npos) << r.error();
}
