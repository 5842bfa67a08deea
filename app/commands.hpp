#pragma once
// The skinview subcommands. Each registers its options on a CLI11 app and
// runs after parsing, returning an ExitCode.
#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/device.hpp"

namespace skinview::app {

// Options every command that touches Vulkan shares.
struct GlobalOptions {
  std::optional<std::string> device;  // --device NAME|INDEX
  bool validation = false;            // --validation, or SKINVIEW_VALIDATION=1
  // --no-cache: neither the pipeline cache file nor the SPIR-V cache is read or
  // written (main calls disableCachesForProcess); as SKINVIEW_CACHE_DIR=off.
  bool noCache = false;
};

// Creates the instance and device for a command; prints the reason on failure.
// `features`: device features the command needs beyond the defaults. Unless
// caching is off, merges the device's pipeline cache file (engine/gpu/
// pipeline_cache.hpp) into the device's cache; a file it cannot use is noted
// on stderr and ignored.
std::optional<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features = {});
// The same with extensions: the window's instance extensions for its surface
// and VK_KHR_swapchain on the device.
std::optional<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features,
                                       const std::vector<std::string>& instanceExtensions,
                                       const std::vector<std::string>& deviceExtensions);

// Exit code after the work: kExitValidation when validation reported messages.
// The context form, when the result is kExitOk, also saves the device's
// pipeline cache file (a failure to save is a note, not an error); the
// instance form is for commands that made no device.
int finish(const gpu::GpuContext& context, int code);
int finish(const gpu::Instance& instance, int code);

using CommandRunner = std::function<int()>;

CommandRunner addDevicesCommand(CLI::App& app, const GlobalOptions& global);
CommandRunner addRenderCommand(CLI::App& app, const GlobalOptions& global);
// The interactive window (app/viewer/).
CommandRunner addViewCommand(CLI::App& app, const GlobalOptions& global);
// GPU skinning (vs_1_1 through vs11) against the CPU reference skinner.
CommandRunner addCompareCommand(CLI::App& app, const GlobalOptions& global);
// shader check|glsl|spirv|run: the vs11 translator; only `run --backend gpu` touches Vulkan.
CommandRunner addShaderCommand(CLI::App& app, const GlobalOptions& global);

// Model commands: CPU only, no Vulkan (the global options do not apply).
CommandRunner addInfoCommand(CLI::App& app);
CommandRunner addPoseCommand(CLI::App& app);
CommandRunner addExportNativeCommand(CLI::App& app);

}  // namespace skinview::app
