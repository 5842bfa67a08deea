#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <system_error>

#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/option_parsing.hpp"
#include "engine/gpu/offscreen_target.hpp"
#include "engine/image/png_io.hpp"
#include "engine/render/offscreen_render.hpp"
#include "engine/scene/procedural_mesh.hpp"

namespace skinview::app {
namespace {

struct RenderArgs {
  std::string size = "640x480";
  std::string out = "render.png";
  std::string background = "0.11,0.12,0.14";
  float azimuth = 35.0f;
  float elevation = 20.0f;
};

// Creates the output's folder and checks that it can be written, so that a
// bad --out fails before any rendering.
Result<void> prepareOutput(const std::filesystem::path& out) {
  if (out.empty() || out.filename().empty()) return makeError("--out '" + out.string() + "' names no file");
  std::filesystem::path folder = out.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return makeError("--out " + out.string() + ": cannot create folder " + folder.string() + ": " + ec.message());
  if (std::filesystem::is_directory(out, ec)) return makeError("--out " + out.string() + " is a folder");
  if (::access(folder.c_str(), W_OK) != 0) {
    return makeError("--out " + out.string() + ": folder " + folder.string() + " is not writable");
  }
  return {};
}

}  // namespace

CommandRunner addRenderCommand(CLI::App& app, const GlobalOptions& global) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* cmd = app.add_subcommand("render", "Render the built-in scene headlessly to a PNG file");
  cmd->add_option("--size", args->size, "Image size WIDTHxHEIGHT, 1 to 8192 each")->capture_default_str();
  cmd->add_option("--out", args->out, "Output PNG path (missing folders are created)")->capture_default_str();
  cmd->add_option("--background", args->background, "Clear colour R,G,B[,A] in [0,1] or #RRGGBB")
      ->capture_default_str();
  cmd->add_option("--azimuth", args->azimuth, "Camera azimuth in degrees about +y")->capture_default_str();
  cmd->add_option("--elevation", args->elevation, "Camera elevation in degrees, -89 to 89")
      ->check(CLI::Range(-89.0f, 89.0f))
      ->capture_default_str();

  return [args, &global]() -> int {
    Result<ImageSize> size = parseImageSize(args->size, gpu::kMaxOffscreenDimension);
    if (!size) {
      fmt::print(stderr, "skinview render: {}\n", size.error());
      return kExitUsage;
    }
    Result<glm::vec4> background = parseColor(args->background);
    if (!background) {
      fmt::print(stderr, "skinview render: {}\n", background.error());
      return kExitUsage;
    }
    const std::filesystem::path out = args->out;
    if (auto ready = prepareOutput(out); !ready) {
      fmt::print(stderr, "skinview render: {}\n", ready.error());
      return kExitFailure;
    }

    const auto start = std::chrono::steady_clock::now();
    std::optional<gpu::GpuContext> gpuContext = openGpu(global);
    if (!gpuContext) return kExitFailure;
    const gpu::Device& device = gpuContext->device;

    render::StillOptions options;
    options.size = {size->width, size->height};
    options.background = *background;
    options.azimuthDegrees = args->azimuth;
    options.elevationDegrees = args->elevation;
    const auto renderStart = std::chrono::steady_clock::now();
    Result<image::Rgba8Image> picture = render::renderStill(device, scene::makeStaticArmMesh(), options);
    if (!picture) {
      fmt::print(stderr, "skinview render: {}\n", picture.error());
      return finish(gpuContext->instance, kExitFailure);
    }
    const auto renderEnd = std::chrono::steady_clock::now();
    if (auto written = image::writePng(out, *picture, render::rendererMetadata(device)); !written) {
      fmt::print(stderr, "skinview render: {}\n", written.error());
      return finish(gpuContext->instance, kExitFailure);
    }
    const auto end = std::chrono::steady_clock::now();
    auto ms = [](auto a, auto b) { return std::chrono::duration<double, std::milli>(b - a).count(); };
    fmt::print("wrote {} ({}x{}) on {}: set-up {:.0f} ms, render {:.0f} ms, total {:.0f} ms\n", out.string(),
               size->width, size->height, device.info().name, ms(start, renderStart), ms(renderStart, renderEnd),
               ms(start, end));
    return finish(gpuContext->instance, kExitOk);
  };
}

}  // namespace skinview::app
