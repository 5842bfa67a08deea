#pragma once
// The options of `skinview render`, typed as CLI11 parses them, and the checks
// across options that need no model. Both happen before the model is loaded,
// so that a bad option fails fast with exit status 2.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>

#include <CLI/CLI.hpp>
#include <glm/glm.hpp>

#include "app/model_source.hpp"
#include "app/option_parsing.hpp"
#include "app/shader_source.hpp"
#include "app/frame_plan.hpp"
#include "engine/image/image_compare.hpp"
#include "app/progress_report.hpp"
#include "engine/render/scene_renderer.hpp"
#include "engine/util/result.hpp"
#include "engine/view/camera.hpp"
#include "engine/view/defaults.hpp"

namespace skinview::app {

// The camera the user asked for. Angles in degrees; no distance: automatic
// framing over the whole animation (and every turntable azimuth).
struct CameraRequest {
  float azimuthDegrees = view::kDefaultAzimuthDegrees;
  float elevationDegrees = view::kDefaultElevationDegrees;
  std::optional<float> distance;
  float fovYDegrees = view::kDefaultFovYDegrees;
};

// The options of `skinview render`, typed by CLI11 as it parses (each value
// checked by its parser in app/option_parsing.hpp or app/frame_plan.hpp).
// What stays text is resolved against the model: --anim and --weights.
struct RenderArgs {
  ModelArguments model;
  std::string anim;  // a name or an index; empty: the first animation
  bool bindPose = false;
  std::optional<float> time;                             // --time, seconds; none: the default still time
  std::optional<std::pair<uint32_t, uint32_t>> frames;   // --frames FIRST:LAST
  std::optional<float> duration;                         // --duration, seconds
  float fps = 30.0f;
  ImageSize size{640, 480};
  std::string out = "render.png";
  // --reference: a PNG (a still, a contact sheet) or a folder of PNGs named as
  // the frames (a sequence) that each output must match (app/image_check.hpp).
  std::string reference;
  image::CompareThresholds referenceThresholds;
  glm::vec4 background = view::kDefaultBackground;
  std::optional<CameraRequest> camera;        // --camera AZIMUTH,ELEVATION[,DISTANCE] (its fov unused)
  std::optional<view::CameraPreset> preset;   // --view NAME
  float fov = view::kDefaultFovYDegrees;
  uint32_t turntable = 0;  // 0: off
  uint32_t msaa = 1;
  bool skeleton = false;
  bool wireframe = false;
  bool grid = false;
  bool vsLinearLight = false;  // --vs-colour linear
  std::string weights;  // a bone name or index
  render::SkinningPath skinning = render::SkinningPath::Cpu;
  ShaderArguments shader;
  std::optional<std::pair<uint32_t, uint32_t>> contactSheet;  // --contact-sheet COLSxROWS
  bool json = false;                       // --json: the summary as JSON on stdout
  bool timings = false;                    // --timings: where the time to the first picture went
  std::optional<ShardOption> shard;        // --shard K/N|auto
  std::optional<uint32_t> shardCount;      // --shard-count N (with --shard auto)
  std::optional<ProgressMode> progress;                       // --progress, or SKINVIEW_PROGRESS
};

// Registers every option on `cmd`, with its help text.
void addRenderOptions(CLI::App& cmd, RenderArgs& args);

// --skinning cpu|gpu (render and view).
CLI::Option* addSkinningOption(CLI::App& cmd, render::SkinningPath& path, const std::string& help);

// --vs-colour d3d9|linear (render and view): `linear` becomes true for linear.
CLI::Option* addVsColourOption(CLI::App& cmd, bool& linear);

// What the options say together, before a model is known (what one option
// alone says stays in RenderArgs: size, background, msaa...).
struct RenderSettings {
  CameraRequest camera;  // --view, then --camera, with --fov
  bool gpuSkinning = false;
  FrameRequest frames;  // without the animation's duration and name
};

// Checks every option that needs no model and no device. The message names
// the option.
Result<RenderSettings> parseRenderSettings(const RenderArgs& args, const CLI::App& cmd);

}  // namespace skinview::app
