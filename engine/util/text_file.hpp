#pragma once
// Whole-file reads and writes with the size caps that keep a hostile or
// mistaken input (a 10 GiB file, /dev/zero, a FIFO that never ends) from
// eating the machine. docs/limits.md lists every cap.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/util/result.hpp"

namespace skinview {

// The caps of the text inputs read through readFileBounded (bytes).
// A vs_1_1 source or interface sidecar: vs11's own cap on each file it
// preprocesses (vs11::PreprocessorOptions::maxFileBytes; a test keeps them equal).
inline constexpr uint64_t kMaxShaderFileBytes = uint64_t{1} << 20;
inline constexpr uint64_t kMaxShaderCasesFileBytes = uint64_t{64} << 20;  // `shader run --cases` JSON

// "4 MiB", "512 KiB", "100 bytes": a limit as the messages print it.
std::string formatByteCount(uint64_t bytes);

// Reads all of `path` into memory, but never more than `maxBytes`: it reads
// (rather than trusting a size), so a pipe or a device is bounded too. Errors
// name the path: "x.vsh: no such file", "x.vsh: is a folder, not a file",
// "x.vsh: cannot open: Permission denied", "x.vsh: cannot read: ...", and
// "x.vsh: larger than the 1 MiB limit for <what>".
Result<std::string> readFileBounded(const std::filesystem::path& path, uint64_t maxBytes, std::string_view what);

// Writes `text` to `path` (replacing it). Errors name the path.
Result<void> writeTextFile(const std::filesystem::path& path, std::string_view text);

}  // namespace skinview
