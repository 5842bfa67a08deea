#pragma once
// The options of `skinview render` as typed, and their checked forms. Parsing
// that needs no model (sizes, colours, the camera) happens here, before the
// model is loaded, so that a bad option fails fast with exit status 2.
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
#include "engine/util/result.hpp"

namespace skinview::app {

struct RenderArgs {
  ModelArguments model;
  std::string anim;  // empty: the first animation
  bool bindPose = false;
  std::string time;      // empty: the default (frame_sequence.hpp)
  std::string frames;    // "A:B"
  std::string duration;  // seconds
  float fps = 30.0f;
  std::string size = "640x480";
  std::string out = "render.png";
  std::string background = "0.11,0.12,0.14";
  std::string camera;  // "AZIMUTH,ELEVATION[,DISTANCE]"
  std::string view;    // a preset name
  float fov = 40.0f;
  uint32_t turntable = 0;  // 0: off
  uint32_t msaa = 1;
  bool skeleton = false;
  bool wireframe = false;
  bool grid = false;
  std::string weights;  // a bone name or index
  std::string skinning = "cpu";
  ShaderArguments shader;
  std::string contactSheet;  // "COLSxROWS"
  std::string shard;         // "K/N"
};

// Registers every option on `cmd`, with its help text.
void addRenderOptions(CLI::App& cmd, RenderArgs& args);

// The camera the user asked for. Angles in degrees; no distance: automatic
// framing over the whole animation (and every turntable azimuth).
struct CameraRequest {
  float azimuthDegrees = 20.0f;
  float elevationDegrees = 15.0f;
  std::optional<float> distance;
  float fovYDegrees = 40.0f;
};

// What the options say, before a model is known.
struct RenderSettings {
  ImageSize size;  // of each image (each cell of a contact sheet)
  glm::vec4 background{0.0f};
  CameraRequest camera;
  uint32_t msaa = 1;
  bool gpuSkinning = false;
  FrameRequest frames;  // without the animation's duration and name
};

// Checks every option that needs no model and no device. The message names
// the option.
Result<RenderSettings> parseRenderSettings(const RenderArgs& args, const CLI::App& cmd);

}  // namespace skinview::app
