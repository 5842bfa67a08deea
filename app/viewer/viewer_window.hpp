#pragma once
// The viewer's window and frame loop: a GLFW window with a Vulkan swapchain,
// the model drawn by the same render::SceneRenderer as `skinview render`
// (so an F12 screenshot of the untouched window equals `render` at the same
// time), the Dear ImGui panel over it, and the inputs of viewer_controls.hpp
// from the window or from an input script.
#include <filesystem>
#include <optional>
#include <string>

#include <glm/glm.hpp>

#include "app/commands.hpp"
#include "app/model_source.hpp"
#include "app/shader_source.hpp"
#include "app/video_output.hpp"
#include "app/viewer/input_script.hpp"
#include "engine/view/defaults.hpp"

namespace skinview::viewer {

struct ViewerOptions {
  app::ModelArguments model;
  std::string anim;  // empty: the first animation
  uint32_t width = 1280, height = 720;  // window size, screen pixels
  glm::vec4 background = view::kDefaultBackground;
  uint32_t msaa = 1;
  bool vsync = false;
  bool gpuSkinning = false;
  bool paused = false;
  bool vsLinearLight = false;  // --vs-colour linear: the vs_1_1 path's colour arithmetic (render::SceneLook)
  app::ShaderArguments shader;
  // Replayed on a simulated clock of kScriptFrameSeconds per frame (see
  // input_script.hpp); window input is ignored then, except resizes.
  std::optional<InputScript> script;
  std::filesystem::path screenshotFolder = ".";  // where F12 writes skinview-<n>.png, F9 skinview-rec-<n>.EXT
  app::VideoFormat recordFormat = app::VideoFormat::Mp4;  // --record-format
  double recordFps = 30.0;                                // --record-fps: frames per second of a recording
};

// Opens the window and runs until it is closed, Escape/Q, or the script
// ends. Prints a summary (frames, seconds, frames per second). Returns an
// exit status (app/exit_codes.hpp); every failure is printed with its reason.
app::Outcome runViewer(const ViewerOptions& options, const app::GlobalOptions& global);

}  // namespace skinview::viewer
