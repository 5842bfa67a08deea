#include "engine/util/cache_dir.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cstdlib>
#include <system_error>

namespace skinview {
namespace {

std::atomic<bool> gCachesDisabled{false};

std::optional<std::string> environmentVariable(const char* name) {
  const char* value = std::getenv(name);
  if (value == nullptr) return std::nullopt;
  return std::string(value);
}

bool isOff(const std::string& value) {
  std::string lower = value;
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower == "off";
}

}  // namespace

CacheEnvironment currentCacheEnvironment() {
  return {environmentVariable("SKINVIEW_CACHE_DIR"), environmentVariable("XDG_CACHE_HOME"),
          environmentVariable("HOME")};
}

CacheDir resolveCacheDir(const CacheEnvironment& environment) {
  namespace fs = std::filesystem;
  if (environment.skinviewCacheDir) {
    const std::string& value = *environment.skinviewCacheDir;
    if (value.empty()) return {std::nullopt, "SKINVIEW_CACHE_DIR is empty: caching is off"};
    if (isOff(value)) return {std::nullopt, "SKINVIEW_CACHE_DIR is " + value + ": caching is off"};
    std::error_code error;
    fs::path absolute = fs::absolute(value, error);
    if (error) return {std::nullopt, "SKINVIEW_CACHE_DIR " + value + " cannot be made absolute: " + error.message()};
    return {absolute.lexically_normal(), "SKINVIEW_CACHE_DIR"};
  }
  // Relative or empty XDG_CACHE_HOME: ignored, as the XDG spec requires.
  if (environment.xdgCacheHome && fs::path(*environment.xdgCacheHome).is_absolute()) {
    return {(fs::path(*environment.xdgCacheHome) / "skinview").lexically_normal(), "XDG_CACHE_HOME"};
  }
  if (environment.home && fs::path(*environment.home).is_absolute()) {
    return {(fs::path(*environment.home) / ".cache" / "skinview").lexically_normal(), "HOME"};
  }
  return {std::nullopt, "no cache folder: neither XDG_CACHE_HOME nor HOME is an absolute path"};
}

CacheDir resolveCacheDir() {
  if (cachesDisabledForProcess()) return {std::nullopt, "caching is off for this process"};
  return resolveCacheDir(currentCacheEnvironment());
}

void disableCachesForProcess() { gCachesDisabled.store(true); }

bool cachesDisabledForProcess() { return gCachesDisabled.load(); }

Result<void> createCacheFolder(const std::filesystem::path& folder) {
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) return makeError(folder.string() + ": cannot create the cache folder (" + error.message() + ")");
  if (!std::filesystem::is_directory(folder, error)) {
    return makeError(folder.string() + ": the cache folder is not a folder");
  }
  return {};
}

}  // namespace skinview
