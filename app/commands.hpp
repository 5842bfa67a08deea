#pragma once
// The skinview subcommands. Each registers its options on a CLI11 app and
// runs after parsing, returning an ExitCode.
#include <CLI/CLI.hpp>

#include <functional>
#include <optional>
#include <string>

#include "engine/gpu/device.hpp"

namespace skinview::app {

// Options every command that touches Vulkan shares.
struct GlobalOptions {
  std::optional<std::string> device;  // --device NAME|INDEX
  bool validation = false;            // --validation, or SKINVIEW_VALIDATION=1
};

// Creates the instance and device for a command; prints the reason on failure.
// `features`: device features the command needs beyond the defaults.
std::optional<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features = {});

// Exit code after the work: kExitValidation when validation reported messages.
int finish(const gpu::Instance& instance, int code);

using CommandRunner = std::function<int()>;

CommandRunner addDevicesCommand(CLI::App& app, const GlobalOptions& global);
CommandRunner addRenderCommand(CLI::App& app, const GlobalOptions& global);
// GPU skinning (vs_1_1 through vs11) against the CPU reference skinner.
CommandRunner addCompareCommand(CLI::App& app, const GlobalOptions& global);
// shader check|glsl|spirv|run: the vs11 translator; only `run --backend gpu` touches Vulkan.
CommandRunner addShaderCommand(CLI::App& app, const GlobalOptions& global);

// Model commands: CPU only, no Vulkan (the global options do not apply).
CommandRunner addInfoCommand(CLI::App& app);
CommandRunner addPoseCommand(CLI::App& app);
CommandRunner addExportNativeCommand(CLI::App& app);

}  // namespace skinview::app
