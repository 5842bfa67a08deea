// skinview compare [MODEL]: the GPU skinning (a translated vs_1_1 shader)
// against the CPU reference skinner, frame by frame. The verdict is the
// engine's render::SkinningCheck (positions, screen positions and every other
// output the shader writes, per vertex; the batched triangles once; with
// pictures, the GPU render against the CPU-skinned render off the triangle
// edges): docs/gpu-skinning.md. This file turns the options into that check,
// prints its figures (app/compare_report.hpp) and writes the pictures of
// failing frames. Exit 1 when any frame or the triangles fail.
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
#include "app/compare_report.hpp"
#include "app/exit_codes.hpp"
#include "app/model_source.hpp"
#include "app/option_parsing.hpp"
#include "app/output_path.hpp"
#include "app/shader_source.hpp"
#include "engine/gpu/offscreen_target.hpp"
#include "engine/image/png_io.hpp"
#include "app/frame_plan.hpp"
#include "engine/render/skinning_check.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::app {
namespace {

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

// --time, --frames and --fps as a frame plan (app/frame_plan.hpp);
// without --time or --frames, every frame of the animation at --fps.
Result<FramePlan> chooseFrames(const CompareArgs& a, std::optional<float> duration, const std::string& name) {
  FrameRequest request;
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
    Result<std::pair<uint32_t, uint32_t>> range = parseFrameRange(a.frames);
    if (!range) return makeError(range.error());
    request.frames = *range;
  }
  return planFrames(request);
}

int run(const CompareArgs& a, const GlobalOptions& global) {
  // The options alone, before the model is loaded: usage errors come first.
  if (Result<FramePlan> options = chooseFrames(a, std::nullopt, ""); !options) {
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
  Result<FramePlan> frames =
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
  Result<scene::Bounds> bounds = scene::animationBounds(*runtime, animation);
  if (!bounds) {
    fmt::print(stderr, "skinview compare: {}\n", bounds.error());
    return kExitFailure;
  }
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

  render::SkinningCheckOptions options;
  options.size = VkExtent2D{size->width, size->height};
  options.pictures = !a.noImages;
  Result<render::SkinningCheck> created = render::SkinningCheck::create(device, *shader, *runtime, *bounds, options);
  if (!created) {
    fmt::print(stderr, "skinview compare: {}\n", created.error());
    return finish(*context, kExitFailure);
  }
  render::SkinningCheck& check = *created;
  const double diagonal = check.diagonal();

  fmt::print("compare {} ({}): {} on {}, {} influences, {} batch{}, {} frames\n", source->label,
             animation ? "'" + runtime->animations[*animation].name + "'" : std::string("bind pose"),
             shader->path.filename().string(), device.info().name, shader->interface.influences, check.batchCount(),
             check.batchCount() == 1 ? "" : "es", frames->frames.size());
  fmt::print("checks, each with its tolerance:\n");
  for (const std::string& line : describeChecks(check)) fmt::print("{}\n", line);

  const auto start = std::chrono::steady_clock::now();
  double worstMax = 0.0, worstRms = 0.0, worstScreen = 0.0, worstOutput = 0.0;
  uint64_t worstPixels = 0, worstForgiven = 0;
  size_t failures = 0;
  std::vector<std::pair<std::string, size_t>> failedIn;  // check -> frames it failed in, in order of first failure
  for (const PlannedFrame& frame : frames->frames) {
    const float t = frame.seconds;  // clamped to the animation's end
    Result<std::vector<glm::mat4>> palette = scene::samplePalette(*runtime, animation, t);
    if (!palette) {
      fmt::print(stderr, "skinview compare: {}\n", palette.error());
      return finish(*context, kExitFailure);
    }
    Result<scene::PosedMesh> reference = scene::poseShaderReference(*runtime, *palette);
    if (!reference) {
      fmt::print(stderr, "skinview compare: {}\n", reference.error());
      return finish(*context, kExitFailure);
    }
    Result<render::FrameVerdict> verdict = check.check(*palette, *reference);
    if (!verdict) {
      fmt::print(stderr, "skinview compare: {}\n", verdict.error());
      return finish(*context, kExitFailure);
    }
    const bool ok = verdict->pass();
    worstMax = std::max(worstMax, verdict->positions.max);
    worstRms = std::max(worstRms, verdict->positions.rms);
    worstScreen = std::max(worstScreen, verdict->screen.max);
    for (const vsskin::Finding& f : verdict->outputs) worstOutput = std::max(worstOutput, f.max);
    if (verdict->picture) {
      worstPixels = std::max(worstPixels, verdict->picture->differingOffMask);
      worstForgiven = std::max(worstForgiven, verdict->picture->forgivenPixels);
    }
    fmt::print("frame {:4} t={:7.3f} s: {}{}\n", frame.number, static_cast<double>(frame.requestedSeconds),
               frameFigures(*verdict, diagonal), ok ? "" : "  FAIL");
    if (ok) continue;
    ++failures;
    for (const std::string& name : failedChecks(*verdict)) {
      auto it = std::find_if(failedIn.begin(), failedIn.end(), [&](const auto& e) { return e.first == name; });
      if (it == failedIn.end()) {
        failedIn.emplace_back(name, 1);
      } else {
        ++it->second;
      }
    }
    for (const std::string& line : frameFailures(*verdict, check)) fmt::print("  frame {} FAIL {}\n", frame.number, line);
    if (!a.outDir.empty() && verdict->picture) {
      const std::filesystem::path dir(a.outDir);
      const std::string stem = fmt::format("frame{:05}", frame.number);
      (void)image::writePng(dir / (stem + "-gpu.png"), check.gpuPicture(), {});
      (void)image::writePng(dir / (stem + "-cpu.png"), check.cpuPicture(), {});
      (void)image::writePng(dir / (stem + "-diff.png"), check.diffPicture(), {});
    }
  }
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const bool trianglesOk = check.triangles().pass();
  std::string failedText;
  for (const auto& [name, count] : failedIn) {
    failedText += fmt::format("{}{} in {} frame{}", failedText.empty() ? "" : ", ", name, count, count == 1 ? "" : "s");
  }
  if (!trianglesOk) failedText += std::string(failedText.empty() ? "" : ", ") + "the batched triangles";
  fmt::print("{}: {} of {} frames within tolerance{}; worst position error {:.3e} ({:.2e} of diagonal), worst rms {:.3e}, "
             "worst screen error {:.2e} px, worst output difference {:.2e}",
             failures || !trianglesOk ? "FAIL" : "PASS", frames->frames.size() - failures, frames->frames.size(),
             failedText.empty() ? "" : " (failed: " + failedText + ")", worstMax, worstMax / diagonal, worstRms,
             worstScreen, worstOutput);
  if (options.pictures) {
    fmt::print("; worst picture: {} differing pixels off the triangle edges, {} on them", worstPixels, worstForgiven);
  }
  fmt::print("; {:.2f} s ({:.1f} frames/s)\n", seconds, static_cast<double>(frames->frames.size()) / std::max(seconds, 1e-9));
  return finish(*context, failures || !trianglesOk ? kExitFailure : kExitOk);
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
  cmd->add_option("--out-dir", args->outDir,
                  "Write -gpu, -cpu and -diff PNGs of failing frames here (diff: red fails, yellow differs but "
                  "matches nearby, blue on a triangle edge, forgiven)");
  return [args, &global]() -> int { return run(*args, global); };
}

}  // namespace skinview::app
