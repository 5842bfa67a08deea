// skinview compare [MODEL]: the GPU skinning (a translated vs_1_1 shader)
// against the CPU reference skinner, frame by frame. For each frame:
//   positions: the shader's outputs captured on the GPU with an identity
//     view-projection (oPos = the skinned model-space position), against
//     scene::poseReference; maximum and RMS error in model units and relative
//     to the diagonal of the animation's bounding box;
//   image: a render of the GPU-skinned frame against a render of the
//     CPU-skinned frame drawn through the same shader with an identity
//     palette (same lighting and rasterisation, so only skinning can differ),
//     compared with the golden-image metric (engine/image/image_compare.hpp).
// Exit 1 when any frame exceeds the tolerances (positions: 1e-5 of the
// diagonal; images: the golden metric's pass).
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/model_source.hpp"
#include "app/option_parsing.hpp"
#include "app/output_path.hpp"
#include "app/shader_source.hpp"
#include "engine/gpu/offscreen_target.hpp"
#include "engine/image/image_compare.hpp"
#include "engine/image/png_io.hpp"
#include "engine/render/camera.hpp"
#include "engine/render/frame_sequence.hpp"
#include "engine/render/vs_skin_capture.hpp"
#include "engine/render/vs_skin_still.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::app {
namespace {

constexpr double kPositionTolerance = 1e-5;  // of the bounding-box diagonal

struct CompareArgs {
  ModelArguments model;
  ShaderArguments shader;
  std::string anim;
  std::string time;    // one frame at this time
  std::string frames;  // "A:B": frames A..B at --fps
  float fps = 30.0f;
  std::string size = "320x240";
  bool noImages = false;
  std::string outDir;  // where to write the images of failing frames
};

// --time, --frames and --fps as a frame plan (engine/render/frame_sequence.hpp);
// without --time or --frames, every frame of the animation at --fps.
Result<render::FramePlan> chooseFrames(const CompareArgs& a, std::optional<float> duration, const std::string& name) {
  render::FrameRequest request;
  request.fps = a.fps;
  request.wholeAnimationByDefault = true;
  request.animationDuration = duration;
  request.animationName = name;
  if (!a.time.empty()) {
    Result<float> t = parseSeconds("--time", a.time);
    if (!t) return makeError(t.error());
    request.time = *t;
  }
  if (!a.frames.empty()) {
    Result<std::pair<uint32_t, uint32_t>> range = render::parseFrameRange(a.frames);
    if (!range) return makeError(range.error());
    request.frames = *range;
  }
  return render::planFrames(request);
}

int run(const CompareArgs& a, const GlobalOptions& global) {
  // The options alone, before the model is loaded: usage errors come first.
  if (Result<render::FramePlan> options = chooseFrames(a, std::nullopt, ""); !options) {
    fmt::print(stderr, "skinview compare: {}\n", options.error());
    return kExitUsage;
  }
  Result<ImageSize> size = parseImageSize(a.size, gpu::kMaxOffscreenDimension);
  if (!size) {
    fmt::print(stderr, "skinview compare: {}\n", size.error());
    return kExitUsage;
  }
  Result<ModelSource> source = loadModelArgument(a.model);
  if (!source) {
    fmt::print(stderr, "skinview compare: {}\n", source.error());
    return kExitFailure;
  }
  printImportNotes(*source);
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(source->model);
  if (!runtime) {
    fmt::print(stderr, "skinview compare: {}: {}\n", source->label, runtime.error());
    return kExitFailure;
  }
  std::optional<size_t> animation;
  if (!runtime->animations.empty()) {
    Result<size_t> found = a.anim.empty() ? Result<size_t>(size_t{0}) : findAnimation(*runtime, a.anim);
    if (!found) {
      fmt::print(stderr, "skinview compare: {}\n", found.error());
      return kExitUsage;
    }
    animation = *found;
  } else if (!a.anim.empty()) {
    fmt::print(stderr, "skinview compare: {} has no animations\n", source->label);
    return kExitUsage;
  }
  Result<render::FramePlan> frames =
      animation ? chooseFrames(a, runtime->animations[*animation].duration, runtime->animations[*animation].name)
                : chooseFrames(a, std::nullopt, "");
  if (!frames) {
    fmt::print(stderr, "skinview compare: {}\n", frames.error());
    return kExitUsage;
  }
  for (const std::string& warning : frames->warnings) fmt::print(stderr, "skinview compare: warning: {}\n", warning);
  Result<vsskin::SkinningShader> shader = loadShaderArgument(a.shader, *runtime);
  if (!shader) {
    fmt::print(stderr, "skinview compare: {}\n", shader.error());
    return kExitFailure;
  }
  Result<vsskin::PreparedMesh> mesh = vsskin::prepareMesh(*shader, *runtime);
  if (!mesh) {
    fmt::print(stderr, "skinview compare: {}\n", mesh.error());
    return kExitFailure;
  }
  Result<scene::Bounds> bounds = scene::animationBounds(*runtime, animation);
  if (!bounds) {
    fmt::print(stderr, "skinview compare: {}\n", bounds.error());
    return kExitFailure;
  }
  const double diagonal = std::max(1e-30, static_cast<double>(glm::length(bounds->max - bounds->min)));
  if (!a.outDir.empty()) {
    if (auto ready = prepareOutput(std::filesystem::path(a.outDir) / "x.png"); !ready) {
      fmt::print(stderr, "skinview compare: {}\n", ready.error());
      return kExitFailure;
    }
  }

  gpu::FeatureRequirements features;
  features.vertexPipelineStoresAndAtomics = true;  // the capture of the shader's outputs
  std::optional<gpu::GpuContext> context = openGpu(global, features);
  if (!context) return kExitFailure;
  const gpu::Device& device = context->device;

  // The image side: the GPU-skinned renderer, and the CPU-skinned mesh drawn
  // through the same shader (preskinnedRuntime), both made once.
  std::optional<render::VsSkinStillRenderer> gpuRenderer, cpuRenderer;
  std::optional<vsskin::PreparedMesh> cpuMesh;
  std::optional<scene::SkinnedRuntime> cpuRuntime;
  const VkExtent2D extent{size->width, size->height};
  const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
  const render::OrbitCamera camera = render::frameBounds(*bounds, aspect, 20.0f, 15.0f);
  const vsskin::SceneConstants lit = render::vsSkinSceneConstants(camera, aspect);
  const glm::vec4 background(0.11f, 0.12f, 0.14f, 1.0f);
  if (!a.noImages) {
    Result<scene::PosedMesh> bind = scene::poseReference(*runtime, std::nullopt, 0.0f);
    if (!bind) {
      fmt::print(stderr, "skinview compare: {}\n", bind.error());
      return finish(*context, kExitFailure);
    }
    cpuRuntime = render::preskinnedRuntime(*runtime, *bind);
    Result<vsskin::PreparedMesh> prepared = vsskin::prepareMesh(*shader, *cpuRuntime);
    Result<render::VsSkinStillRenderer> g = render::VsSkinStillRenderer::create(device, extent, *shader, *mesh, *runtime->materials);
    if (!prepared || !g) {
      fmt::print(stderr, "skinview compare: {}\n", !prepared ? prepared.error() : g.error());
      return finish(*context, kExitFailure);
    }
    cpuMesh = std::move(prepared).value();
    Result<render::VsSkinStillRenderer> c = render::VsSkinStillRenderer::create(device, extent, *shader, *cpuMesh, *runtime->materials);
    if (!c) {
      fmt::print(stderr, "skinview compare: {}\n", c.error());
      return finish(*context, kExitFailure);
    }
    gpuRenderer.emplace(std::move(g).value());
    cpuRenderer.emplace(std::move(c).value());
  }

  fmt::print("compare {} ({}): {} on {}, {} influences, {} batches, {} frames\n", source->label,
             animation ? "'" + runtime->animations[*animation].name + "'" : std::string("bind pose"),
             shader->path.filename().string(), device.info().name, shader->interface.influences,
             mesh->batched.batches.size(), frames->frames.size());
  fmt::print("tolerances: positions {:g} of the diagonal ({:.4g} model units); images: the golden metric\n",
             kPositionTolerance, kPositionTolerance * diagonal);

  const auto start = std::chrono::steady_clock::now();
  double worstMax = 0.0, worstRms = 0.0;
  uint64_t worstPixels = 0;
  int worstChannel = 0;
  size_t failures = 0;
  const std::vector<glm::mat4> identity{glm::mat4(1.0f)};
  for (const render::PlannedFrame& frame : frames->frames) {
    const float t = frame.seconds;  // clamped to the animation's end
    Result<std::vector<glm::mat4>> palette = scene::samplePalette(*runtime, animation, t);
    Result<scene::PosedMesh> reference = scene::poseReference(*runtime, animation, t);
    if (!palette || !reference) {
      fmt::print(stderr, "skinview compare: {}\n", !palette ? palette.error() : reference.error());
      return finish(*context, kExitFailure);
    }
    Result<std::vector<render::CaptureRecord>> captured =
        render::captureSkinnedOutputs(device, *shader, *mesh, *palette, vsskin::SceneConstants{});
    if (!captured) {
      fmt::print(stderr, "skinview compare: {}\n", captured.error());
      return finish(*context, kExitFailure);
    }
    const render::CapturedPositionError e = render::capturedPositionError(*captured, *mesh, reference->positions);
    bool ok = e.max <= kPositionTolerance * diagonal;
    std::string imageText;
    if (gpuRenderer) {
      const image::Rgba8Image gpuImage = gpuRenderer->render(*palette, lit, background);
      // The pass-through model keeps its palette and influences; only the
      // CPU-skinned vertices change from frame to frame.
      cpuRuntime->positions = reference->positions;
      if (reference->normals.size() == cpuRuntime->normals.size()) cpuRuntime->normals = reference->normals;
      Result<vsskin::VertexStream> stream =
          vsskin::buildVertexStream(shader->interface, shader->bindings, *cpuRuntime, cpuMesh->batched);
      if (!stream) {
        fmt::print(stderr, "skinview compare: {}\n", stream.error());
        return finish(*context, kExitFailure);
      }
      cpuRenderer->setVertices(stream->bytes);
      const image::Rgba8Image cpuImage = cpuRenderer->render(identity, lit, background);
      const image::CompareResult diff = image::compareImages(gpuImage, cpuImage);
      worstPixels = std::max(worstPixels, diff.differingPixels);
      worstChannel = std::max(worstChannel, diff.maxChannelDifference);
      imageText = diff.exact ? "image identical" : "image " + diff.summary();
      ok = ok && diff.pass;
      if (!ok && !a.outDir.empty()) {
        const std::filesystem::path dir(a.outDir);
        const std::string stem = fmt::format("frame{:05}", frame.number);
        (void)image::writePng(dir / (stem + "-gpu.png"), gpuImage, {});
        (void)image::writePng(dir / (stem + "-cpu.png"), cpuImage, {});
        (void)image::writePng(dir / (stem + "-diff.png"), image::makeDiffImage(gpuImage, cpuImage), {});
      }
    }
    worstMax = std::max(worstMax, e.max);
    worstRms = std::max(worstRms, e.rms);
    failures += ok ? 0u : 1u;
    fmt::print("frame {:4} t={:7.3f} s: max {:.3e} ({:.2e} of diagonal), rms {:.3e}{}{}{}\n", frame.number,
               static_cast<double>(frame.requestedSeconds), e.max, e.max / diagonal, e.rms, imageText.empty() ? "" : "; ", imageText,
               ok ? "" : "  FAIL");
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  fmt::print("{}: {} of {} frames within tolerance; worst position error {:.3e} ({:.2e} of diagonal), worst rms {:.3e}",
             failures ? "FAIL" : "PASS", frames->frames.size() - failures, frames->frames.size(), worstMax,
             worstMax / diagonal, worstRms);
  if (gpuRenderer) fmt::print("; worst image: {} differing pixels, max channel difference {}", worstPixels, worstChannel);
  fmt::print("; {:.2f} s ({:.1f} frames/s)\n", seconds, static_cast<double>(frames->frames.size()) / std::max(seconds, 1e-9));
  return finish(*context, failures ? kExitFailure : kExitOk);
}

}  // namespace

CommandRunner addCompareCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<CompareArgs>();
  CLI::App* cmd = app.add_subcommand(
      "compare", "Check GPU skinning (a translated vs_1_1 shader) against the CPU reference, frame by frame");
  addModelArguments(*cmd, args->model);
  addShaderArguments(*cmd, args->shader);
  cmd->add_option("--anim", args->anim, "Animation by name or index (default: the first)");
  cmd->add_option("--time", args->time, "Compare one frame at this time (seconds)");
  cmd->add_option("--frames", args->frames, "Frames FIRST:LAST at --fps (default: the whole animation)");
  cmd->add_option("--fps", args->fps, "Frames per second for --frames and the default range")->capture_default_str();
  cmd->add_option("--size", args->size, "Size of the compared renders, WIDTHxHEIGHT")->capture_default_str();
  cmd->add_flag("--no-images", args->noImages, "Compare positions only (no renders)");
  cmd->add_option("--out-dir", args->outDir, "Write -gpu, -cpu and -diff PNGs of failing frames here");
  return [args, &global]() -> int { return run(*args, global); };
}

}  // namespace skinview::app
