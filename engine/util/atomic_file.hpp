#pragma once
// Writing an output file (a PNG, an OBJ, a video, a report) so that readers
// see the old file or the whole new one, never a half-written one, and so
// that concurrent writers (the shards of one render) never share one: the
// bytes go to a temporary file of this process beside the target, which is
// renamed over it at the end. The file gets the permissions open(2) would have
// given it (0666 masked by the umask), not mkstemp's private 0600, so that a
// web server or a colleague can read what skinview wrote. Caches, which are
// private, use their own writer (cache_file.hpp).
#include <sys/types.h>

#include <cstdio>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "engine/util/result.hpp"

namespace skinview {

// 0666 masked by the process's umask (read once; from /proc/self/status when
// the kernel has it, else by setting and restoring the umask).
mode_t ordinaryFileMode();

// The two halves of the scheme, for a writer that fills the file by other
// means (another process, over time). createTemporaryBeside makes the folder
// of `target` when missing and an empty ".NAME.tmp-XXXXXX" of this process
// beside it, with the ordinary permissions; publishTemporary renames it over
// `target` (removing it when that fails). `shown` names the target in
// messages (empty: the path), as below.
Result<std::string> createTemporaryBeside(const std::filesystem::path& target, std::string_view shown = {});
Result<void> publishTemporary(const std::string& temporary, const std::filesystem::path& target,
                              std::string_view shown = {});

// Creates the folder of `path` when missing, writes the file through `fill`
// (which writes to the open stream and returns an error of its own, or
// success), and renames it into place. Error messages start with "cannot
// write 'SHOWN': " (`shown` is how messages name the file; empty: the path).
// On failure the temporary is removed and `path` is left as it was.
Result<void> writeFileAtomically(const std::filesystem::path& path, const std::function<Result<void>(std::FILE*)>& fill,
                                 std::string_view shown = {});

}  // namespace skinview
