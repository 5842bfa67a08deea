#include "app/render_options.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "engine/gpu/offscreen_target.hpp"
#include "engine/render/camera.hpp"

namespace skinview::app {
namespace {

std::string presetNames() {
  std::string names;
  for (const render::CameraPreset& p : render::cameraPresets()) names += (names.empty() ? "" : ", ") + std::string(p.name);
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

Result<CameraRequest> parseCamera(const RenderArgs& args) {
  CameraRequest camera;
  camera.fovYDegrees = args.fov;
  if (!(args.fov >= 1.0f && args.fov <= 170.0f)) {
    return makeError("--fov " + std::to_string(args.fov) + " is outside 1 to 170 degrees");
  }
  if (!args.view.empty()) {
    const std::optional<render::CameraPreset> preset = render::findCameraPreset(args.view);
    if (!preset) return makeError("--view '" + args.view + "' is not a preset (presets: " + presetNames() + ")");
    camera.azimuthDegrees = preset->azimuthDegrees;
    camera.elevationDegrees = preset->elevationDegrees;
  }
  if (!args.camera.empty()) {
    const std::string form = "--camera '" + args.camera +
                             "': expected AZIMUTH,ELEVATION[,DISTANCE] (degrees, degrees from -90 to 90, scene "
                             "units > 0; no distance: framed automatically)";
    const std::optional<std::vector<float>> v = parseNumbers(args.camera);
    if (!v || v->size() < 2 || v->size() > 3) return makeError(form);
    if (!((*v)[1] >= -90.0f && (*v)[1] <= 90.0f)) return makeError(form);
    if (v->size() == 3 && !((*v)[2] > 0.0f)) return makeError(form);
    camera.azimuthDegrees = (*v)[0];
    camera.elevationDegrees = (*v)[1];
    if (v->size() == 3) camera.distance = (*v)[2];
  }
  return camera;
}

}  // namespace

void addRenderOptions(CLI::App& cmd, RenderArgs& a) {
  addModelArguments(cmd, a.model);
  CLI::Option* anim = cmd.add_option("--anim", a.anim, "Animation by name or index (default: the first)");
  cmd.add_flag("--bind-pose", a.bindPose, "Render the bind pose instead of an animation")->excludes(anim);

  const std::string timing = "Time";
  cmd.add_option("--time", a.time,
                 "Seconds into the animation for a still (default: 30 % of its length; past the end: a warning and "
                 "the last pose)")
      ->group(timing);
  cmd.add_option("--frames", a.frames, "A sequence: frame numbers FIRST:LAST at --fps, both included")->group(timing);
  cmd.add_option("--duration", a.duration, "A sequence from 0 s: round(D * fps) frames, a loop of D seconds")
      ->group(timing);
  cmd.add_option("--fps", a.fps, "Frames per second of a sequence (0.001 to 1000)")
      ->capture_default_str()
      ->group(timing);
  cmd.add_option("--shard", a.shard,
                 "Render only block K of N (K/N, from 1) of a sequence: N processes or machines write every frame "
                 "once together")
      ->group(timing);

  const std::string output = "Output";
  cmd.add_option("--size", a.size, "Image size WIDTHxHEIGHT, 1 to 8192 each (each cell of a contact sheet)")
      ->capture_default_str()
      ->group(output);
  cmd.add_option("--out", a.out,
                 "Output PNG; {frame} (or {frame:W} for W digits) is replaced by the frame number, which a sequence "
                 "needs; missing folders are created")
      ->capture_default_str()
      ->group(output);
  cmd.add_option("--contact-sheet", a.contactSheet,
                 "One PNG of COLSxROWS frames spread over the animation (or --frames/--duration/--turntable), each "
                 "labelled with its time (a turntable's with its azimuth)")
      ->group(output);

  const std::string cameraGroup = "Camera";
  cmd.add_option("--camera", a.camera,
                 "AZIMUTH,ELEVATION[,DISTANCE]: degrees about +y from +z, degrees above the ground (-90 to 90), "
                 "scene units (default 20,15 framed automatically over the whole animation)")
      ->group(cameraGroup);
  cmd.add_option("--view", a.view, "A camera preset: " + presetNames() + " (--camera overrides its angles)")
      ->group(cameraGroup);
  cmd.add_option("--fov", a.fov, "Vertical field of view in degrees, 1 to 170")->capture_default_str()->group(cameraGroup);
  cmd.add_option("--turntable", a.turntable,
                 "Orbit the camera once every N frames (N frames at --time, or with --frames/--duration while the "
                 "animation plays)")
      ->check(CLI::Range(1u, kMaxSequenceFrames))
      ->group(cameraGroup);

  const std::string look = "Look";
  cmd.add_option("--background", a.background, "Clear colour R,G,B[,A] in [0,1] or #RRGGBB")
      ->capture_default_str()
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
  cmd.add_option("--skinning", a.skinning,
                 "cpu: the CPU skinner, lit per pixel; gpu: a translated vs_1_1 shader, lit per vertex by it "
                 "(--shader and --binding imply gpu)")
      ->check(CLI::IsMember({"cpu", "gpu"}))
      ->capture_default_str()
      ->group(skinning);
  addShaderArguments(cmd, a.shader);
}

Result<RenderSettings> parseRenderSettings(const RenderArgs& args, const CLI::App& cmd) {
  RenderSettings s;
  Result<ImageSize> size = parseImageSize(args.size, gpu::kMaxOffscreenDimension);
  if (!size) return makeError(size.error());
  s.size = *size;
  Result<glm::vec4> background = parseColor(args.background);
  if (!background) return makeError(background.error());
  s.background = *background;
  Result<CameraRequest> camera = parseCamera(args);
  if (!camera) return makeError(camera.error());
  s.camera = *camera;
  if (args.msaa < 1 || args.msaa > 64 || (args.msaa & (args.msaa - 1)) != 0) {
    return makeError("--msaa " + std::to_string(args.msaa) + " is not a power of two from 1 to 64");
  }
  s.msaa = args.msaa;
  for (const char* option : {"--anim", "--weights", "--time", "--frames", "--duration", "--camera", "--view"}) {
    if (cmd.count(option) > 0 && cmd.get_option(option)->as<std::string>().empty()) {
      return makeError(std::string(option) + " is empty: give a value or leave the option out");
    }
  }
  const bool shaderNamed = cmd.count("--shader") > 0 || cmd.count("--binding") > 0;
  if (shaderNamed && cmd.count("--skinning") > 0 && args.skinning == "cpu") {
    return makeError("--skinning cpu with --shader or --binding: a vs_1_1 shader skins on the GPU (drop one of them)");
  }
  s.gpuSkinning = args.skinning == "gpu" || shaderNamed;

  FrameRequest& f = s.frames;
  if (!args.time.empty()) {
    Result<float> t = parseSeconds("--time", args.time);
    if (!t) return makeError(t.error());
    f.time = *t;
  }
  if (!args.frames.empty()) {
    auto range = parseFrameRange(args.frames);
    if (!range) return makeError(range.error());
    f.frames = *range;
  }
  if (!args.duration.empty()) {
    Result<float> d = parseSeconds("--duration", args.duration);
    if (!d) return makeError(d.error());
    f.duration = *d;
  }
  f.fps = args.fps;
  if (args.turntable > 0) f.turntable = args.turntable;
  if (!args.contactSheet.empty()) {
    auto sheet = parseContactSheet(args.contactSheet);
    if (!sheet) return makeError(sheet.error());
    f.contactSheet = *sheet;
  }
  if (!args.shard.empty()) {
    auto shard = parseShard(args.shard);
    if (!shard) return makeError(shard.error());
    f.shard = *shard;
  }
  f.wholeAnimationByDefault = hasFramePlaceholder(args.out);
  return s;
}

}  // namespace skinview::app
