// Headless frames per second of CesiumMan at 1280x720, animation 0 playing, by
// where and how it is skinned (issue 6):
//   BM_GpuSkinVs11        the translated vs_1_1 shader shaders/skin/skin4_dx9.vsh
//                         (render::VsSkinRenderer);
//   BM_GpuSkinHandGlsl    the same math written by hand in GLSL 450
//                         (shaders/bench/skin4_hand.vert): same vertex stream,
//                         constant file, fragment stage and pipeline state;
//   BM_CpuSkinPassThrough skin::skinFast into host-visible vertex buffers, drawn
//                         by a vertex shader that only projects and lights
//                         (shaders/bench/passthrough_lit.vert), same fragment stage;
//   BM_GpuSkinVs11Still   the engine's own frame path: SceneRenderer into an OffscreenRenderer.
// One iteration is one frame at a time 1/60 s later than the last: sample the
// animation, model-space pose, palette, constants (or CPU skinning), draw,
// wait and, with readback:1 (what a headless frame does), read the pixels back.
// Arguments w, h: the target size (1280x720, and 128x72 to isolate the vertex
// stage); readback 0/1. fps is frames per second; items_per_second is vertices per second (both of
// wall-clock time); the CPU column is the CPU time of the whole process per
// frame, lavapipe's rasteriser threads included (less sensitive than wall-clock
// to other load on a shared machine).
// SKINVIEW_VALIDATION=1 runs with the Vulkan validation layer; a message fails
// the benchmark.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/anim/animation.hpp"
#include "engine/anim/pose.hpp"
#include "engine/gpu/device.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/image/image_compare.hpp"
#include "engine/image/png_io.hpp"
#include "engine/model/gltf_loader.hpp"
#include "engine/render/offscreen_render.hpp"
#include "engine/render/scene_renderer.hpp"
#include "engine/view/defaults.hpp"
#include "engine/render/vs_skin_renderer.hpp"
#include "engine/render/vs_skin_scene.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/skin/skinning.hpp"
#include "engine/view/camera.hpp"
#include "engine/vsskin/skinning_shader.hpp"
#include "shaders/bench/passthrough_lit.vert.spv.h"
#include "shaders/bench/skin4_hand.vert.spv.h"
#include "tests/bench/bench_skin_pipeline.hpp"
#include "tests/support/pose_jobs.hpp"

using namespace skinview;

namespace {

constexpr VkExtent2D kSize{1280, 720};  // the scene's aspect; benchmarks take w and h as arguments

VkExtent2D targetSize(const benchmark::State& state) {
  return {static_cast<uint32_t>(state.range(0)), static_cast<uint32_t>(state.range(1))};
}
constexpr float kFrameSeconds = 1.0f / 60.0f;
const glm::vec4 kBackground = view::kDefaultBackground;

bool validationRequested() {
  const char* v = std::getenv("SKINVIEW_VALIDATION");
  return v != nullptr && *v != '\0' && std::strcmp(v, "0") != 0;
}

gpu::GpuContext& context() {
  static std::optional<gpu::GpuContext> ctx = [] {
    gpu::GpuContextOptions options;
    options.instance.validation = validationRequested();
    Result<gpu::GpuContext> created = gpu::createGpuContext(options);
    if (!created) {
      std::fprintf(stderr, "bench_gpu_skinning: %s\n", created.error().c_str());
      std::exit(1);
    }
    return std::optional<gpu::GpuContext>(std::move(created).value());
  }();
  return *ctx;
}

// CesiumMan, its vs_1_1 shader, the mesh prepared for it and the scene constants
// `skinview render --skinning gpu` would use (framed on the whole animation).
struct Scene {
  scene::SkinnedRuntime runtime;
  vsskin::SkinningShader shader;
  vsskin::PreparedMesh mesh;
  vsskin::SceneConstants constants;
};

const Scene* sceneOrNull(std::string& error) {
  static std::string failure;
  static std::optional<Scene> scene = []() -> std::optional<Scene> {
    const std::filesystem::path root = SKINVIEW_SOURCE_DIR;
    const std::filesystem::path modelPath = root / "../shared/models/CesiumMan/CesiumMan.gltf";
    Result<scene::SkinnedModel> model = model::loadGltfModel(modelPath);
    if (!model) return failure = model.error(), std::nullopt;
    Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(*model);
    if (!runtime) return failure = runtime.error(), std::nullopt;
    if (runtime->animations.empty()) return failure = modelPath.string() + " has no animation", std::nullopt;
    Result<vsskin::SkinningShader> shader = vsskin::loadSkinningShader(root / "shaders/skin/skin4_dx9.vsh");
    if (!shader) return failure = shader.error(), std::nullopt;
    Result<vsskin::PreparedMesh> mesh = vsskin::prepareMesh(*shader, *runtime);
    if (!mesh) return failure = mesh.error(), std::nullopt;
    Result<scene::Bounds> framing = scene::animationBounds(*runtime, size_t{0});
    if (!framing) return failure = framing.error(), std::nullopt;
    const float aspect = static_cast<float>(kSize.width) / static_cast<float>(kSize.height);
    const view::OrbitCamera camera = view::frameBounds(*framing, aspect, view::kDefaultAzimuthDegrees,
                                                       view::kDefaultElevationDegrees, view::kDefaultFovYDegrees);
    return Scene{std::move(runtime).value(), std::move(shader).value(), std::move(mesh).value(),
                 render::vsSkinSceneConstants(camera, aspect)};
  }();
  error = failure;
  return scene ? &*scene : nullptr;
}

// Plays animation 0: each advance() is one frame later and leaves the palette
// (model-space pose * inverse bind, one matrix per palette entry) of that time.
// No allocation after construction.
class Player {
 public:
  explicit Player(const scene::SkinnedRuntime& runtime)
      : runtime_(runtime),
        local_(runtime.skeleton.bindPose),
        model_(runtime.skeleton.boneCount()),
        palette_(runtime.paletteSize()) {}

