#include "engine/util/text_file.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include "engine/util/atomic_file.hpp"

#include <cerrno>
#include <cstring>
#include <fstream>

namespace skinview {

std::string formatByteCount(uint64_t bytes) {
  if (bytes >= (uint64_t{1} << 30) && bytes % (uint64_t{1} << 30) == 0) return std::to_string(bytes >> 30) + " GiB";
  if (bytes >= (uint64_t{1} << 20) && bytes % (uint64_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  if (bytes >= (uint64_t{1} << 10) && bytes % (uint64_t{1} << 10) == 0) return std::to_string(bytes >> 10) + " KiB";
  return std::to_string(bytes) + (bytes == 1 ? " byte" : " bytes");
}

Result<std::string> readFileBounded(const std::filesystem::path& path, uint64_t maxBytes, std::string_view what) {
  const std::string shown = path.string();
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (status.type() == std::filesystem::file_type::not_found) return makeError(shown + ": no such file");
  if (status.type() == std::filesystem::file_type::directory) return makeError(shown + ": is a folder, not a file");
  errno = 0;
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    const int error = errno;
    return makeError(shown + ": cannot open" + (error != 0 ? std::string(": ") + std::strerror(error) : std::string()));
  }
  // A regular file's size is a hint only (it can grow while we read); the
  // loop below is what bounds the memory.
  std::string text;
  if (status.type() == std::filesystem::file_type::regular) {
    const uint64_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > maxBytes) {
      return makeError(shown + ": " + std::to_string(size) + " bytes, larger than the " + formatByteCount(maxBytes) +
                       " limit for " + std::string(what));
    }
    if (!ec) text.reserve(static_cast<size_t>(size));
  }
  char chunk[64 * 1024];
  while (in) {
    in.read(chunk, sizeof chunk);
    const auto got = static_cast<size_t>(in.gcount());
    if (text.size() + got > maxBytes) {
      return makeError(shown + ": larger than the " + formatByteCount(maxBytes) + " limit for " + std::string(what));
    }
    text.append(chunk, got);
  }
  if (in.bad()) return makeError(shown + ": cannot read (an I/O error)");
  return text;
}

Result<void> writeTextFile(const std::filesystem::path& path, std::string_view text) {
  return writeFileAtomically(path, [&](std::FILE* file) -> Result<void> {
    if (std::fwrite(text.data(), 1, text.size(), file) != text.size()) return makeError(std::strerror(errno));
    return {};
  });
}

}  // namespace skinview
