#include "app/video_output.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "engine/util/atomic_file.hpp"

extern char** environ;

namespace skinview::app {
namespace {

struct FormatInfo {
  VideoFormat format;
  const char* extension;
  const char* description;
  const char* encoder;  // as `ffmpeg -encoders` lists it
  std::vector<std::string> outputArguments;
};

const std::vector<FormatInfo>& formats() {
  static const std::vector<FormatInfo> all = {
      {VideoFormat::Mp4, ".mp4", "H.264 in MP4", "libx264",
       {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"}},
      {VideoFormat::Mkv, ".mkv", "H.264 in Matroska", "libx264",
       {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p", "-f", "matroska"}},
      {VideoFormat::Webm, ".webm", "VP9 in WebM", "libvpx-vp9",
       {"-c:v", "libvpx-vp9", "-crf", "32", "-b:v", "0", "-deadline", "realtime", "-cpu-used", "8", "-row-mt", "1",
        "-pix_fmt", "yuv420p", "-f", "webm"}},
      {VideoFormat::Gif, ".gif", "an animated GIF (its palette made from every frame)", "gif",
       {"-filter_complex", "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a",
        "-loop", "0", "-f", "gif"}},
      {VideoFormat::Webp, ".webp", "an animated WebP", "libwebp_anim",
       {"-c:v", "libwebp_anim", "-quality", "80", "-loop", "0", "-f", "webp"}},
  };
  return all;
}

const FormatInfo& info(VideoFormat f) {
  for (const FormatInfo& i : formats()) {
    if (i.format == f) return i;
  }
  return formats().front();
}

// ffmpeg on the PATH, or empty.
std::string findFfmpeg() {
  const char* path = std::getenv("PATH");
  std::stringstream dirs(path ? path : "/usr/bin:/bin");
  for (std::string dir; std::getline(dirs, dir, ':');) {
    if (dir.empty()) continue;
    const std::string candidate = dir + "/ffmpeg";
    if (::access(candidate.c_str(), X_OK) == 0) return candidate;
  }
  return {};
}

// Runs `argv` with stdout to a file, stdin from `stdinFd` (or /dev/null),
// stderr to `stderrPath`; returns the child's pid.
Result<pid_t> spawn(const std::vector<std::string>& argv, int stdinFd, const std::string& stdoutPath,
                    const std::string& stderrPath) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  if (stdinFd >= 0) {
    posix_spawn_file_actions_adddup2(&actions, stdinFd, 0);
  } else {
    posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  }
  posix_spawn_file_actions_addopen(&actions, 1, stdoutPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  posix_spawn_file_actions_addopen(&actions, 2, stderrPath.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0600);
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  pid_t pid = -1;
  const int rc = ::posix_spawn(&pid, argv[0].c_str(), &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) return makeError(fmt::format("cannot start {}: {}", argv[0], std::strerror(rc)));
  return pid;
}

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
}

std::string readText(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The last lines of ffmpeg's messages, on one line.
std::string lastLines(const std::string& text, size_t lines = 3) {
  std::vector<std::string> all;
  std::stringstream s(text);
  for (std::string line; std::getline(s, line);) {
    if (!line.empty()) all.push_back(line);
  }
  std::string out;
  for (size_t i = all.size() > lines ? all.size() - lines : 0; i < all.size(); ++i) out += (out.empty() ? "" : "; ") + all[i];
  return out.empty() ? "no message" : out;
}

std::string temporaryPath(const std::string& target, const char* suffix) {
  const std::filesystem::path p(target);
  const std::string dir = p.has_parent_path() ? p.parent_path().string() : ".";
  std::string name = dir + "/." + p.filename().string() + suffix + "XXXXXX";
  const int fd = ::mkstemp(name.data());
  if (fd < 0) return {};
  ::close(fd);
  return name;
}

}  // namespace

std::optional<VideoFormat> videoFormatFor(std::string_view path) {
  std::string lower(path);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const FormatInfo& i : formats()) {
    const std::string_view ext = i.extension;
    if (lower.size() > ext.size() && lower.compare(lower.size() - ext.size(), ext.size(), ext) == 0) return i.format;
  }
  return std::nullopt;
}

const char* videoFormatDescription(VideoFormat format) { return info(format).description; }

const char* videoFileExtension(VideoFormat format) { return info(format).extension; }

std::optional<VideoFormat> videoFormatNamed(std::string_view name) {
  for (const FormatInfo& i : formats()) {
    if (name == std::string_view(i.extension).substr(1)) return i.format;
  }
  return std::nullopt;
}

const char* videoExtensions() { return ".mp4, .mkv, .webm, .gif, .webp"; }

bool needsEvenSize(VideoFormat format) {
  return format == VideoFormat::Mp4 || format == VideoFormat::Mkv || format == VideoFormat::Webm;
}

VideoWriter::VideoWriter(VideoWriter&& other) noexcept { *this = std::move(other); }

VideoWriter& VideoWriter::operator=(VideoWriter&& other) noexcept {
  if (this != &other) {
    abandon();
    path_ = std::move(other.path_);
    temporary_ = std::move(other.temporary_);
    errorLog_ = std::move(other.errorLog_);
    width_ = other.width_;
    height_ = other.height_;
    frames_ = other.frames_;
    pipe_ = std::exchange(other.pipe_, -1);
    child_ = std::exchange(other.child_, -1);
  }
  return *this;
}

VideoWriter::~VideoWriter() { abandon(); }

void VideoWriter::abandon() {
  if (pipe_ >= 0) ::close(std::exchange(pipe_, -1));
  if (child_ > 0) {
    ::kill(child_, SIGTERM);
    waitFor(std::exchange(child_, -1));
  }
  std::error_code ec;
  if (!temporary_.empty()) std::filesystem::remove(std::exchange(temporary_, {}), ec);
  if (!errorLog_.empty()) std::filesystem::remove(std::exchange(errorLog_, {}), ec);
}

std::string VideoWriter::failure(const std::string& what) {
  const std::string messages = errorLog_.empty() ? std::string() : lastLines(readText(errorLog_));
  abandon();
  return fmt::format("cannot write '{}': {}{}", path_, what, messages.empty() ? "" : " (ffmpeg: " + messages + ")");
}

Result<VideoWriter> VideoWriter::open(const std::string& path, VideoFormat format, uint32_t width, uint32_t height,
                                      double fps) {
  const FormatInfo& f = info(format);
  const std::string ffmpeg = findFfmpeg();
  if (ffmpeg.empty()) {
    return makeError(fmt::format("cannot write '{}': {} needs the ffmpeg program, which is not on the PATH (Debian: "
                                 "apt install ffmpeg); or write PNG frames with --out DIR/{{frame}}.png",
                                 path, f.extension));
  }
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(parent, ec);
    if (ec) return makeError(fmt::format("cannot create folder '{}' for '{}': {}", parent.string(), path, ec.message()));
  }
  // The encoder, asked for before any frame is rendered.
  const std::string listing = temporaryPath(path, ".encoders-");
  const std::string listingErrors = temporaryPath(path, ".encoders-err-");
  if (listing.empty() || listingErrors.empty()) return makeError(fmt::format("cannot write '{}': {}", path, std::strerror(errno)));
  Result<pid_t> probe = spawn({ffmpeg, "-hide_banner", "-encoders"}, -1, listing, listingErrors);
  const std::string encoders = probe ? (waitFor(*probe), readText(listing)) : std::string();
  std::error_code ec;
  std::filesystem::remove(listing, ec);
  std::filesystem::remove(listingErrors, ec);
  if (!probe) return makeError(fmt::format("cannot write '{}': {}", path, probe.error()));
  if (encoders.find(std::string(" ") + f.encoder + " ") == std::string::npos) {
    return makeError(fmt::format("cannot write '{}': the system's ffmpeg ({}) has no {} encoder, which {} needs", path,
                                 ffmpeg, f.encoder, f.extension));
  }

  VideoWriter w;
  w.path_ = path;
  w.width_ = width;
  w.height_ = height;
  w.temporary_ = temporaryPath(path, ".tmp-");
  w.errorLog_ = temporaryPath(path, ".ffmpeg-log-");
  if (w.temporary_.empty() || w.errorLog_.empty()) return makeError(w.failure(std::strerror(errno)));
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return makeError(w.failure(std::strerror(errno)));
  // A dead encoder makes write() fail with EPIPE, which is reported, rather
  // than kill the process.
  ::signal(SIGPIPE, SIG_IGN);
  std::vector<std::string> argv = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgba", "-s", fmt::format("{}x{}", width, height),
                                   "-framerate", fmt::format("{}", fps), "-i", "pipe:0", "-fps_mode", "passthrough"};
  argv.insert(argv.end(), f.outputArguments.begin(), f.outputArguments.end());
  argv.push_back(w.temporary_);
  Result<pid_t> child = spawn(argv, fds[0], "/dev/null", w.errorLog_);
  ::close(fds[0]);
  if (!child) {
    ::close(fds[1]);
    return makeError(w.failure(child.error()));
  }
  w.child_ = *child;
  w.pipe_ = fds[1];
  return w;
}

Result<void> VideoWriter::write(const image::Rgba8Image& frame) {
  if (pipe_ < 0) return makeError(fmt::format("cannot write '{}': the video is closed", path_));
  if (frame.width != width_ || frame.height != height_ || frame.pixels.size() != size_t{width_} * height_ * 4) {
    return makeError(failure(fmt::format("a frame of {}x{} in a {}x{} video", frame.width, frame.height, width_, height_)));
  }
  const uint8_t* at = frame.pixels.data();
  size_t left = frame.pixels.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_, at, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return makeError(failure("the encoder stopped"));
    at += n;
    left -= static_cast<size_t>(n);
  }
  ++frames_;
  return {};
}

Result<void> VideoWriter::finish() {
  if (pipe_ < 0 || child_ < 0) return makeError(fmt::format("cannot write '{}': the video is closed", path_));
  ::close(std::exchange(pipe_, -1));
  const int status = waitFor(std::exchange(child_, -1));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return makeError(failure(WIFEXITED(status) ? fmt::format("ffmpeg exited with status {}", WEXITSTATUS(status))
                                               : std::string("ffmpeg was killed")));
  }
  if (::chmod(temporary_.c_str(), ordinaryFileMode()) != 0) return makeError(failure(std::strerror(errno)));
  std::error_code ec;
  std::filesystem::rename(temporary_, path_, ec);
  if (ec) return makeError(failure(ec.message()));
  temporary_.clear();
  std::filesystem::remove(std::exchange(errorLog_, {}), ec);
  return {};
}

}  // namespace skinview::app
