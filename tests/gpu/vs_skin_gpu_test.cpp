// GPU skinning through translated vs_1_1 shaders (engine/render/vs_skin_*),
// checked on lavapipe: the captured outputs of every batched vertex against
// the C++ reference skinner (positions) and the vs11 interpreter (every
// output), and rendered frames against each other (DX8 D3DCOLOR vs DX9 UBYTE4
// indices; the chain rig in three batches vs one). Bad input fails with a
// readable message.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/offscreen_target.hpp"
#include "engine/image/image_compare.hpp"
#include "engine/image/png_io.hpp"
#include "engine/model/gltf_loader.hpp"
#include "engine/render/vs_skin_capture.hpp"
#include "engine/render/vs_skin_renderer.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/chain_rig.hpp"
#include "engine/view/camera.hpp"
#include "tests/support/gpu_test_context.hpp"

namespace skinview::render {
namespace {

// One capture, made and run once: `shader` over `mesh` with this frame's
// palette and scene constants (record v belongs to batched vertex v).
Result<std::vector<CaptureRecord>> captureSkinnedOutputs(const gpu::Device& device, const vsskin::SkinningShader& shader,
                                                         const vsskin::PreparedMesh& mesh,
                                                         std::span<const glm::mat4> palette,
                                                         const vsskin::SceneConstants& scene) {
  Result<VsSkinCapture> capture = VsSkinCapture::create(device, shader, mesh);
  if (!capture) return capture.failure();
  const std::span<const CaptureRecord> records = capture->run(palette, scene);
  return std::vector<CaptureRecord>(records.begin(), records.end());
}

const std::string kShaders = std::string(SKINVIEW_SOURCE_DIR) + "/shaders/skin/";
const std::filesystem::path kOutput = SKINVIEW_TEST_OUTPUT_DIR;

vsskin::SkinningShader load(const std::string& path, uint32_t constants = 96) {
  Result<vsskin::SkinningShader> s = vsskin::loadSkinningShader(path, std::nullopt, constants);
  EXPECT_TRUE(s) << s.error();
  return std::move(s).value();
}

scene::SkinnedRuntime runtimeOf(const scene::SkinnedModel& m) {
  Result<scene::SkinnedRuntime> r = scene::buildSkinnedRuntime(m);
  EXPECT_TRUE(r) << r.error();
  return std::move(r).value();
}

vsskin::PreparedMesh prepare(const vsskin::SkinningShader& s, const scene::SkinnedRuntime& r) {
  Result<vsskin::PreparedMesh> m = vsskin::prepareMesh(s, r);
  EXPECT_TRUE(m) << m.error();
  return std::move(m).value();
}

struct Case {
  const char* model;  // "arm" or "chain64"
  const char* shader;
  uint32_t constants;
  std::vector<float> times;
};

const std::vector<Case>& cases() {
  static const std::vector<Case> c = {
      {"arm", "skin4_dx9.vsh", 96, {0.0f, 1.3f, 2.0f, 3.1f}},
      {"arm", "skin4_dx8.vsh", 96, {0.0f, 1.3f, 2.0f, 3.1f}},
      {"chain64", "skin2_dx9.vsh", 96, {0.0f, 0.45f, 1.7f}},
      {"chain64", "skin2_dx9.vsh", 256, {0.0f, 0.45f, 1.7f}},
  };
  return c;
}

const scene::SkinnedRuntime& model(const std::string& name) {
  static const scene::SkinnedRuntime arm = runtimeOf(scene::makeArmModel());
  static const scene::SkinnedRuntime chain = runtimeOf(scene::makeChainRig(64));
  return name == "arm" ? arm : chain;
}

std::string label(const Case& c, float t) {
  return std::string(c.model) + " " + c.shader + " " + std::to_string(c.constants) + " constants at " + std::to_string(t);
}

// A lit, perspective scene framing `r` over its animation (what a frame uses).
vsskin::SceneConstants litScene(const scene::SkinnedRuntime& r, float aspect) {
  Result<scene::Bounds> bounds = scene::animationBounds(r, size_t{0});
  EXPECT_TRUE(bounds) << bounds.error();
  const view::OrbitCamera camera = view::frameBounds(*bounds, aspect);
  vsskin::SceneConstants s;
  s.view = camera.view();
  s.projection = camera.projection(aspect);
  s.towardLight = glm::normalize(glm::vec3(-0.45f, 0.75f, 0.5f));
  s.diffuse = glm::vec4(0.86f, 0.60f, 0.45f, 0.0f);
  s.ambient = glm::vec4(0.16f, 0.14f, 0.16f, 1.0f);
  return s;
}

TEST(VsSkinGpu, CapturedPositionsMatchTheReferenceSkinner) {
  SKINVIEW_REQUIRE_GPU(ctx);
  for (const Case& c : cases()) {
    const scene::SkinnedRuntime& r = model(c.model);
    const vsskin::SkinningShader shader = load(kShaders + c.shader, c.constants);
    const vsskin::PreparedMesh mesh = prepare(shader, r);
    if (std::string(c.model) == "chain64") {
      EXPECT_EQ(mesh.batched.batches.size() > 1, c.constants == 96) << c.constants;
    }
    double worstRelative = 0.0;
    for (float t : c.times) {
      auto palette = scene::samplePalette(r, size_t{0}, t);
      auto posed = scene::poseReference(r, size_t{0}, t);
      ASSERT_TRUE(palette && posed);
      const vsskin::SceneConstants identity;  // oPos is the model-space position
      Result<std::vector<CaptureRecord>> gpu = captureSkinnedOutputs(ctx->device, shader, mesh, *palette, identity);
      ASSERT_TRUE(gpu) << gpu.error();
      ASSERT_EQ(gpu->size(), mesh.batched.vertexCount());
      glm::dvec3 lo(INFINITY), hi(-INFINITY);
      for (const glm::vec3& p : posed->positions) {
        lo = glm::min(lo, glm::dvec3(p));
        hi = glm::max(hi, glm::dvec3(p));
      }
      const double diagonal = glm::length(hi - lo);
      double worst = 0.0;
      for (size_t v = 0; v < gpu->size(); ++v) {
        const vs11::Vec4& p = (*gpu)[v][0];
        const glm::dvec3 want(posed->positions[mesh.batched.sourceVertex[v]]);
        worst = std::max(worst, glm::length(glm::dvec3(p.x, p.y, p.z) - want));
        ASSERT_EQ(p.w, 1.0f) << label(c, t) << " vertex " << v;
      }
      EXPECT_LE(worst, 1e-5 * diagonal) << label(c, t);
      worstRelative = std::max(worstRelative, worst / diagonal);
    }
    std::cout << "[ gpu vs reference ] " << c.model << " " << c.shader << " " << c.constants << " constants, "
              << mesh.batched.batches.size() << " batches: max |oPos - reference| = " << worstRelative
              << " of the bounding-box diagonal\n";
  }
}

// Captures of one shader share one pipeline (llvmpipe compiles the shader
// once), and each still captures its own pose with its own constants; a
// capture of another shader, even with the same vertex layout, gets its own.
TEST(VsSkinGpu, CapturesOfOneShaderShareAPipelineAndKeepTheirOwnRecords) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const scene::SkinnedRuntime& r = model("chain64");
  const vsskin::SkinningShader shader = load(kShaders + "skin2_dx9.vsh");
  const vsskin::PreparedMesh mesh = prepare(shader, r);
  Result<VsSkinCapture> first = VsSkinCapture::create(ctx->device, shader, mesh);
  ASSERT_TRUE(first) << first.error();
  Result<VsSkinCapture> second = VsSkinCapture::create(ctx->device, shader, mesh, &*first);
  ASSERT_TRUE(second) << second.error();
  EXPECT_TRUE(second->sharesPipelineWith(*first));
  auto early = scene::samplePalette(r, size_t{0}, 0.2f);
  auto late = scene::samplePalette(r, size_t{0}, 1.4f);
  ASSERT_TRUE(early && late);
  const vsskin::SceneConstants identity;
  const std::span<const CaptureRecord> a = first->run(*early, identity);
  const std::span<const CaptureRecord> b = second->run(*late, identity);
  // Each equals a capture made on its own, bit for bit.
  Result<std::vector<CaptureRecord>> aloneEarly = captureSkinnedOutputs(ctx->device, shader, mesh, *early, identity);
  Result<std::vector<CaptureRecord>> aloneLate = captureSkinnedOutputs(ctx->device, shader, mesh, *late, identity);
  ASSERT_TRUE(aloneEarly && aloneLate);
  ASSERT_EQ(a.size(), aloneEarly->size());
  EXPECT_EQ(std::memcmp(a.data(), aloneEarly->data(), a.size_bytes()), 0);
  EXPECT_EQ(std::memcmp(b.data(), aloneLate->data(), b.size_bytes()), 0);
  EXPECT_NE(std::memcmp(a.data(), b.data(), a.size_bytes()), 0) << "the two poses differ";