  bool advance() {
    const anim::Animation& animation = runtime_.animations[0];
    clock_ += kFrameSeconds;
    const auto t = static_cast<float>(anim::playbackTime(clock_, animation.duration, anim::PlaybackMode::Loop));
    if (!anim::sampleAnimation(animation, runtime_.skeleton, t, cache_, local_)) return false;
    if (!anim::localToModel(runtime_.skeleton.parents, local_, model_)) return false;
    for (size_t j = 0; j < palette_.size(); ++j) {
      palette_[j] = model_[runtime_.paletteBones[j]] * runtime_.paletteInverseBind[j];
    }
    return true;
  }
  std::span<const glm::mat4> palette() const { return palette_; }

 private:
  const scene::SkinnedRuntime& runtime_;
  anim::SamplingCache cache_;
  std::vector<anim::Transform> local_;
  std::vector<glm::mat4> model_;
  std::vector<glm::mat4> palette_;
  float clock_ = 0.0f;
};

// What every variant reports after its loop; `messagesBefore`: the validation
// message count when it started.
void finish(benchmark::State& state, size_t vertices, uint64_t messagesBefore) {
  state.counters["fps"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["vertices"] = static_cast<double>(vertices);
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(vertices));
  gpu::GpuContext& ctx = context();
  state.SetLabel(ctx.device.info().name);
  if (ctx.instance.validationMessageCount() > messagesBefore) state.SkipWithError("the Vulkan validation layer reported messages");
}

// A check that the variants draw the same picture: each benchmark run renders
// one untimed frame (the first time of the animation) before its loop; that
// of BM_GpuSkinVs11 (readback) is kept, and those of the others are compared
// with it (counters unmatched_px: image::compareImages' rule A count
// at the default tolerance; max_diff: largest channel difference). With
// SKINVIEW_BENCH_PNG_DIR set, each first frame is written there as NAME.png.
void checkFirstFrame(benchmark::State& state, const char* name, const image::Rgba8Image& frame) {
  static std::optional<image::Rgba8Image> reference;
  if (const char* dir = std::getenv("SKINVIEW_BENCH_PNG_DIR"); dir && *dir) {
    (void)image::writePng(std::filesystem::path(dir) / (std::string(name) + ".png"), frame, {});
  }
  if (std::strcmp(name, "vs11") == 0) {
    reference = frame;
    return;
  }
  if (!reference) return;
  const image::CompareResult diff = image::compareImages(frame, *reference);
  state.counters["unmatched_px"] = static_cast<double>(diff.unmatchedPixels);
  state.counters["max_diff"] = diff.maxChannelDifference;
}

// 1280x720 with and without readback, and a 128x72 target without readback,
// where rasterisation is small and the vertex stage shows.
void frameArguments(benchmark::internal::Benchmark* b) {
  b->ArgNames({"w", "h", "readback"})->Args({1280, 720, 1})->Args({1280, 720, 0})->Args({128, 72, 0});
}

const Scene* setUp(benchmark::State& state) {
  std::string error;
  const Scene* scene = sceneOrNull(error);
  if (!scene) state.SkipWithError(("CesiumMan: " + error).c_str());
  return scene;
}

// (a) The translated vs_1_1 shader.
void BM_GpuSkinVs11(benchmark::State& state) {
  const Scene* scene = setUp(state);
  if (!scene) return;
  const bool readback = state.range(2) != 0;
  gpu::GpuContext& ctx = context();
  const uint64_t messagesBefore = ctx.instance.validationMessageCount();
  try {
    Result<bench::BenchFrame> frame = bench::BenchFrame::create(ctx.device, targetSize(state));
    if (!frame) return state.SkipWithError(frame.error().c_str());
    Result<render::VsSkinRenderer> skin = render::VsSkinRenderer::create(
        ctx.device, frame->target().renderPass(), scene->shader, scene->mesh, *scene->runtime.materials,
        render::defaultAlbedo());
    if (!skin) return state.SkipWithError(skin.error().c_str());
    Player player(scene->runtime);
    const bench::BenchFrame::DrawRecorder record = [&](VkCommandBuffer cmd, VkExtent2D extent) { skin->record(cmd, extent); };
    if (!player.advance()) return state.SkipWithError("sampling the animation failed");
    skin->setFrame(player.palette(), scene->constants);
    if (readback) checkFirstFrame(state, "vs11", frame->render(record, kBackground, true));
    for (auto _ : state) {
      if (!player.advance()) return state.SkipWithError("sampling the animation failed");
      skin->setFrame(player.palette(), scene->constants);
      image::Rgba8Image pixels = frame->render(record, kBackground, readback);
      benchmark::DoNotOptimize(pixels.pixels.data());
    }
  } catch (const std::exception& e) {
    return state.SkipWithError(e.what());
  }
  finish(state, scene->mesh.stream.vertexCount, messagesBefore);
}
BENCHMARK(BM_GpuSkinVs11)->Apply(frameArguments)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// The vertex stream vs11 laid out is the one skin4_hand.vert reads: check it.
std::optional<std::string> handShaderMismatch(const vsskin::VertexStream& stream) {
  struct Expected {
    const char* what;
    uint32_t location;
    vsskin::AttributeFormat format;
  };
  const Expected expected[] = {{"position", 0, vsskin::AttributeFormat::Float3},
                               {"weights", 1, vsskin::AttributeFormat::Float3},
                               {"indices", 2, vsskin::AttributeFormat::Rgba8UScaled},
                               {"normal", 3, vsskin::AttributeFormat::Float3},
                               {"texcoord", 7, vsskin::AttributeFormat::Float2}};
  if (stream.attributes.size() != std::size(expected)) return "the vertex stream has another attribute count";
  for (const Expected& e : expected) {
    bool found = false;
    for (const vsskin::StreamAttribute& a : stream.attributes) {
      found = found || (a.location == e.location && a.format == e.format);
    }
    if (!found) return std::string("the vertex stream's ") + e.what + " is not where skin4_hand.vert reads it";
  }
  return std::nullopt;
}

// (b) The same skinning written by hand in GLSL.
void BM_GpuSkinHandGlsl(benchmark::State& state) {
  const Scene* scene = setUp(state);
  if (!scene) return;
  if (auto mismatch = handShaderMismatch(scene->mesh.stream)) return state.SkipWithError(mismatch->c_str());
  const bool readback = state.range(2) != 0;
  gpu::GpuContext& ctx = context();
  const uint64_t messagesBefore = ctx.instance.validationMessageCount();
  try {
    Result<bench::BenchFrame> frame = bench::BenchFrame::create(ctx.device, targetSize(state));
    if (!frame) return state.SkipWithError(frame.error().c_str());
    Result<render::SkinBatchBuffers> buffers = render::SkinBatchBuffers::create(ctx.device, scene->shader, scene->mesh);
    if (!buffers) return state.SkipWithError(buffers.error().c_str());
    bench::FixedFunctionDesc desc;
    desc.renderPass = frame->target().renderPass();
    desc.vertexSpirv = bench_skin4_hand_vert_spv;
    desc.bindings = buffers->vertexInput().bindings;
    desc.attributes = buffers->vertexInput().attributes;
    desc.constants = buffers->constantBuffer();
    desc.constantRange = buffers->constantRange();
    desc.materials = scene->runtime.materials.get();
    desc.defaultAlbedo = render::defaultAlbedo();
    for (size_t i = 0; i < buffers->batches().size(); ++i) {
      const vsskin::SkinBatch& b = buffers->batches()[i];
      desc.draws.push_back({b.firstIndex, b.indexCount, buffers->constantOffset(i), b.material});
    }
    const bench::FixedFunctionPipeline pipeline = bench::FixedFunctionPipeline::create(ctx.device, desc);
    Player player(scene->runtime);
    const bench::BenchFrame::DrawRecorder record = [&](VkCommandBuffer cmd, VkExtent2D extent) {
      buffers->bindGeometry(cmd);
      pipeline.record(cmd, extent);
    };
    if (!player.advance()) return state.SkipWithError("sampling the animation failed");
    buffers->writeConstants(player.palette(), scene->constants);
    if (readback) checkFirstFrame(state, "hand_glsl", frame->render(record, kBackground, true));
    for (auto _ : state) {
      if (!player.advance()) return state.SkipWithError("sampling the animation failed");
      buffers->writeConstants(player.palette(), scene->constants);
      image::Rgba8Image pixels = frame->render(record, kBackground, readback);
      benchmark::DoNotOptimize(pixels.pixels.data());
    }
  } catch (const std::exception& e) {
    return state.SkipWithError(e.what());
  }
  finish(state, scene->mesh.stream.vertexCount, messagesBefore);
}
BENCHMARK(BM_GpuSkinHandGlsl)->Apply(frameArguments)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// (c) CPU skinning (skin::skinFast) straight into mapped vertex buffers.
void BM_CpuSkinPassThrough(benchmark::State& state) {
  const Scene* scene = setUp(state);
  if (!scene) return;
  const bool readback = state.range(2) != 0;
  const scene::SkinnedRuntime& runtime = scene->runtime;
  const size_t n = runtime.vertexCount();
  gpu::GpuContext& ctx = context();
  const uint64_t messagesBefore = ctx.instance.validationMessageCount();
  const gpu::Device& device = ctx.device;
  try {
    Result<bench::BenchFrame> frame = bench::BenchFrame::create(device, targetSize(state));
    if (!frame) return state.SkipWithError(frame.error().c_str());
    const VkDeviceSize vec3Bytes = n * sizeof(glm::vec3);
    gpu::BufferResource positions = gpu::createBuffer(device, vec3Bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
    gpu::BufferResource normals = gpu::createBuffer(device, vec3Bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
    gpu::BufferResource texcoords =
        gpu::createBuffer(device, n * sizeof(glm::vec2), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
    std::vector<glm::vec2> uv(runtime.texcoords);
    uv.resize(n, glm::vec2(0.0f));
    std::memcpy(texcoords.mapped, uv.data(), n * sizeof(glm::vec2));
    std::vector<glm::vec3> bindNormals(runtime.normals);
    bindNormals.resize(n, glm::vec3(0.0f, 1.0f, 0.0f));
    const VkDeviceSize indexBytes = runtime.indices.size() * sizeof(uint32_t);
    gpu::BufferResource indices = gpu::createBuffer(device, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
    std::memcpy(indices.mapped, runtime.indices.data(), indexBytes);
    // The same constant file as the vs_1_1 shader's (only c0..c7 are read).
    const VkDeviceSize constantBytes = VkDeviceSize{scene->shader.constantCount} * sizeof(glm::vec4);
    gpu::BufferResource constants = gpu::createBuffer(device, constantBytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUse::HostVisible);
    std::vector<glm::vec4> registers(scene->shader.constantCount, glm::vec4(0.0f));
    vsskin::writeSceneConstants(scene->shader.interface, scene->constants, registers);
    std::memcpy(constants.mapped, registers.data(), constantBytes);

    bench::FixedFunctionDesc desc;
    desc.renderPass = frame->target().renderPass();
    desc.vertexSpirv = bench_passthrough_lit_vert_spv;
    desc.bindings = {{0, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX},
                     {1, sizeof(glm::vec3), VK_VERTEX_INPUT_RATE_VERTEX},
                     {2, sizeof(glm::vec2), VK_VERTEX_INPUT_RATE_VERTEX}};
    desc.attributes = {{0, 0, VK_FORMAT_R32G32B32_SFLOAT, 0},
                       {3, 1, VK_FORMAT_R32G32B32_SFLOAT, 0},
                       {7, 2, VK_FORMAT_R32G32_SFLOAT, 0}};
    desc.constants = constants.buffer;
    desc.constantRange = constantBytes;
    desc.materials = runtime.materials.get();
    desc.defaultAlbedo = render::defaultAlbedo();
    if (runtime.submeshes.empty()) {
      desc.draws.push_back({0, static_cast<uint32_t>(runtime.indices.size()), 0, std::nullopt});
    } else {
      for (const scene::Submesh& s : runtime.submeshes) desc.draws.push_back({s.firstIndex, s.indexCount, 0, s.material});
    }
    const bench::FixedFunctionPipeline pipeline = bench::FixedFunctionPipeline::create(device, desc);

    skin::SkinningInput input = runtime.skinningInput();
    input.normals = bindNormals;
    const skin::SkinningOutput output{std::span(static_cast<glm::vec3*>(positions.mapped), n),
                                      std::span(static_cast<glm::vec3*>(normals.mapped), n)};
    const VkBuffer vertexBuffers[3] = {positions.buffer, normals.buffer, texcoords.buffer};
    const VkDeviceSize offsets[3] = {0, 0, 0};
    const bench::BenchFrame::DrawRecorder record = [&](VkCommandBuffer cmd, VkExtent2D extent) {
      vkCmdBindVertexBuffers(cmd, 0, 3, vertexBuffers, offsets);
      vkCmdBindIndexBuffer(cmd, indices.buffer, 0, VK_INDEX_TYPE_UINT32);
      pipeline.record(cmd, extent);
    };
    Player player(runtime);
    if (!player.advance()) return state.SkipWithError("sampling the animation failed");
    if (auto ok = skin::skinFast(input, player.palette(), skin::paletteHasScale(player.palette()), output); !ok) {
      return state.SkipWithError(ok.error().c_str());
    }
    if (readback) checkFirstFrame(state, "cpu_skinfast", frame->render(record, kBackground, true));
    for (auto _ : state) {
      if (!player.advance()) return state.SkipWithError("sampling the animation failed");
      // The previous frame was waited for: its vertices are no longer read.
      if (auto ok = skin::skinFast(input, player.palette(), skin::paletteHasScale(player.palette()), output); !ok) {
        return state.SkipWithError(ok.error().c_str());
      }
      image::Rgba8Image pixels = frame->render(record, kBackground, readback);
      benchmark::DoNotOptimize(pixels.pixels.data());
    }
  } catch (const std::exception& e) {
    return state.SkipWithError(e.what());
  }
  finish(state, n, messagesBefore);
}
BENCHMARK(BM_CpuSkinPassThrough)->Apply(frameArguments)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// (a) through the engine's own frame path: SceneRenderer on the GPU path into
// an OffscreenRenderer (always reads back), as `skinview render --skinning gpu`.
void BM_GpuSkinVs11Still(benchmark::State& state) {
  const Scene* scene = setUp(state);
  if (!scene) return;
  gpu::GpuContext& ctx = context();
  const uint64_t messagesBefore = ctx.instance.validationMessageCount();
  try {
    Result<render::OffscreenRenderer> target = render::OffscreenRenderer::create(ctx.device, targetSize(state));
    if (!target) return state.SkipWithError(target.error().c_str());
    Result<scene::Bounds> framing = scene::animationBounds(scene->runtime, size_t{0});
    if (!framing) return state.SkipWithError(framing.error().c_str());
    render::SceneRendererDesc desc;
    desc.pass = target->target().passInfo();
    desc.skinning = render::SkinningPath::Gpu;
    desc.shader = scene->shader;
    desc.bounds = *framing;
    Result<render::SceneRenderer> renderer = render::SceneRenderer::create(ctx.device, scene->runtime, desc);
    if (!renderer) return state.SkipWithError(renderer.error().c_str());
    const VkExtent2D size = targetSize(state);
    const float aspect = static_cast<float>(size.width) / static_cast<float>(size.height);
    const view::OrbitCamera camera = view::frameBounds(*framing, aspect, view::kDefaultAzimuthDegrees,
                                                       view::kDefaultElevationDegrees, view::kDefaultFovYDegrees);
    Player player(scene->runtime);
    image::Rgba8Image pixels;
    const auto frame = [&]() -> bool {
      if (!player.advance()) return false;
      if (!renderer->prepareFrame(player.palette(), camera, aspect)) return false;
      target->renderInto([&](VkCommandBuffer cmd, VkExtent2D extent) { renderer->record(cmd, extent); }, kBackground,
                         pixels);
      return true;
    };
    if (!frame()) return state.SkipWithError("the first frame failed");
    checkFirstFrame(state, "vs11_still", pixels);
    for (auto _ : state) {
      if (!frame()) return state.SkipWithError("a frame failed");
      benchmark::DoNotOptimize(pixels.pixels.data());
    }
  } catch (const std::exception& e) {
    return state.SkipWithError(e.what());
  }
  finish(state, scene->mesh.stream.vertexCount, messagesBefore);
}
BENCHMARK(BM_GpuSkinVs11Still)->ArgNames({"w", "h"})->Args({1280, 720})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
