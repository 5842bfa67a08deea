#include "engine/util/text_file.hpp"

#include <fstream>

namespace skinview {

Result<void> writeTextFile(const std::filesystem::path& path, std::string_view text) {
  std::ofstream file(path, std::ios::binary | std::ios::trunc);
  if (!file) return makeError(path.string() + ": cannot open for writing");
  file.write(text.data(), static_cast<std::streamsize>(text.size()));
  file.close();
  if (!file) return makeError(path.string() + ": write failed (disk full?)");
  return {};
}

}  // namespace skinview