  // skin2_dx9 with 256 constants: the same stream layout, another program.
  const vsskin::SkinningShader wider = load(kShaders + "skin2_dx9.vsh", 256);
  const vsskin::PreparedMesh widerMesh = prepare(wider, r);
  Result<VsSkinCapture> third = VsSkinCapture::create(ctx->device, wider, widerMesh, &*first);
  ASSERT_TRUE(third) << third.error();
  EXPECT_FALSE(third->sharesPipelineWith(*first)) << "another constant file is another shader";
  Result<VsSkinCapture> fourth = VsSkinCapture::create(ctx->device, wider, widerMesh, &*third);
  ASSERT_TRUE(fourth) << fourth.error();
  EXPECT_TRUE(fourth->sharesPipelineWith(*third));
}

TEST(VsSkinGpu, CaptureMatchesTheInterpreterForEveryOutput) {
  SKINVIEW_REQUIRE_GPU(ctx);
  for (const Case& c : cases()) {
    const scene::SkinnedRuntime& r = model(c.model);
    const vsskin::SkinningShader shader = load(kShaders + c.shader, c.constants);
    const vsskin::PreparedMesh mesh = prepare(shader, r);
    const vsskin::SceneConstants lit = litScene(r, 4.0f / 3.0f);
    double worst = 0.0;  // |gpu - cpu| / max(1, |cpu|), per component
    for (float t : c.times) {
      auto palette = scene::samplePalette(r, size_t{0}, t);
      ASSERT_TRUE(palette);
      Result<std::vector<CaptureRecord>> gpu = captureSkinnedOutputs(ctx->device, shader, mesh, *palette, lit);
      ASSERT_TRUE(gpu) << gpu.error();
      const std::vector<vs11::VertexOutputs> cpu = vsskin::runShaderOnCpu(shader, mesh, *palette, lit);
      ASSERT_EQ(gpu->size(), cpu.size());
      for (size_t v = 0; v < cpu.size(); ++v) {
        const CaptureRecord want = vs11::captureLayout(cpu[v]);
        for (size_t slot = 0; slot < want.size(); ++slot) {
          for (unsigned k = 0; k < 4; ++k) {
            const double w = want[slot][k], g = (*gpu)[v][slot][k];
            const double e = std::abs(g - w) / std::max(1.0, std::abs(w));
            worst = std::max(worst, e);
            ASSERT_LE(e, 1e-6) << label(c, t) << " vertex " << v << " slot " << slot << "." << "xyzw"[k] << ": gpu "
                               << g << ", interpreter " << w;
          }
        }
      }
    }
    std::cout << "[ gpu vs interpreter ] " << c.model << " " << c.shader << " " << c.constants
              << " constants: max relative difference " << worst << "\n";
  }
}

// One frame of a VsSkinRenderer into an OffscreenTarget, read back.
class Frame {
 public:
  Frame(const gpu::Device& device, VkExtent2D size) : device_(device) {
    Result<gpu::OffscreenTarget> target = gpu::createOffscreenTarget(device, size);
    EXPECT_TRUE(target) << target.error();
    target_ = std::move(target).value();
    pool_ = gpu::createCommandPool(device);
    fence_ = gpu::createFence(device);
  }

