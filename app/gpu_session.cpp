#include <fmt/core.h>

#include <filesystem>
#include <optional>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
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

int reportValidation(const gpu::Instance& instance, int code) {
  const uint64_t messages = instance.validationMessageCount();
  if (messages > 0) {
    fmt::print(stderr, "skinview: the Vulkan validation layer reported {} message(s) (see above)\n", messages);
    if (code == kExitOk) return kExitValidation;
  }
  return code;
}

}  // namespace

std::optional<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features) {
  return openGpu(global, features, {}, {});
}

std::optional<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features,
                                       const std::vector<std::string>& instanceExtensions,
                                       const std::vector<std::string>& deviceExtensions) {
  gpu::GpuContextOptions options;
  options.instance.validation = global.validation;
  options.instance.extensions = instanceExtensions;
  options.device.request = global.device;
  options.device.features = features;
  options.device.extensions = deviceExtensions;
  Result<gpu::GpuContext> context = gpu::createGpuContext(options);
  if (!context) {
    fmt::print(stderr, "skinview: {}\n", context.error());
    return std::nullopt;
  }
  if (const std::optional<std::filesystem::path> file = pipelineCacheFile(context->device)) {
    if (Result<void> loaded = gpu::loadPipelineCacheFile(context->device, *file); !loaded) {
      fmt::print(stderr, "skinview: note: ignoring the pipeline cache: {}\n", loaded.error());
    }
  }
  return std::move(context).value();
}

int finish(const gpu::Instance& instance, int code) { return reportValidation(instance, code); }

int finish(const gpu::GpuContext& context, int code) {
  code = reportValidation(context.instance, code);
  // Only after success: a failed or complaining run may have stopped half-way.
  if (code != kExitOk) return code;
  if (const std::optional<std::filesystem::path> file = pipelineCacheFile(context.device)) {
    if (Result<void> saved = gpu::savePipelineCacheFile(context.device, *file); !saved) {
      fmt::print(stderr, "skinview: note: the pipeline cache was not saved: {}\n", saved.error());
    }
  }
  return code;
}

}  // namespace skinview::app
