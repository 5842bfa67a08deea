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
#include <sstream>
#include <utility>
#include <vector>

#include <fmt/core.h>

#include "engine/util/atomic_file.hpp"
#include "engine/util/text_file.hpp"

extern char** environ;

namespace skinview::app {
namespace {

constexpr int kPipeBytes = 1 << 20;  // Linux's default pipe-max-size

// The frames that may wait for the encoder (videoFeedFrames).
constexpr size_t kFeedBytes = size_t{32} << 20;
constexpr size_t kMinFeedFrames = 2, kMaxFeedFrames = 64;

struct FormatInfo {
  VideoFormat format;
  const char* extension;
  const char* description;
  const char* encoder;  // as ffmpeg names it (-c:v, and "Unknown encoder 'NAME'" when it lacks it)
  PipeLayout layout;    // what the pipe carries: 4:2:0 for the encoders that store it
  std::vector<std::string> outputArguments;
};

// ffmpeg's description of the raw frames on the pipe. 4:2:0 frames are
// image::rgbaToYuv420's, and their colour tags go with them into the stream,
// so a player shows the picture's colours (BT.709, TV range, sRGB transfer)
// instead of guessing.
std::vector<std::string> inputArguments(PipeLayout layout, uint32_t width, uint32_t height, double fps) {
  std::vector<std::string> args = {"-f", "rawvideo", "-pix_fmt", layout == PipeLayout::Yuv420 ? "yuv420p" : "rgba",
                                   "-s", fmt::format("{}x{}", width, height), "-framerate", fmt::format("{}", fps)};
  if (layout == PipeLayout::Yuv420) {
    args.insert(args.end(), {"-color_range", "tv", "-colorspace", "bt709", "-color_primaries", "bt709", "-color_trc",
                             "iec61966-2-1"});
  }
  return args;
}

const std::vector<FormatInfo>& formats() {
  static const std::vector<FormatInfo> all = {
      {VideoFormat::Mp4, ".mp4", "H.264 in MP4", "libx264", PipeLayout::Yuv420,
       {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p", "-movflags", "+faststart", "-f", "mp4"}},
      {VideoFormat::Mkv, ".mkv", "H.264 in Matroska", "libx264", PipeLayout::Yuv420,
       {"-c:v", "libx264", "-preset", "veryfast", "-crf", "18", "-pix_fmt", "yuv420p", "-f", "matroska"}},
      {VideoFormat::Webm, ".webm", "VP9 in WebM", "libvpx-vp9", PipeLayout::Yuv420,
       {"-c:v", "libvpx-vp9", "-crf", "32", "-b:v", "0", "-deadline", "realtime", "-cpu-used", "8", "-row-mt", "1",
        "-pix_fmt", "yuv420p", "-f", "webm"}},
      {VideoFormat::Gif, ".gif", "an animated GIF (its palette made from every frame)", "gif", PipeLayout::Rgba,
       {"-filter_complex", "[0:v]split[a][b];[a]palettegen=stats_mode=full[p];[b][p]paletteuse=dither=sierra2_4a",
        "-loop", "0", "-f", "gif"}},
      {VideoFormat::Webp, ".webp", "an animated WebP", "libwebp_anim", PipeLayout::Rgba,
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

// Runs `argv` with stdin from `stdinFd`, stdout to `stdoutFd` and stderr to
// the file `stderrPath`; returns the child's pid.
Result<pid_t> spawn(const std::vector<std::string>& argv, int stdinFd, int stdoutFd, const std::string& stderrPath) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, stdinFd, 0);
  posix_spawn_file_actions_adddup2(&actions, stdoutFd, 1);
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

// How ffmpeg ended, from waitpid's status: "ffmpeg exited with status 1".
std::string exitDescription(int status) {
  return WIFEXITED(status) ? fmt::format("ffmpeg exited with status {}", WEXITSTATUS(status))
                           : std::string("ffmpeg was killed");
}

int waitFor(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  return status;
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

// A private file in the temporary folder for ffmpeg's messages, or empty.
std::string logFile() {
  std::error_code ec;
  std::string name = (std::filesystem::temp_directory_path(ec) / "skinview-ffmpeg-XXXXXX").string();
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

bool needsEvenSize(VideoFormat format) { return info(format).layout == PipeLayout::Yuv420; }

size_t videoFeedFrames(size_t frameBytes) {
  return std::clamp<size_t>(kFeedBytes / std::max<size_t>(frameBytes, 1), kMinFeedFrames, kMaxFeedFrames);
}

VideoWriter::VideoWriter(VideoWriter&& other) noexcept { *this = std::move(other); }

VideoWriter& VideoWriter::operator=(VideoWriter&& other) noexcept {
  if (this != &other) {
    abandon();
    path_ = std::move(other.path_);
    ffmpeg_ = std::move(other.ffmpeg_);
    format_ = other.format_;
    temporary_ = std::move(other.temporary_);
    errorLog_ = std::move(other.errorLog_);
    width_ = other.width_;
    height_ = other.height_;
    frames_ = other.frames_;
    pipe_ = std::exchange(other.pipe_, -1);
    child_ = std::exchange(other.child_, -1);
    feed_ = std::move(other.feed_);
  }
  return *this;
}

VideoWriter::~VideoWriter() { abandon(); }

void VideoWriter::abandon() {
  // The encoder goes first: a feed blocked in write() then fails with EPIPE
  // and can be joined before its pipe is closed.
  if (child_ > 0) ::kill(child_, SIGTERM);
  feed_.reset();
  if (pipe_ >= 0) ::close(std::exchange(pipe_, -1));
  if (child_ > 0) waitFor(std::exchange(child_, -1));
  std::error_code ec;
  if (!temporary_.empty()) std::filesystem::remove(std::exchange(temporary_, {}), ec);
  if (!errorLog_.empty()) std::filesystem::remove(std::exchange(errorLog_, {}), ec);
}

std::string VideoWriter::failure(const std::string& what) {
  Result<std::string> log = errorLog_.empty() ? Result<std::string>(std::string())
                                              : readFileBounded(errorLog_, 1u << 20, "ffmpeg's messages");
  const std::string messages = log && !log->empty() ? lastLines(*log) : std::string();
  abandon();
  const FormatInfo& f = info(format_);
  const bool noEncoder = log && log->find(fmt::format("Unknown encoder '{}'", f.encoder)) != std::string::npos;
  const std::string reason =
      noEncoder ? fmt::format("the system's ffmpeg ({}) has no {} encoder, which {} needs", ffmpeg_, f.encoder, f.extension)
                : what;
  return fmt::format("cannot write '{}': {}{}", path_, reason, messages.empty() ? "" : " (ffmpeg: " + messages + ")");
}

Result<void> VideoWriter::stillRunning() {
  if (child_ < 0) return makeError(fmt::format("cannot write '{}': the video is closed", path_));
  int status = 0;
  pid_t done = 0;
  while ((done = ::waitpid(child_, &status, WNOHANG)) < 0 && errno == EINTR) {
  }
  if (done != child_) return {};
  child_ = -1;  // reaped
  return makeError(failure(exitDescription(status)));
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
  // The encoder is not asked for first (`ffmpeg -encoders` would be a second
  // process loading some 200 libraries): an ffmpeg without it stops at once
  // with "Unknown encoder", which failure() turns into the message.
  VideoWriter w;
  w.path_ = path;
  w.ffmpeg_ = ffmpeg;
  w.format_ = format;
  w.width_ = width;
  w.height_ = height;
  // The video goes to a temporary beside the target (engine/util/atomic_file).
  Result<std::string> temporary = createTemporaryBeside(path);
  if (!temporary) return temporary.failure();
  w.temporary_ = std::move(*temporary);
  w.errorLog_ = logFile();
  if (w.errorLog_.empty()) return makeError(w.failure(std::strerror(errno)));
  int fds[2];
  if (::pipe2(fds, O_CLOEXEC) != 0) return makeError(w.failure(std::strerror(errno)));
  // A pipe holds 64 KiB by default: a 3.7 MB frame would cross it in about 60
  // turns of the two processes. Asking for more (up to the system's
  // pipe-max-size) only saves time; without it the frames still go through.
  (void)::fcntl(fds[1], F_SETPIPE_SZ, kPipeBytes);
  const int devNull = ::open("/dev/null", O_WRONLY | O_CLOEXEC);
  if (devNull < 0) {
    const int saved = errno;
    ::close(fds[0]);
    ::close(fds[1]);
    return makeError(w.failure(std::strerror(saved)));
  }
  // A dead encoder makes write() fail with EPIPE, which is reported, rather
  // than kill the process.
  ::signal(SIGPIPE, SIG_IGN);
  std::vector<std::string> argv = {ffmpeg, "-hide_banner", "-loglevel", "error", "-y"};
  const std::vector<std::string> input = inputArguments(f.layout, width, height, fps);
  argv.insert(argv.end(), input.begin(), input.end());
  argv.insert(argv.end(), {"-i", "pipe:0", "-fps_mode", "passthrough"});
  argv.insert(argv.end(), f.outputArguments.begin(), f.outputArguments.end());
  argv.push_back(w.temporary_);
  Result<pid_t> child = spawn(argv, fds[0], devNull, w.errorLog_);
  ::close(fds[0]);
  ::close(devNull);
  if (!child) {
    ::close(fds[1]);
    return makeError(w.failure(child.error()));
  }
  w.child_ = *child;
  w.pipe_ = fds[1];
  w.feed_ = std::make_unique<PipeFeed>(w.pipe_, videoFeedFrames(pipeFrameBytes(f.layout, width, height)), f.layout);
  return w;
}

Result<void> VideoWriter::write(const image::Rgba8View& frame) {
  if (pipe_ < 0) return makeError(fmt::format("cannot write '{}': the video is closed", path_));
  if (frame.width != width_ || frame.height != height_ || frame.rowBytes < size_t{width_} * 4) {
    return makeError(failure(fmt::format("a frame of {}x{} in a {}x{} video", frame.width, frame.height, width_, height_)));
  }
  if (Result<void> fed = feed_->push(frame); !fed) return makeError(failure("the encoder stopped"));
  ++frames_;
  return {};
}

Result<void> VideoWriter::finish() {
  if (pipe_ < 0 || child_ < 0) return makeError(fmt::format("cannot write '{}': the video is closed", path_));
  if (Result<void> sent = feed_->drain(); !sent) return makeError(failure("the encoder stopped"));
  feed_.reset();
  ::close(std::exchange(pipe_, -1));
  const int status = waitFor(std::exchange(child_, -1));
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
    return makeError(failure(exitDescription(status)));
  }
  if (Result<void> published = publishTemporary(std::exchange(temporary_, {}), path_); !published) {
    abandon();
    return published;
  }
  std::error_code ec;
  std::filesystem::remove(std::exchange(errorLog_, {}), ec);
  return {};
}

VideoStartup::VideoStartup(std::string path, VideoFormat format, uint32_t width, uint32_t height, double fps,
                           StageTimes* times)
    : path_(std::move(path)), format_(format), width_(width), height_(height), fps_(fps), times_(times) {
  std::filesystem::path folder = std::filesystem::path(path_).parent_path();
  if (folder.empty()) folder = ".";
  std::error_code ec;
  if (!std::filesystem::is_directory(folder, ec)) return;
  opening_ = std::async(std::launch::async, [this] {
    const StageTimer timer(times_, "video encoder start (ffmpeg)");
    return VideoWriter::open(path_, format_, width_, height_, fps_);
  });
}

VideoStartup::~VideoStartup() {
  if (opening_.valid()) opening_.wait();
}

Result<VideoWriter> VideoStartup::take() {
  if (opening_.valid()) return opening_.get();
  const StageTimer timer(times_, "video encoder start (ffmpeg)");
  return VideoWriter::open(path_, format_, width_, height_, fps_);
}

}  // namespace skinview::app
