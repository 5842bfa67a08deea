#pragma once
// Whole-file reads and writes for cache entries, safe against concurrent
// skinview processes sharing one cache folder (for instance `--shard` runs under
// GNU parallel): a reader sees either no file, the previous file, or the
// complete new one, never a torn write. Never throws.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <span>
#include <vector>

#include "engine/util/result.hpp"

namespace skinview {

// The bytes of `path`; std::nullopt when there is no such file, or a file
// stands where one of its folders should be (a cache miss, not an error). Errors (naming the file): unreadable, not a regular file, or
// larger than `maxBytes` (nothing beyond the limit is read).
Result<std::optional<std::vector<std::byte>>> readCacheFile(const std::filesystem::path& path, uint64_t maxBytes);

// Writes `bytes` to a fresh temporary file in path's folder (".<name>.tmp-XXXXXX",
// mkstemp, so mode 0600: private to the user), then renames it over `path`;
// rename(2) within one file system is atomic. The temporary file is removed on
// any failure. No fsync: an entry lost or damaged by a power cut is detected by
// its reader and rebuilt. The folder must exist. Errors name the file.
Result<void> writeFileAtomically(const std::filesystem::path& path, std::span<const std::byte> bytes);

}  // namespace skinview
