// skinview render: stills, sequences, turntables, contact sheets and shards of
// a model, headlessly to PNG, through the same SceneRenderer as the window.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/image_check.hpp"
#include "app/json_report.hpp"
#include "app/output_path.hpp"
#include "app/progress_report.hpp"
#include "app/render_options.hpp"
#include "app/startup_timings.hpp"
#include "app/video_output.hpp"
#include "engine/gpu/render_pass.hpp"
#include "engine/image/contact_sheet.hpp"
#include "engine/image/png_io.hpp"
#include "engine/image/png_write_queue.hpp"
#include "engine/render/offscreen_render.hpp"
#include "engine/render/scene_renderer.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/scene/weight_heat_map.hpp"
#include "engine/util/freed_memory.hpp"
#include "engine/util/worker_pool.hpp"
#include "engine/view/camera.hpp"

namespace skinview::app {
namespace {

using Clock = std::chrono::steady_clock;

double millisecondsBetween(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double, std::milli>(b - a).count();
}

// The camera of frame 0; later frames add their turntable offset to its
// azimuth. Automatic framing covers the bounds at every azimuth the whole
// sequence (not just this shard) shows, so that all shards frame alike.
view::OrbitCamera baseCamera(const CameraRequest& request, const scene::Bounds& bounds, float aspect,
                               std::optional<uint32_t> turntable) {
  if (request.distance) {
    return view::aimCamera(bounds, request.azimuthDegrees, request.elevationDegrees, *request.distance,
                             request.fovYDegrees);
  }
  if (turntable) {
    std::vector<float> azimuths(*turntable);
    for (uint32_t i = 0; i < *turntable; ++i) {
      azimuths[i] = request.azimuthDegrees + 360.0f * static_cast<float>(i) / static_cast<float>(*turntable);
    }
    return view::frameBoundsOrbit(bounds, aspect, azimuths, request.elevationDegrees, request.fovYDegrees);
  }
  return view::frameBounds(bounds, aspect, request.azimuthDegrees, request.elevationDegrees, request.fovYDegrees);
}

std::string cellLabel(const FrameRequest& request, const PlannedFrame& frame, float baseAzimuth) {
  // A turntable around one pose: the camera's azimuth is what changes.
  if (request.turntable && !request.frames && !request.duration) {
    float azimuth = std::fmod(baseAzimuth + frame.azimuthOffsetDegrees, 360.0f);
    if (azimuth < 0.0f) azimuth += 360.0f;
    return fmt::format("az={:.0f}", static_cast<double>(azimuth));
  }
  return image::contactSheetTimeLabel(frame.seconds);
}

// The video (or animated image) --out names, or nullopt for PNG; an error
// (a usage error) when --out or the options cannot make one: its extension,
// a contact sheet, --reference, {frame}, --shard, an odd size for 4:2:0.
// A video is one file of every planned frame.
Result<std::optional<VideoFormat>> videoOutputOf(const RenderArgs& args, const FrameRequest& frames) {
  const std::optional<VideoFormat> video = videoFormatFor(args.out);
  if (!video) {
    const std::string extension = std::filesystem::path(args.out).extension().string();
    if (!extension.empty() && extension != ".png" && extension != ".PNG") {
      return makeError(fmt::format("--out {}: skinview writes .png pictures, or a video or animated image: {}",
                                   args.out, videoExtensions()));
    }
  } else {
    if (frames.contactSheet) {
      return makeError(fmt::format("--out {}: a contact sheet is a PNG picture", args.out));
    }
    if (!args.reference.empty()) {
      return makeError(fmt::format("--reference checks PNG pictures, not a video ({})", args.out));
    }
    if (hasFramePlaceholder(args.out)) {
      return makeError(fmt::format("--out {}: a video is one file of every frame; drop {{frame}}", args.out));
    }
    if (frames.shard) {
      return makeError(fmt::format("--out {}: each --shard writes frames; give --out DIR/{{frame}}.png and join "
                                   "them (docs/render-command.md, \"Batch schedulers\")",
                                   args.out));
    }
    if (needsEvenSize(*video) && (args.size.width % 2 != 0 || args.size.height % 2 != 0)) {
      return makeError(fmt::format("--size {}x{}: {} needs an even width and height (yuv420p); use {}x{}",
                                   args.size.width, args.size.height, videoFormatDescription(*video),
                                   args.size.width + args.size.width % 2, args.size.height + args.size.height % 2));
    }
  }
  return video;
}

Outcome runRender(const RenderArgs& args, const GlobalOptions& global, const CLI::App& cmd) {
  const auto start = Clock::now();
  StageTimes times(start);  // printed by --timings
  Result<RenderSettings> settings = parseRenderSettings(args, cmd);
  if (!settings) {
    return Outcome::usage(settings.error());
  }
  // What --out asks for is checked before any work, and a video's encoder
  // starts.
  Result<std::optional<VideoFormat>> videoOutput = videoOutputOf(args, settings->frames);
  if (!videoOutput) return Outcome::usage(videoOutput.error());
  const std::optional<VideoFormat> video = *videoOutput;
  std::optional<VideoStartup> videoStartup;
  if (video) videoStartup.emplace(args.out, *video, args.size.width, args.size.height, settings->frames.fps, &times);
  render::SceneLook look;
  look.background = args.background;
  look.skeleton = args.skeleton;
  look.wireframe = args.wireframe;
  look.vsLinearLight = args.vsLinearLight;
  look.grid = args.grid;
  // Vulkan starts on its own thread while the model and its images load.
  GpuStartup gpuStartup(global, render::sceneFeatures(look), &times);
  // Every core for the work split by images or vertices: image decode,
  // framing bounds, mip chains, CPU skinning.
  WorkerPool pool(WorkerPool::availableCores());

  StageTimer loadTime(&times, "model load and image decode");
  Result<ModelSource> source = loadModelArgument(args.model, &pool);
  loadTime.stop();
  if (source) printImportNotes(*source);
  if (!source) {
    return Outcome::failure(source.error());
  }
  StageTimer runtimeTime(&times, "runtime (influences, animations)");
  Result<scene::SkinnedRuntime> built = scene::buildSkinnedRuntime(std::move(source->model));
  runtimeTime.stop();
  if (!built) {
    return Outcome::failure(fmt::format("{}: {}", source->label, built.error()));
  }
  // Held once, shared with the scene renderer; the imported model is done
  // with (a large mesh would otherwise be in memory three times; its indices
  // and textures were moved, not copied). Not const: the textures' pixels
  // are freed once they are on the device.
  const auto runtime = std::make_shared<scene::SkinnedRuntime>(std::move(built).value());
  source->model = {};

  std::optional<size_t> animation;
  FrameRequest request = settings->frames;
  if (!args.bindPose && !runtime->animations.empty()) {
    Result<size_t> found = args.anim.empty() ? Result<size_t>(size_t{0}) : findAnimation(*runtime, args.anim);
    if (!found) {
      return Outcome::usage(found.error());
    }
    animation = *found;
    request.animationDuration = runtime->animations[*found].duration;
    request.animationName = runtime->animations[*found].name;
  } else if (!args.anim.empty()) {
    return Outcome::usage(fmt::format("{} has no animations", source->label));
  }

  Result<FramePlan> plan = planFrames(request);
  if (!plan) {
    return Outcome::usage(plan.error());
  }
  for (const std::string& warning : plan->warnings) printWarning(warning);
  const bool sheet = plan->kind == PlanKind::ContactSheet;
  const bool sequence = plan->kind == PlanKind::Sequence;
  if (sheet) {
    if (auto size = image::checkContactSheetSize(plan->sheetColumns, plan->sheetRows, args.size.width,
                                                 args.size.height);
        !size) {
      return Outcome::usage(fmt::format("--contact-sheet: {}", size.error()));
    }
  }
  if (sheet && hasFramePlaceholder(args.out)) {
    return Outcome::usage(fmt::format("--out {}: a contact sheet is one file; drop {{frame}}", args.out));
  }
  if (auto pattern = checkFramePattern(args.out, sequence && !video); !pattern) {
    return Outcome::usage(pattern.error());
  }
  const uint32_t digits = frameNumberDigits(*plan);
  if (plan->emptyShard()) {
    if (args.json) {
      nlohmann::json report = jsonReport("render");
      report["kind"] = "sequence";
      report["outputs"] = nlohmann::json::array();
      report["frames"] = 0;
      report["totalFrames"] = plan->totalFrames;
      report["shard"] = {settings->frames.shard->first, settings->frames.shard->second};
      printJson(report);
      return kExitOk;
    }
    fmt::print("shard {}/{} of a {}-frame sequence is empty: nothing to render\n", settings->frames.shard->first,
               settings->frames.shard->second, plan->totalFrames);
    return kExitOk;
  }
  // Every output name is formed before any work (a video's is the one file).
  std::vector<std::string> outputs;
  for (const PlannedFrame& frame : plan->frames) {
    Result<std::string> path = video ? Result<std::string>(args.out) : frameFileName(args.out, frame.number, digits);
    if (!path) {
      return Outcome::usage(path.error());
    }
    outputs.push_back(*path);
    if (sheet || video) break;
  }

  // --reference: the PNG each output is checked against, found before any work.
  std::vector<std::string> references;
  if (!args.reference.empty()) {
    std::error_code ec;
    const bool folder = std::filesystem::is_directory(args.reference, ec);
    if (!folder && outputs.size() > 1) {
      return Outcome::usage(fmt::format("--reference {}: a sequence is checked against a folder of PNGs named as its "
                                        "frames",
                                        args.reference));
    }
    for (const std::string& out : outputs) {
      const std::string ref =
          folder ? (std::filesystem::path(args.reference) / std::filesystem::path(out).filename()).string() : args.reference;
      if (!std::filesystem::is_regular_file(ref, ec)) {
        return Outcome::failure(fmt::format("--reference: {} does not exist (the reference of {})", ref, out));
      }
      references.push_back(ref);
    }
  }
  std::vector<ReferenceCheck> checks;
  // Checks picture `i` against its reference, when there is one.
  const auto checkReference = [&](const image::Rgba8Image& picture, size_t i) -> Result<void> {
    if (references.empty()) return {};
    Result<ReferenceCheck> c = checkAgainstReference(picture, outputs[i], references[i], args.referenceThresholds);
    if (!c) return c.failure();
    checks.push_back(std::move(*c));
    return {};
  };

  if (!args.weights.empty()) {
    Result<uint32_t> bone = scene::findBoneArgument(runtime->skeleton, args.weights);
    if (!bone) {
      return Outcome::usage(fmt::format("--weights: {}", bone.error()));
    }
    look.weightsBone = *bone;
  }

  render::SceneRendererDesc desc;
  desc.skinning = settings->gpuSkinning ? render::SkinningPath::Gpu : render::SkinningPath::Cpu;
  desc.look = look;
  // The runtime the scene renderer draws: on the vs_1_1 path, one whose
  // vertices have at most eight influences (limitForVsSkin).
  std::optional<VsSkinInfluences> limited;
  if (settings->gpuSkinning) {
    limited = limitForVsSkin(*runtime);
    if (limited) printNote(fmt::format("{}: {}", source->label, limited->note));
  }
  const std::shared_ptr<scene::SkinnedRuntime> drawn =
      limited ? std::make_shared<scene::SkinnedRuntime>(std::move(limited->runtime)) : runtime;
  if (settings->gpuSkinning) {
    const StageTimer shaderTime(&times, "vs_1_1 shader (read, assemble, check)");
    Result<vsskin::SkinningShader> shader = loadShaderArgument(args.shader, *drawn);
    if (!shader) {
      return Outcome::failure(shader.error());
    }
    desc.shader = std::move(shader).value();
  }
  StageTimer boundsTime(&times, "framing bounds (every frame of the animation)");
  Result<scene::Bounds> bounds = scene::framingBounds(*runtime, animation, &pool);
  boundsTime.stop();
  if (!bounds) {
    return Outcome::failure(bounds.error());
  }
  desc.bounds = *bounds;

  StageTimer waitTime(&times, "waiting for Vulkan");
  Result<gpu::GpuContext> gpuContext = gpuStartup.take();
  waitTime.stop();
  if (!gpuContext) return Outcome::failure(gpuContext.error());
  const gpu::Device& device = gpuContext->device;
  Result<VkSampleCountFlagBits> samples = gpu::sampleCountFlag(device, args.msaa);
  if (!samples) {
    return finish(*gpuContext, Outcome::usage(fmt::format("--msaa: {}", samples.error())));
  }
  // Every output path is checked (and its folders made) before any frame,
  // after the options the device decides on.
  for (const std::string& path : outputs) {
    if (auto ready = prepareOutput(path); !ready) {
      return finish(*gpuContext, Outcome::failure(ready.error()));
    }
  }
  const VkExtent2D extent{args.size.width, args.size.height};
  StageTimer targetTime(&times, "offscreen target");
  // A sequence draws into two colour images in turn, with two frames in
  // flight: a frame is read while the next one draws (below). A still needs
  // one of each.
  const uint32_t slots = plan->frames.size() > 1 ? render::kMaxFramesInFlight : 1;
  Result<render::OffscreenRenderer> targetMade =
      render::OffscreenRenderer::create(device, extent, *samples, gpu::OffscreenReadback::Automatic, slots);
  targetTime.stop();
  if (!targetMade) {
    return finish(*gpuContext, Outcome::failure(targetMade.error()));
  }
  // Optional: both go once the last frame is read back (below).
  std::optional<render::OffscreenRenderer> target(std::move(targetMade).value());
  desc.pass = target->target().passInfo();
  desc.times = &times;
  desc.pool = &pool;
  desc.framesInFlight = slots;
  Result<render::SceneRenderer> sceneMade = render::SceneRenderer::create(device, drawn, desc);
  if (!sceneMade) {
    return finish(*gpuContext, Outcome::failure(sceneMade.error()));
  }
  std::optional<render::SceneRenderer> scene(std::move(sceneMade).value());
  // The textures are on the device: no frame reads their pixels again. The
  // pixels go with the last owner of the library that has them, and what
  // malloc would keep of them returns to the system.
  runtime->materials = scene::withoutTexturePixels(*runtime->materials);
  drawn->materials = runtime->materials;
  returnFreedMemoryToSystem();
  for (const std::string& note : scene->notes()) printNote(note);
  const std::string skinning = settings->gpuSkinning ? scene->skinningDescription() : std::string("CPU");
  if (settings->gpuSkinning && !args.json) fmt::print("skinned on the {}\n", skinning);

  const float aspect = static_cast<float>(extent.width) / static_cast<float>(extent.height);
  const view::OrbitCamera base = baseCamera(settings->camera, *bounds, aspect, request.turntable);
  const image::TextChunks metadata = render::rendererMetadata(device);
  std::optional<VideoWriter> videoWriter;
  if (video) {
    StageTimer videoWait(&times, "waiting for the video encoder");
    Result<VideoWriter> opened = videoStartup->take();
    videoWait.stop();
    if (!opened) return finish(*gpuContext, Outcome::failure(opened.error()));
    // An ffmpeg that has stopped already (no such encoder) is the error now,
    // not after the first frames.
    if (auto running = opened->stillRunning(); !running) return finish(*gpuContext, Outcome::failure(running.error()));
    videoWriter = std::move(opened).value();
  }
  const auto renderStart = Clock::now();
  ProgressReport progress(static_cast<uint32_t>(plan->frames.size()),
                          sequence && !args.json
                              ? chooseProgressMode(static_cast<uint32_t>(plan->frames.size()), args.progress)
                              : ProgressMode::None);
  image::Rgba8Image picture;  // reused by every frame of a sequence
  // PNG frames are written by one thread per core (no more than there are
  // frames), at most one more picture than threads in memory.
  const unsigned writers =
      static_cast<unsigned>(std::min<size_t>(WorkerPool::availableCores(), std::max<size_t>(plan->frames.size(), 1)));
  image::PngWriteQueue pngQueue(writers, writers + 1, metadata, &times);
  size_t reported = 0;  // frames whose progress is shown
  const auto reportWritten = [&](size_t written) {
    for (; reported < written; ++reported) progress.frameDone(plan->frames[reported], outputs[reported]);
  };
  std::vector<image::Rgba8Image> cells;
  std::vector<std::string> labels;
  // Up to two frames are on the device: while it draws frame i + 1, frame
  // i's pixels are read (converted for the encoder, copied for a PNG), and
  // frame i + 2 is then posed into the buffers and the colour image frame i
  // used, and submitted, so that the device goes from one frame to the next
  // without waiting for the host.
  std::optional<StageTimer> firstDraw;
  const auto submitFrame = [&](size_t i) -> Result<void> {
    const PlannedFrame& frame = plan->frames[i];
    view::OrbitCamera camera = base;
    camera.azimuthDegrees = base.azimuthDegrees + frame.azimuthOffsetDegrees;
    StageTimer poseTime(i == 0 ? &times : nullptr, "pose (sample, skin) of the first frame");
    Result<void> prepared = scene->prepareFrame(animation, frame.seconds, camera, aspect);
    poseTime.stop();
    if (!prepared) return makeError(fmt::format("frame {}: {}", frame.number, prepared.error()));
    if (i == 0) firstDraw.emplace(&times, "draw (record, submit, wait)");
    // The last frame's readback waits until what drew it is gone (below).
    target->submit([&scene](VkCommandBuffer commands, VkExtent2D size) { scene->record(commands, size); },
                   look.background, /*readback=*/i + 1 != plan->frames.size());
    return {};
  };
  // A frame that cannot be posed fails the command once the frame before it
  // is written: it is frame `submitted` then, and poseFailure its error.
  size_t submitted = 0;
  std::optional<std::string> poseFailure;
  const auto submitUpTo = [&](size_t count) {
    for (count = std::min(count, plan->frames.size()); !poseFailure && submitted < count;) {
      if (Result<void> posed = submitFrame(submitted); !posed) {
        poseFailure = posed.error();
      } else {
        ++submitted;
      }
    }
  };
  submitUpTo(slots);
  for (size_t i = 0; i < plan->frames.size(); ++i) {
    const PlannedFrame& frame = plan->frames[i];
    if (i == submitted) {
      progress.finish();
      return finish(*gpuContext, Outcome::failure(*poseFailure));
    }
    target->wait();
    if (i == 0) firstDraw.reset();
    // After the last draw, what made the frames goes before its copies are
    // made: the scene's device memory (textures, buffers) before the pixels
    // are copied to the readback buffer and out of it, the target's
    // (attachments, readback buffer) before the picture is encoded, each
    // returned to the system. A still's peak memory is so the draw's, not the
    // draw's plus the readback, the picture and the encoder's.
    const bool last = i + 1 == plan->frames.size();
    if (last) {
      scene.reset();
      returnFreedMemoryToSystem();
      target->copyToReadback(i == 0 ? &times : nullptr);
    }
    // The pixels: converted for the encoder straight from the readback (no
    // copy of the picture), or copied out for a PNG or a contact sheet.
    Result<void> read;
    if (videoWriter) {
      const StageTimer feedTime(i == 0 ? &times : nullptr, "frame to the encoder (from mapped memory)");
      read = videoWriter->write(target->pixels());
    } else {
      target->readInto(picture, i == 0 ? &times : nullptr);
    }
    if (last) {
      target.reset();
      returnFreedMemoryToSystem();
    } else {
      submitUpTo(i + 1 + slots);  // frame i's slot is free: frame i + 2
    }
    Result<void> consumed = [&]() -> Result<void> {
      if (!read) return read;
      if (videoWriter) {
        progress.frameDone(frame, outputs[0]);
        return {};
      }
      if (sheet) {
        cells.push_back(picture);
        labels.push_back(cellLabel(request, frame, base.azimuthDegrees));
        return {};
      }
      if (auto checked = checkReference(picture, i); !checked) return checked;
      // Encoded and written on the queue's threads while the next frame renders.
      Result<image::Rgba8Image> spare = pngQueue.submit(std::move(picture), outputs[i]);
      if (!spare) return spare.failure();
      picture = std::move(spare).value();
      reportWritten(pngQueue.written());
      return {};
    }();
    if (!consumed) {
      if (target) target->waitForAll();  // the frames after i, before the scene that draws them goes
      progress.finish();
      return finish(*gpuContext, Outcome::failure(consumed.error()));
    }
  }
  if (auto written = pngQueue.finish(); !written) {
    progress.finish();
    return finish(*gpuContext, Outcome::failure(written.error()));
  }
  reportWritten(pngQueue.written());
  progress.finish();
  if (videoWriter) {
    if (auto done = videoWriter->finish(); !done) return finish(*gpuContext, Outcome::failure(done.error()));
  }
  if (sheet) {
    Result<image::Rgba8Image> composed = image::composeContactSheet(cells, plan->sheetColumns, plan->sheetRows, labels);
    if (!composed) {
      return finish(*gpuContext, Outcome::failure(fmt::format("--contact-sheet: {}", composed.error())));
    }
    if (auto written = image::writePng(outputs[0], *composed, metadata); !written) {
      return finish(*gpuContext, Outcome::failure(written.error()));
    }
    if (auto checked = checkReference(*composed, 0); !checked) return finish(*gpuContext, Outcome::failure(checked.error()));
  }
  const size_t mismatches = static_cast<size_t>(
      std::count_if(checks.begin(), checks.end(), [](const ReferenceCheck& c) { return !c.result.pass; }));
  const ExitCode verdict = mismatches == 0 ? kExitOk : kExitFailure;
  const auto end = Clock::now();

  if (args.json) {
    const double renderMs = millisecondsBetween(renderStart, end);
    const size_t frames = sheet ? cells.size() : plan->frames.size();
    nlohmann::json report = jsonReport("render");
    report["kind"] = sheet ? "contactSheet" : plan->kind == PlanKind::Still ? "still" : "sequence";
    report["outputs"] = video || sheet ? std::vector<std::string>{outputs[0]} : outputs;
    report["format"] = video ? nlohmann::json(videoFormatDescription(*video)) : nlohmann::json("PNG");
    report["frames"] = frames;
    report["frameNumbers"] = {plan->frames.front().number, plan->frames.back().number};
    report["totalFrames"] = plan->totalFrames;
    report["shard"] = settings->frames.shard ? nlohmann::json({settings->frames.shard->first, settings->frames.shard->second})
                                             : nlohmann::json(nullptr);
    report["fps"] = plan->kind == PlanKind::Still ? nlohmann::json(nullptr) : nlohmann::json(request.fps);
    report["width"] = extent.width;
    report["height"] = extent.height;
    report["model"] = source->label;
    report["animation"] = animation ? nlohmann::json(runtime->animations[*animation].name) : nlohmann::json(nullptr);
    report["skinning"] = skinning;
    report["device"] = device.info().name;
    report["setupMs"] = millisecondsBetween(start, renderStart);
    report["renderMs"] = renderMs;
    report["totalMs"] = millisecondsBetween(start, end);
    report["framesPerSecond"] = 1000.0 * static_cast<double>(frames) / std::max(renderMs, 1e-3);
    if (!references.empty()) {
      nlohmann::json results = nlohmann::json::array();
      for (const ReferenceCheck& c : checks) results.push_back(referenceJson(c, args.referenceThresholds));
      report["reference"] = {{"path", args.reference}, {"pictures", checks.size()},
                             {"matching", checks.size() - mismatches}, {"pass", mismatches == 0}, {"results", results}};
    } else {
      report["reference"] = nullptr;
    }
    if (args.timings) report["timings"] = timingsJson(times, millisecondsBetween(start, end));
    printJson(report);
    return finish(*gpuContext, verdict);
  }
  const std::string what =
      animation ? fmt::format("'{}'", runtime->animations[*animation].name) : std::string("bind pose");
  if (plan->kind == PlanKind::Still) {
    fmt::print("wrote {} ({}x{}, {}, {} at {:g} s) on {}: set-up {:.0f} ms, render {:.0f} ms, total {:.0f} ms\n",
               outputs[0], extent.width, extent.height, source->label, what,
               static_cast<double>(plan->frames[0].seconds), device.info().name, millisecondsBetween(start, renderStart),
               millisecondsBetween(renderStart, end), millisecondsBetween(start, end));
  } else if (sheet) {
    const double renderMs = millisecondsBetween(renderStart, end);
    fmt::print("wrote {} ({}x{} cells of {}x{}, {}, {}) on {}: set-up {:.0f} ms, render {:.0f} ms ({} frame{}, {:.1f} "
               "frames/s), total {:.0f} ms\n",
               outputs[0], plan->sheetColumns, plan->sheetRows, extent.width, extent.height, source->label, what,
               device.info().name, millisecondsBetween(start, renderStart), renderMs, cells.size(),
               cells.size() == 1 ? "" : "s",
               1000.0 * static_cast<double>(cells.size()) / std::max(renderMs, 1e-3), millisecondsBetween(start, end));
  } else {
    const std::string shardText =
        settings->frames.shard ? fmt::format(" (shard {}/{} of {} frames)", settings->frames.shard->first,
                                             settings->frames.shard->second, plan->totalFrames)
                               : std::string();
    const std::string videoText =
        video ? fmt::format(" as {} at {:g} fps", videoFormatDescription(*video), request.fps) : std::string();
    fmt::print("wrote frames {}..{} to {}{}{} ({}x{}, {}, {}) on {}: set-up {:.0f} ms; {}\n", plan->frames.front().number,
               plan->frames.back().number, args.out, videoText, shardText, extent.width, extent.height, source->label,
               what, device.info().name, millisecondsBetween(start, renderStart), progress.summary());
  }
  if (args.timings) fmt::print("{}", formatTimings(times, millisecondsBetween(start, end)));
  if (!references.empty()) {
    for (const ReferenceCheck& c : checks) {
      if (c.result.pass) continue;
      fmt::print("reference: {} against {}: {}; wrote {} and {}\n", c.output, c.reference, c.result.summary(),
                 c.actualImage, c.diffImage);
    }
    double worstShare = 0.0;
    int worstChannel = 0;
    for (const ReferenceCheck& c : checks) {
      worstShare = std::max(worstShare, c.result.differingFraction);
      worstChannel = std::max(worstChannel, c.result.maxChannelDifference);
    }
    fmt::print("reference {}: {}, {} of {} {}; worst differing share {:.3g} %, max channel difference {}\n",
               args.reference, mismatches == 0 ? "PASS" : "FAIL", checks.size() - mismatches, checks.size(),
               checks.size() == 1 ? "picture matches" : "pictures match", 100.0 * worstShare, worstChannel);
  }
  return finish(*gpuContext, verdict);
}

}  // namespace

CommandRunner addRenderCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a model (default: the built-in arm) headlessly to PNG: a still, a sequence ({frame} in --out), a "
      "turntable or a contact sheet; or a sequence to one video or animated image (--out NAME.mp4|.mkv|.webm|.gif|.webp)");
  addRenderOptions(*cmd, *args);
  const CLI::App* command = cmd;
  return [args, &global, command]() -> Outcome { return runRender(*args, global, *command); };
}

}  // namespace skinview::app
