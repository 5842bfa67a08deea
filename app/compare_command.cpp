// skinview compare [MODEL]: the GPU skinning (a translated vs_1_1 shader)
// against the CPU reference skinner, frame by frame. The verdict is the
// engine's render::SkinningCheck (positions, screen positions and every other
// output the shader writes, per vertex; the batched triangles once; with
// pictures, the GPU render against the CPU-skinned render off the triangle
// edges): docs/gpu-skinning.md. This file turns the options into that check,
// prints its figures (app/compare_report.hpp) and writes the pictures of
// failing frames. Exit 1 when any frame or the triangles fail.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/compare_report.hpp"
#include "app/json_report.hpp"
#include "app/exit_codes.hpp"
#include "app/model_source.hpp"
#include "app/option_parsing.hpp"
#include "app/output_path.hpp"
#include "app/shader_source.hpp"
#include "app/startup_timings.hpp"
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
  std::optional<float> time;                            // one frame at this time (seconds)
  std::optional<std::pair<uint32_t, uint32_t>> frames;  // frames FIRST..LAST at --fps
  float fps = 30.0f;
  ImageSize size{320, 240};
  bool noImages = false;
  bool json = false;   // --json: the report as JSON on stdout
  bool timings = false;  // --timings: where the time went
  std::string outDir;  // where to write the images of failing frames
};

// One check's figures (docs/json.md, "a finding").
nlohmann::json findingJson(const vsskin::Finding& f) {
  return {{"name", f.name}, {"max", std::isfinite(f.max) ? nlohmann::json(f.max) : nlohmann::json(nullptr)},
          {"rms", f.rms}, {"tolerance", f.tolerance}, {"checked", f.checked}, {"failing", f.failing},
          {"firstFailing", f.first < 0 ? nlohmann::json(nullptr) : nlohmann::json(f.first)}};
}

// --time, --frames and --fps as a frame plan (app/frame_plan.hpp);
// without --time or --frames, every frame of the animation at --fps.
Result<FramePlan> chooseFrames(const CompareArgs& a, std::optional<float> duration, const std::string& name) {
  FrameRequest request;
  request.fps = a.fps;
  request.wholeAnimationByDefault = true;
  request.animationDuration = duration;
  request.animationName = name;
  request.time = a.time;
  request.frames = a.frames;
  return planFrames(request);
}

