#include "app/output_path.hpp"

#include <unistd.h>

#include <system_error>

namespace skinview::app {

Result<void> prepareOutput(const std::filesystem::path& out) {
  if (out.empty() || out.filename().empty()) return makeError("--out '" + out.string() + "' names no file");
  std::filesystem::path folder = out.parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  if (ec) return makeError("--out " + out.string() + ": cannot create folder " + folder.string() + ": " + ec.message());
  if (std::filesystem::is_directory(out, ec)) return makeError("--out " + out.string() + " is a folder");
  if (::access(folder.c_str(), W_OK) != 0) {
    return makeError("--out " + out.string() + ": folder " + folder.string() + " is not writable");
  }
  return {};
}

}  // namespace skinview::app