  const gpu::OffscreenTarget& target() const { return target_; }

  image::Rgba8Image render(const VsSkinRenderer& renderer) {
    const VkCommandBuffer cmd = gpu::allocateCommandBuffer(device_, pool_);  // freed with the pool
    VkCommandBufferBeginInfo begin{};
    begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
    begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
    VK_CHECK(vkBeginCommandBuffer(cmd, &begin));
    VkClearValue clears[2]{};
    clears[0].color = {{0.1f, 0.1f, 0.12f, 1.0f}};
    clears[1].depthStencil = {1.0f, 0};
    VkRenderPassBeginInfo pass{};
    pass.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
    pass.renderPass = target_.renderPass();
    pass.framebuffer = target_.framebuffer();
    pass.renderArea = {{0, 0}, target_.extent()};
    pass.clearValueCount = 2;
    pass.pClearValues = clears;
    vkCmdBeginRenderPass(cmd, &pass, VK_SUBPASS_CONTENTS_INLINE);
    renderer.record(cmd, target_.extent());
    vkCmdEndRenderPass(cmd);
    target_.recordReadback(cmd);
    VK_CHECK(vkEndCommandBuffer(cmd));
    gpu::submitAndWait(device_, cmd, fence_);
    return target_.readPixels();
  }