Outcome run(const CompareArgs& a, const GlobalOptions& global) {
  const auto commandStart = StageTimes::Clock::now();
  StageTimes times(commandStart);  // printed by --timings
  // The options alone, before the model is loaded: usage errors come first.
  if (Result<FramePlan> options = chooseFrames(a, std::nullopt, ""); !options) {
    return Outcome::usage(options.error());
  }
  // Vulkan starts on its own thread while the model loads and the shader is
  // translated (as render's start-up).
  gpu::FeatureRequirements features;
  features.vertexPipelineStoresAndAtomics = true;  // the capture of the shader's outputs
  GpuStartup gpuStartup(global, features, &times);
  // Every core for the images' decode and the textures' mip chains.
  WorkerPool pool(WorkerPool::availableCores());
  StageTimer loadTime(&times, "model load and image decode");
  Result<ModelSource> source = loadModelArgument(a.model, &pool);
  loadTime.stop();
  if (!source) {
    return Outcome::failure(source.error());
  }
  printImportNotes(*source);
  StageTimer runtimeTime(&times, "runtime (influences, animations)");
  // The model's indices, morph targets and textures move into the runtime,
  // and the rest of it goes: nothing below reads the model again.
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(std::move(source->model));
  source->model = {};
  runtimeTime.stop();
  if (!runtime) {
    return Outcome::failure(fmt::format("{}: {}", source->label, runtime.error()));
  }
  std::optional<size_t> animation;
  if (!runtime->animations.empty()) {
    Result<size_t> found = a.anim.empty() ? Result<size_t>(size_t{0}) : findAnimation(*runtime, a.anim);
    if (!found) {
      return Outcome::usage(found.error());
    }
    animation = *found;
  } else if (!a.anim.empty()) {
    return Outcome::usage(fmt::format("{} has no animations", source->label));
  }
  Result<FramePlan> frames =
      animation ? chooseFrames(a, runtime->animations[*animation].duration, runtime->animations[*animation].name)
                : chooseFrames(a, std::nullopt, "");
  if (!frames) {
    return Outcome::usage(frames.error());
  }
  for (const std::string& warning : frames->warnings) printWarning(warning);
  // A vs_1_1 shader blends at most eight bones: the check judges the shader
  // on the runtime it can take, and its reference skins the same influences.
  const std::optional<VsSkinInfluences> limited = limitForVsSkin(*runtime);
  const scene::SkinnedRuntime& checked = limited ? limited->runtime : *runtime;
  StageTimer shaderTime(&times, "vs_1_1 shader (read, assemble, check)");
  Result<vsskin::SkinningShader> shader = loadShaderArgument(a.shader, checked);
  shaderTime.stop();
  if (!shader) {
    return Outcome::failure(shader.error());
  }
  StageTimer boundsTime(&times, "animation bounds (every frame of the animation)");
  Result<scene::Bounds> bounds = scene::animationBounds(checked, animation);
  boundsTime.stop();
  if (!bounds) {
    return Outcome::failure(bounds.error());
  }
  if (!a.outDir.empty()) {
    if (auto ready = prepareOutput(std::filesystem::path(a.outDir) / "x.png"); !ready) {
      return Outcome::failure(ready.error());
    }
  }

  StageTimer waitTime(&times, "waiting for Vulkan");
  Result<gpu::GpuContext> context = gpuStartup.take();
  waitTime.stop();
  if (!context) return Outcome::failure(context.error());
  const gpu::Device& device = context->device;

  render::SkinningCheckOptions options;
  options.size = VkExtent2D{a.size.width, a.size.height};
  options.pictures = !a.noImages;
  options.pool = &pool;
  StageTimer setUpTime(&times, "the check's set-up (captures, renderers, pipelines, textures)");
  Result<render::SkinningCheck> created = render::SkinningCheck::create(device, *shader, checked, *bounds, options);
  setUpTime.stop();
  if (!created) {
    return finish(*context, Outcome::failure(created.error()));
  }
  render::SkinningCheck& check = *created;
  const double diagonal = check.diagonal();

  // Text on stdout, or one JSON report at the end (--json).
  const bool text = !a.json;
  nlohmann::json report = jsonReport("compare");
  nlohmann::json frameReports = nlohmann::json::array();
  if (a.json) {
    report["model"] = source->label;
    report["animation"] = animation ? nlohmann::json(runtime->animations[*animation].name) : nlohmann::json(nullptr);
    report["shader"] = shader->path.string();
    report["device"] = device.info().name;
    report["influences"] = shader->interface.influences;
    report["batches"] = check.batchCount();
    report["checks"] = describeChecks(check);
    report["influenceNote"] = limited ? nlohmann::json(limited->note) : nlohmann::json(nullptr);
    report["morphTargets"] = checked.morphWeightCount();
  }
  if (text) {
    fmt::print("compare {} ({}): {} on {}, {} influences, {} batch{}, {} frames\n", source->label,
               animation ? "'" + runtime->animations[*animation].name + "'" : std::string("bind pose"),
               shader->path.filename().string(), device.info().name, shader->interface.influences, check.batchCount(),
               check.batchCount() == 1 ? "" : "es", frames->frames.size());
    fmt::print("checks, each with its tolerance:\n");
    for (const std::string& line : describeChecks(check)) fmt::print("{}\n", line);
    if (limited) {
      fmt::print("influences: {}; the reference skins those {} too\n", limited->note, vsskin::kMaxShaderInfluences);
    }
  }
  if (text && checked.morphed()) {
    fmt::print("morph targets: {} in {} set{}; both sides start from the bind pose morphed by the frame's weights "
               "(the GPU side's vertex stream is rewritten every frame)\n",
               checked.morphWeightCount(), checked.morphs.size(), checked.morphs.size() == 1 ? "" : "s");
  }

  const auto start = std::chrono::steady_clock::now();
  StageTimer firstFrameTime(&times, "the first frame (pose, GPU work, verdict)");
  StageTimer framesTime(&times, "every frame (pipelined)");
  double worstMax = 0.0, worstRms = 0.0, worstScreen = 0.0, worstOutput = 0.0;
  uint64_t worstPixels = 0, worstForgiven = 0;
  size_t failures = 0;
  std::vector<std::pair<std::string, size_t>> failedIn;  // check -> frames it failed in, in order of first failure
  // Pipelined (SkinningCheck::advance): frame i is posed into slots[i % 2]
  // while the GPU runs frame i - 1, whose slot stays untouched until its
  // verdict is back.
  struct PosedFrame {
    std::vector<glm::mat4> palette;
    std::vector<float> morphWeights;
    scene::PosedMesh reference;
    render::FrameInput input;
  };
  std::array<PosedFrame, 2> slots;
  auto pose = [&](const PlannedFrame& frame, PosedFrame& into) -> Result<void> {
    const float t = frame.seconds;  // clamped to the animation's end
    Result<std::vector<glm::mat4>> palette = scene::samplePalette(checked, animation, t);
    if (!palette) return palette.failure();
    Result<std::vector<float>> morphWeights = scene::sampleMorphWeights(checked, animation, t);
    if (!morphWeights) return morphWeights.failure();
    Result<scene::PosedMesh> reference = scene::poseShaderReference(checked, *palette, *morphWeights);
    if (!reference) return reference.failure();
    into.palette = std::move(palette).value();
    into.morphWeights = std::move(morphWeights).value();
    into.reference = std::move(reference).value();
    into.input = {into.palette, &into.reference, into.morphWeights};
    return {};
  };
  for (size_t i = 0; i <= frames->frames.size(); ++i) {
    const render::FrameInput* next = nullptr;
    if (i < frames->frames.size()) {
      if (Result<void> posed = pose(frames->frames[i], slots[i % 2]); !posed) {
        return finish(*context, Outcome::failure(posed.error()));
      }
      next = &slots[i % 2].input;
    }
    Result<std::optional<render::FrameVerdict>> verdict = check.advance(next);
    if (!verdict) {
      return finish(*context, Outcome::failure(verdict.error()));
    }
    if (!*verdict) continue;  // the first frame is on its way
    firstFrameTime.stop();
    const PlannedFrame& frame = frames->frames[i - 1];
    const render::FrameVerdict& v = **verdict;
    const bool ok = v.pass();
    worstMax = std::max(worstMax, v.positions.max);
    worstRms = std::max(worstRms, v.positions.rms);
    worstScreen = std::max(worstScreen, v.screen.max);
    for (const vsskin::Finding& f : v.outputs) worstOutput = std::max(worstOutput, f.max);
    if (v.picture) {
      worstPixels = std::max(worstPixels, v.picture->differingOffMask);
      worstForgiven = std::max(worstForgiven, v.picture->forgivenPixels);
    }
    if (text) {
      fmt::print("frame {:4} t={:7.3f} s: {}{}\n", frame.number, static_cast<double>(frame.requestedSeconds),
                 frameFigures(v, diagonal), ok ? "" : "  FAIL");
    } else {
      nlohmann::json f = {{"number", frame.number}, {"time", frame.requestedSeconds}, {"pass", ok},
                          {"positions", findingJson(v.positions)}, {"screen", findingJson(v.screen)},
                          {"depth", findingJson(v.depth)}};
      nlohmann::json outputs = nlohmann::json::array();
      for (const vsskin::Finding& o : v.outputs) outputs.push_back(findingJson(o));
      f["outputs"] = outputs;
      f["picture"] = v.picture ? nlohmann::json({{"pass", v.picture->pass},
                                                 {"differingOffEdges", v.picture->differingOffMask},
                                                 {"unmatchedOffEdges", v.picture->unmatchedOffMask},
                                                 {"forgivenOnEdges", v.picture->forgivenPixels}})
                               : nlohmann::json(nullptr);
      f["failed"] = failedChecks(v);
      f["failures"] = ok ? std::vector<std::string>{} : frameFailures(v, check);
      frameReports.push_back(f);
    }
    if (ok) continue;
    ++failures;
    for (const std::string& name : failedChecks(v)) {
      auto it = std::find_if(failedIn.begin(), failedIn.end(), [&](const auto& e) { return e.first == name; });
      if (it == failedIn.end()) {
        failedIn.emplace_back(name, 1);
      } else {
        ++it->second;
      }
    }
    if (text) {
      for (const std::string& line : frameFailures(v, check)) fmt::print("  frame {} FAIL {}\n", frame.number, line);
    }
    if (!a.outDir.empty() && v.picture) {
      const std::filesystem::path dir(a.outDir);
      const std::string stem = fmt::format("frame{:05}", frame.number);
      (void)image::writePng(dir / (stem + "-gpu.png"), check.gpuPicture(), {});
      (void)image::writePng(dir / (stem + "-cpu.png"), check.cpuPicture(), {});
      (void)image::writePng(dir / (stem + "-diff.png"), check.diffPicture(), {});
    }
  }
  framesTime.stop();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const double totalMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - commandStart).count();
  const bool trianglesOk = check.triangles().pass();
  std::string failedText;
  for (const auto& [name, count] : failedIn) {
    failedText += fmt::format("{}{} in {} frame{}", failedText.empty() ? "" : ", ", name, count, count == 1 ? "" : "s");
  }
  if (!trianglesOk) failedText += std::string(failedText.empty() ? "" : ", ") + "the batched triangles";
  if (a.json) {
    nlohmann::json failed = nlohmann::json::object();
    for (const auto& [name, count] : failedIn) failed[name] = count;
    report["frames"] = frameReports;
    report["triangles"] = findingJson(check.triangles());
    report["summary"] = {{"pass", failures == 0 && trianglesOk},
                         {"framesPassed", frames->frames.size() - failures},
                         {"frames", frames->frames.size()},
                         {"failedChecks", failed},
                         {"worstPositionError", worstMax},
                         {"worstPositionErrorOfDiagonal", worstMax / diagonal},
                         {"worstRms", worstRms},
                         {"worstScreenErrorPixels", worstScreen},
                         {"worstOutputDifference", worstOutput},
                         {"worstPictureOffEdges", options.pictures ? nlohmann::json(worstPixels) : nlohmann::json(nullptr)},
                         {"worstPictureOnEdges", options.pictures ? nlohmann::json(worstForgiven) : nlohmann::json(nullptr)},
                         {"seconds", seconds},
                         {"framesPerSecond", static_cast<double>(frames->frames.size()) / std::max(seconds, 1e-9)}};
    if (a.timings) report["timings"] = timingsJson(times, totalMs);
    printJson(report);
    return finish(*context, failures || !trianglesOk ? kExitFailure : kExitOk);
  }
  fmt::print("{}: {} of {} frames within tolerance{}; worst position error {:.3e} ({:.2e} of diagonal), worst rms {:.3e}, "
             "worst screen error {:.2e} px, worst output difference {:.2e}",
             failures || !trianglesOk ? "FAIL" : "PASS", frames->frames.size() - failures, frames->frames.size(),
             failedText.empty() ? "" : " (failed: " + failedText + ")", worstMax, worstMax / diagonal, worstRms,
             worstScreen, worstOutput);
  if (options.pictures) {
    fmt::print("; worst picture: {} differing pixels off the triangle edges, {} on them", worstPixels, worstForgiven);
  }
  fmt::print("; {:.2f} s ({:.1f} frames/s)\n", seconds, static_cast<double>(frames->frames.size()) / std::max(seconds, 1e-9));
  if (a.timings) fmt::print("{}", formatTimings(times, totalMs));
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
  addParsedOption(*cmd, "--time", args->time, [](const std::string& t) { return parseSeconds("--time", t); },
                  "Compare one frame at this time (seconds)")
      ->type_name("SECONDS");
  addParsedOption(*cmd, "--frames", args->frames, parseFrameRange,
                  "Frames FIRST:LAST at --fps (default: the whole animation)")
      ->type_name("FIRST:LAST");
  cmd->add_option("--fps", args->fps, "Frames per second for --frames and the default range")->capture_default_str();
  addParsedOption(*cmd, "--size", args->size,
                  [](const std::string& t) { return parseImageSize(t, gpu::kMaxOffscreenDimension); },
                  "Size of the compared renders, WIDTHxHEIGHT")
      ->type_name("WxH")
      ->default_str(formatImageSize(args->size));
  cmd->add_flag("--no-images", args->noImages, "Compare positions only (no renders)");
  cmd->add_flag("--json", args->json, "Print the report as JSON on standard output (docs/json.md) instead of text");
  cmd->add_flag("--timings", args->timings,
                "Print where the command's time went, stage by stage (model, Vulkan, shader, the check's set-up, the "
                "first frame, every frame), and the peak memory; with --json, in the report");
  cmd->add_option("--out-dir", args->outDir,
                  "Write -gpu, -cpu and -diff PNGs of failing frames here (diff: red fails, yellow differs but "
                  "matches nearby, blue on a triangle edge, forgiven)");
  return [args, &global]() -> Outcome { return run(*args, global); };
}

}  // namespace skinview::app
