#include "app/render_options.hpp"

#include "app/image_check.hpp"
#include "app/video_output.hpp"

#include <cstdlib>
#include <charconv>
#include <cmath>
#include <vector>

#include <fmt/format.h>

#include "engine/gpu/offscreen_target.hpp"
#include "engine/view/camera.hpp"

namespace skinview::app {
namespace {

std::string presetNames() {
  std::string names;
  for (const view::CameraPreset& p : view::cameraPresets()) names += (names.empty() ? "" : ", ") + std::string(p.name);
  return names;
}

// Comma-separated finite numbers.
std::optional<std::vector<float>> parseNumbers(const std::string& text) {
  std::vector<float> values;
  size_t start = 0;
  while (true) {
    const size_t comma = text.find(',', start);
    const std::string part = text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    float value = 0.0f;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size() || !std::isfinite(value)) {
      return std::nullopt;
    }
    values.push_back(value);
    if (comma == std::string::npos) return values;
    start = comma + 1;
  }
}

// --camera AZIMUTH,ELEVATION[,DISTANCE].
Result<CameraRequest> parseCameraOption(const std::string& text) {
  const std::string form = "--camera '" + text +
                           "': expected AZIMUTH,ELEVATION[,DISTANCE] (degrees, degrees from -90 to 90, scene "
                           "units > 0; no distance: framed automatically)";
  const std::optional<std::vector<float>> v = parseNumbers(text);
  if (!v || v->size() < 2 || v->size() > 3) return makeError(form);
  if (!((*v)[1] >= -90.0f && (*v)[1] <= 90.0f)) return makeError(form);
  if (v->size() == 3 && !((*v)[2] > 0.0f)) return makeError(form);
  CameraRequest camera;
  camera.azimuthDegrees = (*v)[0];
  camera.elevationDegrees = (*v)[1];
  if (v->size() == 3) camera.distance = (*v)[2];
  return camera;
}

// --view NAME.
Result<view::CameraPreset> parsePreset(const std::string& name) {
  const std::optional<view::CameraPreset> preset = view::findCameraPreset(name);
  if (!preset) return makeError("--view '" + name + "' is not a preset (presets: " + presetNames() + ")");
  return *preset;
}

}  // namespace

CLI::Option* addSkinningOption(CLI::App& cmd, render::SkinningPath& path, const std::string& help) {
  return addParsedOption(
             cmd, "--skinning", path,
             [](const std::string& text) -> Result<render::SkinningPath> {
               if (text == "cpu") return render::SkinningPath::Cpu;
               if (text == "gpu") return render::SkinningPath::Gpu;
               return makeError("--skinning '" + text + "' is not cpu or gpu");
             },
             help)
      ->type_name("cpu|gpu")
      ->default_str(path == render::SkinningPath::Gpu ? "gpu" : "cpu");
}

