#pragma once
// Output files of the commands (--out): checked before any work is done, so
// that a bad path fails fast with a message naming it.
#include <filesystem>

#include "engine/util/result.hpp"

namespace skinview::app {

// Creates the output's missing folders and checks that `out` names a file in
// a writable folder. The message starts with "--out PATH".
Result<void> prepareOutput(const std::filesystem::path& out);

}  // namespace skinview::app
