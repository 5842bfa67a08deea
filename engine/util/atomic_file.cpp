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

Result<void> writeFileAtomically(const std::filesystem::path& path, const std::function<Result<void>(std::FILE*)>& fill,
                                 std::string_view shownName) {
  const std::string shown = shownName.empty() ? path.string() : std::string(shownName);
  const auto failed = [&](const std::string& why) { return makeError("cannot write '" + shown + "': " + why); };
  const std::filesystem::path parent = path.parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) return makeError("cannot create folder '" + parent.string() + "' for '" + shown + "': " + ec.message());
  }
  std::string temporary = (parent.empty() ? std::string(".") : parent.string()) + "/." + path.filename().string() +
                          ".tmp-XXXXXX";
  const int fd = ::mkstemp(temporary.data());
  if (fd < 0) return failed(errnoText(errno));
  if (::fchmod(fd, ordinaryFileMode()) != 0) {
    const int saved = errno;
    ::close(fd);
    std::remove(temporary.c_str());
    return failed(errnoText(saved));
  }
  std::FILE* file = ::fdopen(fd, "wb");
  if (file == nullptr) {
    const int saved = errno;
    ::close(fd);
    std::remove(temporary.c_str());
    return failed(errnoText(saved));
  }
  std::string failure;
  if (Result<void> filled = fill(file); !filled) failure = filled.error();
  if (failure.empty() && std::ferror(file) != 0) failure = errnoText(errno);
  const int closed = std::fclose(file);
  if (failure.empty() && closed != 0) failure = errnoText(errno);
  std::error_code ec;
  if (failure.empty()) {
    std::filesystem::rename(temporary, path, ec);
    if (ec) failure = ec.message();
  }
  if (!failure.empty()) {
    std::filesystem::remove(temporary, ec);
    return failed(failure);
  }
  return {};
}

}  // namespace skinview