void addRenderOptions(CLI::App& cmd, RenderArgs& a) {
  addModelArguments(cmd, a.model);
  CLI::Option* anim = cmd.add_option("--anim", a.anim, "Animation by name or index (default: the first)");
  cmd.add_flag("--bind-pose", a.bindPose, "Render the bind pose instead of an animation")->excludes(anim);

  const std::string timing = "Time";
  addParsedOption(cmd, "--time", a.time, [](const std::string& t) { return parseSeconds("--time", t); },
                  "Seconds into the animation for a still (default: 30 % of its length; past the end: a warning and "
                  "the last pose)")
      ->type_name("SECONDS")
      ->group(timing);
  addParsedOption(cmd, "--frames", a.frames, parseFrameRange,
                  "A sequence: frame numbers FIRST:LAST at --fps, both included")
      ->type_name("FIRST:LAST")
      ->group(timing);
  addParsedOption(cmd, "--duration", a.duration, [](const std::string& t) { return parseSeconds("--duration", t); },
                  "A sequence from 0 s: round(D * fps) frames, a loop of D seconds")
      ->type_name("SECONDS")
      ->group(timing);
  cmd.add_option("--fps", a.fps, "Frames per second of a sequence (0.001 to 1000)")
      ->capture_default_str()
      ->group(timing);
  addParsedOption(cmd, "--shard", a.shard, parseShardOption,
                  "Render only block K of N (K/N, from 1) of a sequence: N processes or machines write every frame "
                  "once together. auto: K and N from the batch scheduler (a Slurm job array, a Kubernetes Indexed "
                  "Job, GNU parallel; docs/render-command.md)")
      ->type_name("K/N|auto")
      ->group(timing);
  cmd.add_option("--shard-count", a.shardCount,
                 "With --shard auto: the number of tasks (required for a Kubernetes Indexed Job's completions and "
                 "GNU parallel; checked against a Slurm array's)")
      ->check(CLI::Range(1u, 1u << 24))
      ->type_name("N")
      ->group(timing);

  const std::string output = "Output";
  addParsedOption(cmd, "--size", a.size,
                  [](const std::string& t) { return parseImageSize(t, gpu::kMaxOffscreenDimension); },
                  "Image size WIDTHxHEIGHT, 1 to 8192 each (each cell of a contact sheet)")
      ->type_name("WxH")
      ->default_str(formatImageSize(a.size))
      ->group(output);
  cmd.add_option("--reference", a.reference,
                 "Check each picture against a reference: a PNG for a still or a contact sheet, a folder of PNGs named "
                 "as the frames for a sequence; a failing frame gets NAME-actual.png and NAME-diff.png beside it, and "
                 "the exit status is 1 (the metric of skinview diff)")
      ->type_name("REF.png|DIR")
      ->group(output);
  addThresholdOptions(cmd, a.referenceThresholds);
  cmd.add_flag("--timings", a.timings,
               "Print where the command's time went, stage by stage (model, Vulkan, textures, pipelines, and the first "
               "frame's pose, draw, readback and PNG), and the peak memory; with --json, in the report")
      ->group(output);
  cmd.add_flag("--json", a.json,
               "Print the summary as JSON on standard output (docs/json.md) instead of text; no per-frame lines")
      ->group(output);
  cmd.add_option("--out", a.out,
                 "Output PNG; {frame} (or {frame:W} for W digits) is replaced by the frame number, which a sequence "
                 "of PNGs needs; or one video or animated image of every frame: .mp4 or .mkv (H.264), .webm (VP9), "
                 ".gif, .webp (through the ffmpeg program); missing folders are created")
      ->capture_default_str()
      ->group(output);
  addParsedOption(cmd, "--contact-sheet", a.contactSheet, parseContactSheet,
                  "One PNG of COLSxROWS frames spread over the animation (or --frames/--duration/--turntable), each "
                  "labelled with its time (a turntable's with its azimuth)")
      ->type_name("COLSxROWS")
      ->group(output);
  addParsedOption(cmd, "--progress", a.progress, parseProgressMode,
                  "How a sequence reports its progress: bar (redrawn on stderr), lines (one per frame on stdout) or "
                  "none; default: a bar on a terminal, lines otherwise")
      ->type_name("MODE")
      ->envname("SKINVIEW_PROGRESS")
      ->group(output);

  const std::string cameraGroup = "Camera";
  addParsedOption(cmd, "--camera", a.camera, parseCameraOption,
                  fmt::format("AZIMUTH,ELEVATION[,DISTANCE]: degrees about +y from +z, degrees above the ground (-90 "
                              "to 90), scene units (default {:g},{:g} framed automatically over the whole animation)",
                              static_cast<double>(view::kDefaultAzimuthDegrees),
                              static_cast<double>(view::kDefaultElevationDegrees)))
      ->type_name("AZ,EL[,DIST]")
      ->group(cameraGroup);
  addParsedOption(cmd, "--view", a.preset, parsePreset,
                  "A camera preset: " + presetNames() + " (--camera overrides its angles)")
      ->type_name("NAME")
      ->group(cameraGroup);
  cmd.add_option("--fov", a.fov, "Vertical field of view in degrees, 1 to 170")
      ->check(CLI::Range(1.0f, 170.0f))
      ->capture_default_str()
      ->group(cameraGroup);
  cmd.add_option("--turntable", a.turntable,
                 "Orbit the camera once every N frames (N frames at --time, or with --frames/--duration while the "
                 "animation plays)")
      ->check(CLI::Range(1u, kMaxSequenceFrames))
      ->group(cameraGroup);

  const std::string look = "Look";
  addParsedOption(cmd, "--background", a.background, parseColor, "Clear colour R,G,B[,A] in [0,1] or #RRGGBB")
      ->type_name("COLOUR")
      ->default_str(formatColor(a.background))
      ->group(look);
  cmd.add_option("--msaa", a.msaa, "Samples per pixel (1, 2, 4, 8, ... as the device supports; lavapipe: 1 or 4)")
      ->capture_default_str()
      ->group(look);
  cmd.add_flag("--skeleton", a.skeleton, "Draw the bones over the mesh, visible through it")->group(look);
  cmd.add_flag("--wireframe", a.wireframe, "Draw the triangle edges over the surface")->group(look);
  cmd.add_flag("--grid", a.grid, "Draw a ground grid under the model (x axis red, z axis blue)")->group(look);
  cmd.add_option("--weights", a.weights,
                 "A heat map of one bone's skinning weights (bone name or index; blue 0 to red 1), following the "
                 "animation")
      ->group(look);

  const std::string skinning = "Skinning";
  addSkinningOption(cmd, a.skinning,
                    "cpu: the CPU skinner, lit per pixel; gpu: a translated vs_1_1 shader, lit per vertex by it "
                    "(--shader and --binding imply gpu)")
      ->group(skinning);
  addShaderArguments(cmd, a.shader);
  addVsColourOption(cmd, a.vsLinearLight)->group(skinning);
}

