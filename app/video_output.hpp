#pragma once
// Videos and animated images of a rendered sequence, through the `ffmpeg`
// program (Debian's ffmpeg) fed raw frames on a pipe (app/pipe_feed.hpp).
// Why a pipe and not the libraries: docs/render-command.md, "Videos and
// animated images".
//
// The container comes from the file name: .mp4 and .mkv H.264 (libx264),
// .webm VP9 (libvpx-vp9), both fed 4:2:0 YUV converted here (image/yuv420.hpp)
// and tagged BT.709, TV range, sRGB transfer; .gif with a palette generated
// from every frame (palettegen, paletteuse) and looping, .webp animated and
// looping (libwebp_anim). Exactly the frames written, at `fps`, no frame
// dropped or repeated (-fps_mode passthrough). The file is written to a
// temporary beside the target and renamed into place at finish(), with the
// permissions of every output file (engine/util/atomic_file.hpp): nothing
// half-written is left on failure.
#include <sys/types.h>

#include <cstddef>
#include <cstdint>
#include <future>
#include <memory>
#include <optional>
#include <string>
#include <string_view>

#include "app/pipe_feed.hpp"
#include "engine/image/image.hpp"
#include "engine/util/result.hpp"
#include "engine/util/stage_times.hpp"

namespace skinview::app {

enum class VideoFormat { Mp4, Mkv, Webm, Gif, Webp };

// The format `path` names by its extension (case-insensitive), or nullopt.
std::optional<VideoFormat> videoFormatFor(std::string_view path);

// "H.264 in MP4", ...: for messages and the summary.
const char* videoFormatDescription(VideoFormat format);

// The file extension of `format`, with its dot: ".mp4".
const char* videoFileExtension(VideoFormat format);

// The format named "mp4", "gif", ... (no dot), or nullopt.
std::optional<VideoFormat> videoFormatNamed(std::string_view name);

// The extensions --out takes for a video, for messages: ".mp4, .mkv, .webm, .gif, .webp".
const char* videoExtensions();

// Whether `format` needs even frame sizes (yuv420p: the H.264 and VP9 ones).
bool needsEvenSize(VideoFormat format);

// How many frames of `frameBytes` each (as they go on the pipe:
// pipeFrameBytes) may wait for the encoder: as many as fit in 32 MiB, from 2
// to 64 (1280x720: 24 in 4:2:0, 9 in RGBA; 3840x2160 RGBA: 2). x264 takes in
// its first frames slowly while it fills its lookahead and makes its frame
// buffers; a longer queue lets the frames after them render meanwhile instead
// of waiting.
size_t videoFeedFrames(size_t frameBytes);

class VideoWriter {
 public:
  VideoWriter() = default;
  VideoWriter(VideoWriter&& other) noexcept;
  VideoWriter& operator=(VideoWriter&& other) noexcept;
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  // Unfinished: stops ffmpeg and removes the temporary.
  ~VideoWriter();

  // Checks that ffmpeg is on the PATH (the error says what to install), then
  // starts it writing `path`. An ffmpeg without the format's encoder stops at
  // once: stillRunning(), write() or finish() then fails naming the encoder.
  static Result<VideoWriter> open(const std::string& path, VideoFormat format, uint32_t width, uint32_t height,
                                  double fps);

  // Whether ffmpeg still runs (without waiting): what open() started may have
  // stopped already (no such encoder), which is then the error, before any
  // frame is rendered for it.
  Result<void> stillRunning();

  // Hands one frame (width x height RGBA) to the encoder: put in the pipe's
  // layout here (the caller may overwrite the pixels once this returns),
  // written to ffmpeg while the caller goes on (app/pipe_feed.hpp).
  Result<void> write(const image::Rgba8View& frame);

  // Ends the stream, waits for ffmpeg and renames the file into place. An
  // encoder failure is an error with the end of ffmpeg's messages.
  Result<void> finish();

  uint32_t framesWritten() const { return frames_; }

 private:
  void abandon();
  std::string failure(const std::string& what);

  std::string path_, ffmpeg_, temporary_, errorLog_;
  VideoFormat format_ = VideoFormat::Mp4;
  uint32_t width_ = 0, height_ = 0, frames_ = 0;
  int pipe_ = -1;
  pid_t child_ = -1;
  std::unique_ptr<PipeFeed> feed_;  // writes pipe_ from its own thread
};

// VideoWriter::open on a thread of its own, started with the command:
// ffmpeg's start-up (a process loading some 200 libraries, about 80 ms of a
// core) then overlaps the model load and Vulkan's start-up, not the first
// frames. It starts at once only when the target's folder exists (the
// temporary is made beside the target, and a command makes missing folders
// only after its checks); otherwise take() opens the writer.
// Destroyed untaken (the command failed first), it waits for the opening and
// abandons the writer: ffmpeg stopped, the temporary removed.
class VideoStartup {
 public:
  // `times`, when given, gets the stage "video encoder start (ffmpeg)".
  VideoStartup(std::string path, VideoFormat format, uint32_t width, uint32_t height, double fps,
               StageTimes* times = nullptr);
  ~VideoStartup();
  VideoStartup(const VideoStartup&) = delete;
  VideoStartup& operator=(const VideoStartup&) = delete;

  // The opened writer, or why it could not be opened. Once.
  Result<VideoWriter> take();

 private:
  std::string path_;
  VideoFormat format_;
  uint32_t width_, height_;
  double fps_;
  StageTimes* times_;
  std::future<Result<VideoWriter>> opening_;  // invalid: not started early
};

}  // namespace skinview::app
