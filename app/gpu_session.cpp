#include <fmt/core.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string_view>
#include <vector>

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

// Set by loadLavapipeAloneByDefault, for the message when no device opens.
bool lavapipeAlone = false;

bool isSet(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && *value != '\0';
}

// The folders the loader searches for driver manifests on Linux, in its order
// (the loader's LoaderDriverInterface.md, "Driver Discovery on Linux"):
// $XDG_CONFIG_HOME, $XDG_CONFIG_DIRS, /etc, $XDG_DATA_HOME, $XDG_DATA_DIRS,
// each with vulkan/icd.d below it.
std::vector<std::filesystem::path> driverManifestFolders() {
  std::vector<std::filesystem::path> roots;
  const char* home = std::getenv("HOME");
  const auto addList = [&roots](const char* variable, std::string_view fallback) {
    const char* value = std::getenv(variable);
    std::string_view list = value != nullptr && *value != '\0' ? std::string_view(value) : fallback;
    while (!list.empty()) {
      const size_t colon = list.find(':');
      const std::string_view entry = list.substr(0, colon);
      if (!entry.empty()) roots.emplace_back(entry);
      list = colon == std::string_view::npos ? std::string_view() : list.substr(colon + 1);
    }
  };
  const std::string homeConfig = home ? std::string(home) + "/.config" : std::string();
  const std::string homeData = home ? std::string(home) + "/.local/share" : std::string();
  addList("XDG_CONFIG_HOME", homeConfig);
  addList("XDG_CONFIG_DIRS", "/etc/xdg");
  roots.emplace_back("/etc");
  addList("XDG_DATA_HOME", homeData);
  addList("XDG_DATA_DIRS", "/usr/local/share:/usr/share");
  for (std::filesystem::path& root : roots) root /= "vulkan/icd.d";
  return roots;
}

// Mesa names lavapipe's manifest lvp_icd.<arch>.json.
constexpr std::string_view kLavapipeManifestPrefix = "lvp_icd";

bool lavapipeManifestInstalled() {
  for (const std::filesystem::path& folder : driverManifestFolders()) {
    std::error_code ec;
    for (std::filesystem::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const std::string name = it->path().filename().string();
      if (name.starts_with(kLavapipeManifestPrefix) && name.ends_with(".json")) return true;
    }
  }
  return false;
}

Outcome reportValidation(const gpu::Instance& instance, Outcome outcome) {
  const uint64_t messages = instance.validationMessageCount();
  if (messages > 0) {
    outcome.add(fmt::format("the Vulkan validation layer reported {} message(s) (see above)", messages), kExitValidation);
  }
  return outcome;
}

}  // namespace

void loadLavapipeAloneByDefault(const GlobalOptions& global, bool listsDevices) {
  // With --validation the loader's messenger reports every driver the
  // selection leaves out, as a warning the validation run would count.
  if (global.device || listsDevices || global.validation) return;
  for (const char* variable : {"VK_ICD_FILENAMES", "VK_DRIVER_FILES", "VK_ADD_DRIVER_FILES", "VK_LOADER_DRIVERS_SELECT",
                               "VK_LOADER_DRIVERS_DISABLE"}) {
    if (isSet(variable)) return;
  }
  if (!lavapipeManifestInstalled()) return;
  // A glob over the manifests' file names (the loader's
  // LoaderInterfaceArchitecture.md, "Driver Select").
  setenv("VK_LOADER_DRIVERS_SELECT", (std::string(kLavapipeManifestPrefix) + "*").c_str(), 1);
  lavapipeAlone = true;
}

Error deviceError(const GlobalOptions& global, const Error& error) {
  // The engine's reason names the device it could not use; the option that
  // asked for it is ours to name.
  if (error.kind == ErrorKind::InvalidArgument && global.device) {
    return makeError("--device " + *global.device + ": " + error.message, error.kind);
  }
  if (lavapipeAlone && error.kind == ErrorKind::NoDevice) {
    return makeError(error.message +
                         " (skinview loaded lavapipe's driver alone, its default device; --device or "
                         "VK_LOADER_DRIVERS_SELECT='*' loads every driver)",
                     error.kind);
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