CLI::Option* addVsColourOption(CLI::App& cmd, bool& linear) {
  return cmd
      .add_option_function<std::string>(
          "--vs-colour", [&linear](const std::string& v) { linear = v == "linear"; },
          "The vs_1_1 path's colour arithmetic: d3d9 (display space, as the shaders were written for; the default) "
          "or linear (the shader's colours decoded, lit with the linear texel, encoded to sRGB as the CPU path is)")
      ->type_name("d3d9|linear")
      ->check(CLI::IsMember({"d3d9", "linear"}));
}

Result<RenderSettings> parseRenderSettings(const RenderArgs& args, const CLI::App& cmd) {
  RenderSettings s;
  // --view gives the angles, --camera overrides them; --fov applies to both.
  if (args.preset) {
    s.camera.azimuthDegrees = args.preset->azimuthDegrees;
    s.camera.elevationDegrees = args.preset->elevationDegrees;
  }
  if (args.camera) {
    s.camera.azimuthDegrees = args.camera->azimuthDegrees;
    s.camera.elevationDegrees = args.camera->elevationDegrees;
    s.camera.distance = args.camera->distance;
  }
  s.camera.fovYDegrees = args.fov;
  if (args.msaa < 1 || args.msaa > 64 || (args.msaa & (args.msaa - 1)) != 0) {
    return makeError("--msaa " + std::to_string(args.msaa) + " is not a power of two from 1 to 64");
  }
  for (const char* option : {"--anim", "--weights"}) {
    if (cmd.count(option) > 0 && cmd.get_option(option)->as<std::string>().empty()) {
      return makeError(std::string(option) + " is empty: give a value or leave the option out");
    }
  }
  const bool shaderNamed = cmd.count("--shader") > 0 || cmd.count("--binding") > 0;
  if (shaderNamed && cmd.count("--skinning") > 0 && args.skinning == render::SkinningPath::Cpu) {
    return makeError("--skinning cpu with --shader or --binding: a vs_1_1 shader skins on the GPU (drop one of them)");
  }
  s.gpuSkinning = args.skinning == render::SkinningPath::Gpu || shaderNamed;

  FrameRequest& f = s.frames;
  f.time = args.time;
  f.frames = args.frames;
  f.duration = args.duration;
  f.fps = args.fps;
  if (args.turntable > 0) f.turntable = args.turntable;
  f.contactSheet = args.contactSheet;
  if (args.shardCount && !(args.shard && args.shard->fromScheduler)) {
    return makeError("--shard-count goes with --shard auto");
  }
  if (args.shard && args.shard->fromScheduler) {
    Result<std::pair<uint32_t, uint32_t>> shard = shardFromScheduler(
        [](const char* name) -> std::optional<std::string> {
          const char* value = std::getenv(name);
          return value && *value ? std::optional<std::string>(value) : std::nullopt;
        },
        args.shardCount);
    if (!shard) return shard.failure();
    f.shard = *shard;
  } else if (args.shard) {
    f.shard = args.shard->fixed;
  }
  // A numbered sequence or a video plays the whole animation unless told otherwise.
  f.wholeAnimationByDefault = hasFramePlaceholder(args.out) || videoFormatFor(args.out).has_value();
  return s;
}

}  // namespace skinview::app
