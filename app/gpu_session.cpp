#include <fmt/core.h>

#include <filesystem>
#include <optional>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/messages.hpp"
#include "engine/gpu/pipeline_cache.hpp"
#include "engine/util/cache_dir.hpp"

namespace skinview::app {
namespace {

// Where this device's pipeline cache file lives, or nothing when caching is
// off (--no-cache, SKINVIEW_CACHE_DIR=off, no HOME): the same answer at open
// and at finish, since it depends only on the environment and the device.
std::optional<std::filesystem::path> pipelineCacheFile(const gpu::Device& device) {
  const CacheDir folder = resolveCacheDir();
  if (!folder) return std::nullopt;
  return gpu::pipelineCacheFilePath(device, *folder.path);
}

Outcome reportValidation(const gpu::Instance& instance, Outcome outcome) {
  const uint64_t messages = instance.validationMessageCount();
  if (messages > 0) {
    outcome.add(fmt::format("the Vulkan validation layer reported {} message(s) (see above)", messages), kExitValidation);
  }
  return outcome;
}

}  // namespace

Error deviceError(const GlobalOptions& global, const Error& error) {
  // The engine's reason names the device it could not use; the option that
  // asked for it is ours to name.
  if (error.kind == ErrorKind::InvalidArgument && global.device) {
    return makeError("--device " + *global.device + ": " + error.message, error.kind);
  }
  return error;
}

Result<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features) {
  return openGpu(global, features, {}, {});
}

namespace {

// openGpu with its notes collected instead of printed.
Result<gpu::GpuContext> openGpuCollectingNotes(const GlobalOptions& global, const gpu::FeatureRequirements& features,
                                               const std::vector<std::string>& instanceExtensions,
                                               const std::vector<std::string>& deviceExtensions,
                                               std::vector<std::string>& notes) {
  gpu::GpuContextOptions options;
  options.instance.validation = global.validation;
  options.instance.extensions = instanceExtensions;
  options.device.request = global.device;
  options.device.features = features;
  options.device.extensions = deviceExtensions;
  Result<gpu::GpuContext> context = gpu::createGpuContext(options);
  if (!context) return deviceError(global, context.failure());
  if (const std::optional<std::filesystem::path> file = pipelineCacheFile(context->device)) {
    if (Result<void> loaded = gpu::loadPipelineCacheFile(context->device, *file); !loaded) {
      notes.push_back(fmt::format("ignoring the pipeline cache: {}", loaded.error()));
    }
  }
  return context;
}

}  // namespace

Result<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features,
                                const std::vector<std::string>& instanceExtensions,
                                const std::vector<std::string>& deviceExtensions) {
  std::vector<std::string> notes;
  Result<gpu::GpuContext> context =
      openGpuCollectingNotes(global, features, instanceExtensions, deviceExtensions, notes);
  for (const std::string& note : notes) printNote(note);
  return context;
}

GpuStartup::GpuStartup(const GlobalOptions& global, const gpu::FeatureRequirements& features, StageTimes* times)
    : started_(std::async(std::launch::async, [&global, features, times] {
        const StageTimer timer(times, "Vulkan instance and device");
        Started s{makeError("the GPU start-up did not run"), {}};
        s.context = openGpuCollectingNotes(global, features, {}, {}, s.notes);
        return s;
      })) {}

GpuStartup::~GpuStartup() {
  if (started_.valid()) started_.wait();
}

Result<gpu::GpuContext> GpuStartup::take() {
  Started s = started_.get();
  for (const std::string& note : s.notes) printNote(note);
  return std::move(s.context);
}

Outcome finish(const gpu::Instance& instance, Outcome outcome) { return reportValidation(instance, std::move(outcome)); }

Outcome finish(const gpu::GpuContext& context, Outcome outcome) {
  Outcome code = reportValidation(context.instance, std::move(outcome));
  // Only after success: a failed or complaining run may have stopped half-way.
  if (!code.ok()) return code;
  if (const std::optional<std::filesystem::path> file = pipelineCacheFile(context.device)) {
    if (Result<void> saved = gpu::savePipelineCacheFile(context.device, *file); !saved) {
      printNote(fmt::format("the pipeline cache was not saved: {}", saved.error()));
    }
  }
  return code;
}

}  // namespace skinview::app
