// skinview view: the interactive window (app/viewer/).
#include <memory>

#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/option_parsing.hpp"
#include "app/render_options.hpp"
#include "app/viewer/input_script.hpp"
#include "app/video_output.hpp"
#include "app/viewer/viewer_window.hpp"
#include "engine/gpu/offscreen_target.hpp"

namespace skinview::app {
namespace {

struct ViewArgs {
  viewer::ViewerOptions options;
  ImageSize size{1280, 720};
  render::SkinningPath skinning = render::SkinningPath::Cpu;
  std::string script;
  std::string screenshots = ".";
};

}  // namespace

CommandRunner addViewCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<ViewArgs>();
  CLI::App* cmd = app.add_subcommand(
      "view", "Open a window to inspect a model (default: the built-in arm) and its animations; F1 lists the keys");
  addModelArguments(*cmd, args->options.model);
  cmd->add_option("--anim", args->options.anim, "Animation by name or index to start with (default: the first)");
  addParsedOption(*cmd, "--size", args->size,
                  [](const std::string& t) { return parseImageSize(t, gpu::kMaxOffscreenDimension); },
                  "Window size WIDTHxHEIGHT in screen pixels")
      ->type_name("WxH")
      ->default_str(formatImageSize(args->size));
  addParsedOption(*cmd, "--background", args->options.background, parseColor,
                  "Clear colour R,G,B[,A] in [0,1] or #RRGGBB")
      ->type_name("COLOUR")
      ->default_str(formatColor(args->options.background));
  cmd->add_option("--msaa", args->options.msaa, "Samples per pixel (as the device supports; lavapipe: 1 or 4)")
      ->capture_default_str();
  cmd->add_flag("--vsync", args->options.vsync, "Present in step with the display (FIFO) instead of as fast as possible");
  cmd->add_flag("--paused", args->options.paused, "Start paused at 0 s");
  addSkinningOption(*cmd, args->skinning, "Start with cpu or gpu skinning (C switches)");
  addShaderArguments(*cmd, args->options.shader);
  addVsColourOption(*cmd, args->options.vsLinearLight);
  cmd->add_option("--script", args->script,
                  "Replay timed input events and screenshots from FILE on a simulated clock (1/60 s per frame), then "
                  "exit (format: app/viewer/input_script.hpp, docs/viewer.md)");
  cmd->add_option("--screenshots", args->screenshots,
                  "Folder for F12 screenshots (skinview-NNN.png) and F9 recordings (skinview-rec-NNN.EXT)")
      ->capture_default_str();
  cmd->add_option_function<std::string>(
         "--record-format",
         [args](const std::string& name) { args->options.recordFormat = *app::videoFormatNamed(name); },
         "What F9 records: mp4 or mkv (H.264), webm (VP9), gif, webp (through the ffmpeg program); default mp4")
      ->check(CLI::IsMember({"mp4", "mkv", "webm", "gif", "webp"}))
      ->type_name("FORMAT");
  cmd->add_option("--record-fps", args->options.recordFps, "Frames per second of an F9 recording (1 to 120)")
      ->check(CLI::Range(1.0, 120.0))
      ->capture_default_str();
  const CLI::App* command = cmd;
  return [args, &global, command]() -> Outcome {
    viewer::ViewerOptions options = args->options;
    options.width = args->size.width;
    options.height = args->size.height;
    options.gpuSkinning = args->skinning == render::SkinningPath::Gpu || command->count("--shader") > 0 || command->count("--binding") > 0;
    options.screenshotFolder = args->screenshots;
    if (!args->script.empty()) {
      Result<viewer::InputScript> script = viewer::parseInputScript(args->script);
      if (!script) {
        return Outcome::usage(script.error());
      }
      options.script = std::move(script).value();
    }
    return viewer::runViewer(options, global);
  };
}

}  // namespace skinview::app
