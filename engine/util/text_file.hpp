#pragma once
// Writing a whole text file, for the model and mesh writers.
#include <filesystem>
#include <string_view>

#include "engine/util/result.hpp"

namespace skinview {

// Writes `text` to `path` (replacing it). Errors name the path.
Result<void> writeTextFile(const std::filesystem::path& path, std::string_view text);

}  // namespace skinview
