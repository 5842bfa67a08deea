#pragma once
// Where skinview keeps its on-disk caches (the Vulkan pipeline cache, compiled
// SPIR-V), or why it keeps none. Caches are an optimisation only: every failure
// here is a reason to work without them, never an exception.
//
//   $SKINVIEW_CACHE_DIR   the folder itself; empty or "off" turns caching off
//   $XDG_CACHE_HOME       <it>/skinview when it is an absolute path (the XDG Base
//                         Directory spec says to ignore a relative one)
//   $HOME                 <it>/.cache/skinview otherwise
//
// --no-cache (disableCachesForProcess) overrides all of them.
#include <filesystem>
#include <optional>
#include <string>

#include "engine/util/result.hpp"

namespace skinview {

struct CacheDir {
  std::optional<std::filesystem::path> path;  // absolute; may not exist yet (see createCacheFolder)
  std::string reason;  // why `path` was chosen, or why there is none ("SKINVIEW_CACHE_DIR is off")
  explicit operator bool() const { return path.has_value(); }
};

// The variables resolveCacheDir reads; std::nullopt: not set.
struct CacheEnvironment {
  std::optional<std::string> skinviewCacheDir;  // SKINVIEW_CACHE_DIR
  std::optional<std::string> xdgCacheHome;      // XDG_CACHE_HOME
  std::optional<std::string> home;              // HOME
};

CacheEnvironment currentCacheEnvironment();

// The rules above for `environment`; a relative SKINVIEW_CACHE_DIR is made
// absolute against the current folder. Pure apart from that.
CacheDir resolveCacheDir(const CacheEnvironment& environment);

// The cache folder of this process: none after disableCachesForProcess(), else
// resolveCacheDir(currentCacheEnvironment()). Reads the environment on each call.
CacheDir resolveCacheDir();

// --no-cache: every later resolveCacheDir() of the process returns no folder.
// Not reversible (a process either caches or it does not).
void disableCachesForProcess();
bool cachesDisabledForProcess();

// Creates `folder` and its parents when missing. Errors name the folder; never throws.
Result<void> createCacheFolder(const std::filesystem::path& folder);

}  // namespace skinview