 private:
  const gpu::Device& device_;
  gpu::OffscreenTarget target_;
  gpu::CommandPool pool_;
  gpu::Fence fence_;
};

constexpr VkExtent2D kSize{256, 192};

// Renders `r` with `shaderFile` at time `t`; also writes it under the test
// output folder as `png` for a look.
image::Rgba8Image renderSkinned(const gpu::Device& device, const scene::SkinnedRuntime& r,
                                const std::string& shaderFile, uint32_t constants, float t, const std::string& png,
                                size_t* batches = nullptr) {
  Frame frame(device, kSize);
  const vsskin::SkinningShader shader = load(shaderFile, constants);
  const vsskin::PreparedMesh mesh = prepare(shader, r);
  Result<VsSkinRenderer> renderer =
      VsSkinRenderer::create(device, frame.target().renderPass(), shader, mesh, *r.materials);
  EXPECT_TRUE(renderer) << renderer.error();
  if (!renderer) return {};
  if (batches) *batches = renderer->batchCount();
  auto palette = scene::samplePalette(r, size_t{0}, t);
  EXPECT_TRUE(palette);
  renderer->setFrame(*palette, litScene(r, static_cast<float>(kSize.width) / static_cast<float>(kSize.height)));
  image::Rgba8Image img = frame.render(*renderer);
  // Two frames through the same renderer: the constants are rewritten in place.
  renderer->setFrame(*palette, litScene(r, static_cast<float>(kSize.width) / static_cast<float>(kSize.height)));
  EXPECT_EQ(frame.render(*renderer).pixels, img.pixels) << png << ": a second identical frame differs";
  auto written = image::writePng(kOutput / png, img);
  EXPECT_TRUE(written) << written.error();
  return img;
}

// The fraction of pixels that are not the clear colour.
double coverage(const image::Rgba8Image& img) {
  const uint8_t clear[4] = {26, 26, 31, 255};  // 0.1, 0.1, 0.12, 1 in UNORM8
  size_t covered = 0;
  for (size_t p = 0; p < img.pixelCount(); ++p) {
    if (!std::equal(clear, clear + 4, &img.pixels[p * 4])) ++covered;
  }
  return img.pixelCount() ? static_cast<double>(covered) / static_cast<double>(img.pixelCount()) : 0.0;
}

TEST(VsSkinGpu, ArmRendersWithD3DColorAndUByte4IndicesAreByteIdentical) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const scene::SkinnedRuntime& arm = model("arm");
  for (float t : {0.0f, 1.5f}) {
    const std::string at = std::to_string(static_cast<int>(t * 10));
    const image::Rgba8Image dx8 = renderSkinned(ctx->device, arm, kShaders + "skin4_dx8.vsh", 96, t, "arm_dx8_" + at + ".png");
    const image::Rgba8Image dx9 = renderSkinned(ctx->device, arm, kShaders + "skin4_dx9.vsh", 96, t, "arm_dx9_" + at + ".png");
    EXPECT_GT(coverage(dx9), 0.05) << "the arm should fill part of the frame";
    EXPECT_EQ(dx8.width, dx9.width);
    EXPECT_TRUE(dx8.pixels == dx9.pixels) << "at " << t << ": " << image::compareImages(dx8, dx9).summary();
  }
}

