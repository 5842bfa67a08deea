#include "engine/util/atomic_file.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <mutex>

namespace skinview {
namespace {

std::string errnoText(int error) { return std::strerror(error); }

// The umask from /proc/self/status ("Umask:\t0022", Linux 4.7 and later).
std::optional<mode_t> umaskFromProc() {
  std::ifstream status("/proc/self/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("Umask:", 0) != 0) continue;
    try {
      return static_cast<mode_t>(std::stoul(line.substr(6), nullptr, 8));
    } catch (const std::exception&) {
      return std::nullopt;
    }
  }
  return std::nullopt;
}

}  // namespace

mode_t ordinaryFileMode() {
  static std::once_flag once;
  static mode_t mode = 0644;
  std::call_once(once, [] {
    std::optional<mode_t> mask = umaskFromProc();
    if (!mask) {
      // Reading the umask means setting it: done once, early (the first
      // output file), and restored at once.
      mask = ::umask(022);
      ::umask(*mask);
    }
    mode = static_cast<mode_t>(0666 & ~*mask);
  });
  return mode;
}

namespace {

// "cannot write 'SHOWN': WHY".
Error writeError(const std::filesystem::path& path, std::string_view shown, const std::string& why) {
  return makeError("cannot write '" + (shown.empty() ? path.string() : std::string(shown)) + "': " + why);
}

}  // namespace

Result<std::string> createTemporaryBeside(const std::filesystem::path& target, std::string_view shown) {
  const std::filesystem::path parent = target.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) {
      return makeError("cannot create folder '" + parent.string() + "' for '" +
                       (shown.empty() ? target.string() : std::string(shown)) + "': " + ec.message());
    }
  }
  std::string temporary = (parent.empty() ? std::string(".") : parent.string()) + "/." + target.filename().string() +
                          ".tmp-XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) return writeError(target, shown, errnoText(errno));
  const int chmodded = ::fchmod(fd, ordinaryFileMode());
  const int saved = errno;
  ::close(fd);
  if (chmodded != 0) {
    std::remove(temporary.c_str());
    return writeError(target, shown, errnoText(saved));
  }
  return temporary;
}

Result<void> publishTemporary(const std::string& temporary, const std::filesystem::path& target, std::string_view shown) {
  std::error_code ec;
  std::filesystem::rename(temporary, target, ec);
  if (!ec) return {};
  std::error_code ignored;
  std::filesystem::remove(temporary, ignored);
  return writeError(target, shown, ec.message());
}

Result<void> writeFileAtomically(const std::filesystem::path& path, const std::function<Result<void>(std::FILE*)>& fill,
                                 std::string_view shown) {
  Result<std::string> temporary = createTemporaryBeside(path, shown);
  if (!temporary) return temporary.failure();
  std::FILE* file = std::fopen(temporary->c_str(), "wb");
  std::string failure = file == nullptr ? errnoText(errno) : std::string();
  if (file != nullptr) {
    if (Result<void> filled = fill(file); !filled) failure = filled.error();
    if (failure.empty() && std::ferror(file) != 0) failure = errnoText(errno);
    const int closed = std::fclose(file);
    if (failure.empty() && closed != 0) failure = errnoText(errno);
  }
  if (!failure.empty()) {
    std::error_code ec;
    std::filesystem::remove(*temporary, ec);
    return writeError(path, shown, failure);
  }
  return publishTemporary(*temporary, path, shown);
}

}  // namespace skinview
