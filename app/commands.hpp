#pragma once
// The skinview subcommands. Each registers its options on a CLI11 app and
// runs after parsing, returning an Outcome (app/messages.hpp) that main
// prints and turns into the exit status.
#include <CLI/CLI.hpp>

#include <functional>
#include <future>
#include <optional>
#include <string>
#include <vector>

#include "app/messages.hpp"
#include "engine/gpu/device.hpp"
#include "engine/util/result.hpp"
#include "engine/util/stage_times.hpp"

namespace skinview::app {

// Options every command that touches Vulkan shares.
struct GlobalOptions {
  std::optional<std::string> device;  // --device NAME|INDEX
  bool validation = false;            // --validation, or SKINVIEW_VALIDATION=1
  // --no-cache: neither the pipeline cache file nor the SPIR-V cache is read or
  // written (main calls disableCachesForProcess); as SKINVIEW_CACHE_DIR=off.
  bool noCache = false;
};

// Asks the Vulkan loader for lavapipe's driver alone, when that changes
// nothing but the cost: the command line chose no --device (so lavapipe is
// the device used, engine/gpu/device_select), the command does not list
// every device (`devices`), --validation is off (the loader would report
// each driver it leaves out, a message the run counts), the user set none of
// the loader's own driver variables (VK_ICD_FILENAMES, VK_DRIVER_FILES,
// VK_ADD_DRIVER_FILES, VK_LOADER_DRIVERS_SELECT, VK_LOADER_DRIVERS_DISABLE),
// and a lavapipe manifest is where the loader looks. The loader would
// otherwise load and start every installed driver (radv, anv, ...) to list
// devices never used: about 5 MiB and 20 ms here. It sets
// VK_LOADER_DRIVERS_SELECT, so main calls it before any thread starts.
void loadLavapipeAloneByDefault(const GlobalOptions& global, bool listsDevices);

// Creates the instance and device for a command; the error is the reason.
// `features`: device features the command needs beyond the defaults. Unless
// caching is off, merges the device's pipeline cache file (engine/gpu/
// pipeline_cache.hpp) into the device's cache; a file it cannot use is noted
// on stderr and ignored.
Result<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features = {});
// An engine error about the device, with --device named when it was about the
// device the option asked for.
Error deviceError(const GlobalOptions& global, const Error& error);
// The same with extensions: the window's instance extensions for its surface
// and VK_KHR_swapchain on the device.
Result<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features,
                                const std::vector<std::string>& instanceExtensions,
                                const std::vector<std::string>& deviceExtensions);

// openGpu on a thread of its own, started at once, so that a command loads
// its model while Vulkan starts (render's start-up). take() waits for it and
// prints the notes openGpu would have printed, in the caller's thread. The
// destructor waits too: a command that fails before take() still ends the
// start-up cleanly.
class GpuStartup {
 public:
  // `times`, when given, gets the stage "Vulkan instance and device".
  GpuStartup(const GlobalOptions& global, const gpu::FeatureRequirements& features, StageTimes* times = nullptr);
  ~GpuStartup();
  GpuStartup(const GpuStartup&) = delete;
  GpuStartup& operator=(const GpuStartup&) = delete;
  Result<gpu::GpuContext> take();

 private:
  struct Started {
    Result<gpu::GpuContext> context;
    std::vector<std::string> notes;
  };
  std::future<Started> started_;
};

// The outcome after the work, with one more error line and kExitValidation
// when the validation layer reported messages. The context form, when the
// outcome is a success, also saves the device's pipeline cache file (a failure
// to save is a note, not an error); the instance form is for commands that
// made no device.
Outcome finish(const gpu::GpuContext& context, Outcome outcome);
Outcome finish(const gpu::Instance& instance, Outcome outcome);

using CommandRunner = std::function<Outcome()>;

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
// Image commands: CPU only.
CommandRunner addDiffCommand(CLI::App& app);

}  // namespace skinview::app