TEST(VsSkinGpu, ChainRigInThreeBatchesRendersLikeOneBatch) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const scene::SkinnedRuntime& chain = model("chain64");
  for (float t : {0.45f, 1.7f}) {
    const std::string at = std::to_string(static_cast<int>(t * 100));
    size_t split = 0, whole = 0;
    const image::Rgba8Image a =
        renderSkinned(ctx->device, chain, kShaders + "skin2_dx9.vsh", 96, t, "chain_96_" + at + ".png", &split);
    const image::Rgba8Image b =
        renderSkinned(ctx->device, chain, kShaders + "skin2_dx9.vsh", 256, t, "chain_256_" + at + ".png", &whole);
    EXPECT_EQ(split, 3u);
    EXPECT_EQ(whole, 1u);
    EXPECT_GT(coverage(b), 0.003);  // a thin tube
    // The same positions, colours and triangles in the same order: the frames
    // are expected to be byte-identical, not merely within the golden tolerance.
    const image::CompareResult cmp = image::compareImages(a, b);
    EXPECT_TRUE(cmp.exact) << "at " << t << ": " << cmp.summary();
  }
}

// The material path: CesiumMan's base colour texture through set 1 and the
// factor push constant (the other tests draw the default look).
TEST(VsSkinGpu, TexturedGltfModelRenders) {
  SKINVIEW_REQUIRE_GPU(ctx);
  Result<scene::SkinnedModel> man =
      model::loadGltfModel(std::string(SKINVIEW_SOURCE_DIR) + "/../shared/models/CesiumMan/CesiumMan.gltf");
  ASSERT_TRUE(man) << man.error();
  const scene::SkinnedRuntime r = runtimeOf(*man);
  ASSERT_FALSE(r.materials->textures.empty());
  const image::Rgba8Image img = renderSkinned(ctx->device, r, kShaders + "skin4_dx9.vsh", 96, 0.5f, "cesium_man.png");
  EXPECT_GT(coverage(img), 0.02);
}

std::filesystem::path writeShader(const std::string& name, const std::string& text) {
  std::filesystem::create_directories(kOutput);
  const std::filesystem::path p = kOutput / name;
  std::ofstream(p) << text;
  return p;
}

// skin4_dx9.vsh without its texture coordinate: no dcl_texcoord0, no oT0
// write, yet the interface still says "@input texcoord v7".
std::string withoutTexcoordRead() {
  std::ifstream in(kShaders + "skin4_dx9.vsh");
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.find("dcl_texcoord0") != std::string::npos || line.find("mov oT0") != std::string::npos) continue;
    text += line + "\n";
  }
  EXPECT_NE(text.find("@input texcoord v7"), std::string::npos);
  return text;
}

// An input the program reads but the interface does not describe (so the
// stream lacks it) reads (0, 0, 0, 1) on the GPU, as in the interpreter.
TEST(VsSkinGpu, AnInputTheStreamLacksReadsTheDefault) {
  SKINVIEW_REQUIRE_GPU(ctx);
  std::ifstream in(kShaders + "skin4_dx9.vsh");
  std::string text, line;
  while (std::getline(in, line)) {
    if (line.find("mov oD1") != std::string::npos) line = "mov oD1, v5";
    text += line + "\n";
    if (line.find("dcl_position") != std::string::npos) text += "dcl_color v5\n";
  }
  const vsskin::SkinningShader shader = load(writeShader("reads_color.vsh", text).string());
  const scene::SkinnedRuntime& arm = model("arm");
  const vsskin::PreparedMesh mesh = prepare(shader, arm);
  auto palette = scene::samplePalette(arm, size_t{0}, 1.0f);
  ASSERT_TRUE(palette);
  Result<std::vector<CaptureRecord>> gpu = captureSkinnedOutputs(ctx->device, shader, mesh, *palette, {});
  ASSERT_TRUE(gpu) << gpu.error();
  const std::vector<vs11::VertexOutputs> cpu = vsskin::runShaderOnCpu(shader, mesh, *palette, {});
  ASSERT_EQ(gpu->size(), cpu.size());
  for (size_t v = 0; v < cpu.size(); ++v) {
    ASSERT_EQ((*gpu)[v][2], (vs11::Vec4{0.0f, 0.0f, 0.0f, 1.0f})) << v;
    ASSERT_EQ(cpu[v].d1, (vs11::Vec4{0.0f, 0.0f, 0.0f, 1.0f})) << v;
  }
  Frame frame(ctx->device, {32, 32});
  Result<VsSkinRenderer> renderer = VsSkinRenderer::create(ctx->device, frame.target().renderPass(), shader, mesh, *arm.materials);
  ASSERT_TRUE(renderer) << renderer.error();
  renderer->setFrame(*palette, litScene(arm, 1.0f));
  EXPECT_GT(coverage(frame.render(*renderer)), 0.01);
}

