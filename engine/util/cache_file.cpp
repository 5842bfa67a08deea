#include "engine/util/cache_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace skinview {
namespace {

std::string errnoText() { return std::strerror(errno); }

// write(2) until every byte is written; false with errno set on failure.
bool writeAll(int fd, const std::byte* data, size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written;
    size -= static_cast<size_t>(written);
  }
  return true;
}

}  // namespace

Result<std::optional<std::vector<std::byte>>> readCacheFile(const std::filesystem::path& path, uint64_t maxBytes) {
  // Open first, then measure and read the opened file: a writer renaming a new
  // file over `path` meanwhile does not change what this descriptor reads.
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK);  // a FIFO must not block
  if (fd < 0) {
    // ENOTDIR: a file where a folder of the path should be; no entry either.
    if (errno == ENOENT || errno == ENOTDIR) return std::optional<std::vector<std::byte>>();
    return makeError(path.string() + ": cannot open for reading (" + errnoText() + ")");
  }
  struct stat status {};
  std::string failure;
  std::vector<std::byte> bytes;
  if (::fstat(fd, &status) != 0) {
    failure = "cannot read its size (" + errnoText() + ")";
  } else if (!S_ISREG(status.st_mode)) {
    failure = "not a regular file";
  } else if (static_cast<uint64_t>(status.st_size) > maxBytes) {
    failure = std::to_string(status.st_size) + " bytes, more than the limit of " + std::to_string(maxBytes);
  } else {
    bytes.resize(static_cast<size_t>(status.st_size));
    size_t done = 0;
    while (done < bytes.size()) {
      const ssize_t got = ::read(fd, bytes.data() + done, bytes.size() - done);
      if (got < 0 && errno == EINTR) continue;
      if (got < 0) {
        failure = "read failed (" + errnoText() + ")";
        break;
      }
      if (got == 0) {
        failure = "shorter than its size";
        break;
      }
      done += static_cast<size_t>(got);
    }
  }
  ::close(fd);
  if (!failure.empty()) return makeError(path.string() + ": " + failure);
  return std::optional<std::vector<std::byte>>(std::move(bytes));
}

Result<void> writeFileAtomically(const std::filesystem::path& path, std::span<const std::byte> bytes) {
  // Appended piece by piece: GCC 12 at -O2 warns (-Wrestrict, a false positive)
  // on "." + std::string.
  std::string temporary = path.parent_path().empty() ? std::string(".") : path.parent_path().string();
  temporary += "/.";
  temporary += path.filename().string();
  temporary += ".tmp-XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) return makeError(path.string() + ": cannot create a temporary file beside it (" + errnoText() + ")");
  std::string failure;
  if (!writeAll(fd, bytes.data(), bytes.size())) failure = "cannot write " + temporary + " (" + errnoText() + ")";
  if (::close(fd) != 0 && failure.empty()) failure = "cannot write " + temporary + " (" + errnoText() + ")";
  if (failure.empty() && std::rename(temporary.c_str(), path.c_str()) != 0) {
    failure = "cannot rename " + temporary + " to it (" + errnoText() + ")";
  }
  if (!failure.empty()) {
    ::unlink(temporary.c_str());
    return makeError(path.string() + ": " + failure);
  }
  return {};
}

}  // namespace skinview