TEST(VsSkinGpu, BadInputFailsWithAClearMessage) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const scene::SkinnedRuntime& arm = model("arm");

  // The interface names an input (texcoord v7) the program never reads.
  const vsskin::SkinningShader unread = load(writeShader("unread_input.vsh", withoutTexcoordRead()).string());
  Result<vsskin::PreparedMesh> refused = vsskin::prepareMesh(unread, arm);
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().find("texcoord input v7 is not read by the shader"), std::string::npos) << refused.error();

  // A mesh prepared for another shader: skin4_dx9's stream carries v7, which
  // the stripped shader does not read.
  const vsskin::SkinningShader skin4 = load(kShaders + "skin4_dx9.vsh");
  const vsskin::PreparedMesh armMesh = prepare(skin4, arm);
  gpu::OffscreenTarget target = std::move(gpu::createOffscreenTarget(ctx->device, {8, 8})).value();
  Result<VsSkinRenderer> mismatched = VsSkinRenderer::create(ctx->device, target.renderPass(), unread, armMesh, *arm.materials);
  ASSERT_FALSE(mismatched);
  EXPECT_NE(mismatched.error().find("texcoord (v7) is an input the shader does not read"), std::string::npos)
      << mismatched.error();
  // The chain batched for 256 constants has more bones than 96 hold.
  const vsskin::SkinningShader skin2at96 = load(kShaders + "skin2_dx9.vsh", 96);
  const vsskin::PreparedMesh chainAt256 = prepare(load(kShaders + "skin2_dx9.vsh", 256), model("chain64"));
  Result<std::vector<CaptureRecord>> tooMany =
      captureSkinnedOutputs(ctx->device, skin2at96, chainAt256, std::vector<glm::mat4>(64, glm::mat4(1.0f)), {});
  ASSERT_FALSE(tooMany);
  EXPECT_NE(tooMany.error().find("batch 0 has 64 bones"), std::string::npos) << tooMany.error();

  // A format the device cannot read from a vertex buffer (a device without
  // D3DCOLOR vertex data), and a value outside the enumeration.
  const vsskin::SkinningShader dx8 = load(kShaders + "skin4_dx8.vsh");
  const vsskin::PreparedMesh dx8Mesh = prepare(dx8, arm);
  const BufferFeatureQuery noBgra = [](VkFormat f) -> VkFormatFeatureFlags {
    return f == VK_FORMAT_B8G8R8A8_UNORM ? VkFormatFeatureFlags{0} : VkFormatFeatureFlags{VK_FORMAT_FEATURE_VERTEX_BUFFER_BIT};
  };
  Result<SkinVertexInput> unsupported = skinVertexInput(dx8, dx8Mesh.stream, noBgra);
  ASSERT_FALSE(unsupported);
  EXPECT_NE(unsupported.error().find("indices (v2) is D3DCOLOR (VK_FORMAT_B8G8R8A8_UNORM), which this device cannot read"),
            std::string::npos)
      << unsupported.error();
  EXPECT_TRUE(skinVertexInput(dx8, dx8Mesh.stream, deviceBufferFeatures(ctx->device)));
  Result<VkFormat> bogus = vertexFormat(static_cast<vsskin::AttributeFormat>(42));
  ASSERT_FALSE(bogus);
  EXPECT_NE(bogus.error().find("42"), std::string::npos) << bogus.error();

  // A palette shorter than the batches need is a caller bug: an exception, not
  // a write past the palette.
  Result<VsSkinRenderer> ok = VsSkinRenderer::create(ctx->device, target.renderPass(), skin4, armMesh, *arm.materials);
  ASSERT_TRUE(ok) << ok.error();
  EXPECT_THROW(ok->setFrame(std::vector<glm::mat4>(1), {}), std::invalid_argument);
}

}  // namespace
}  // namespace skinview::render
