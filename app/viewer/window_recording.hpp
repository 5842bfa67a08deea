#pragma once
// WindowRecording: the viewer's F9 recording, a video of what the window
// shows (docs/viewer.md, "Recording"). Frame k of the video is the window's
// picture at k / fps seconds after the start, on the clock the viewer gives
// it (the wall, or a script's simulated one), so the video plays at the
// speed it was watched whatever the window's frame rate. No Vulkan here: the
// viewer hands it the frames it read back.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "app/video_output.hpp"
#include "engine/image/image.hpp"
#include "engine/util/result.hpp"

namespace skinview::viewer {

class WindowRecording {
 public:
  WindowRecording(std::filesystem::path folder, app::VideoFormat format, double fps)
      : folder_(std::move(folder)), format_(format), fps_(fps) {}

  bool running() const { return writer_.has_value(); }

  // Starts skinview-rec-NNN.EXT in the folder for frames of `extent`. The
  // error says why not (an odd size for H.264/VP9, no ffmpeg, ...).
  Result<std::filesystem::path> start(VkExtent2D extent);

  // Finishes the file; returns the line that says what was written (`why`,
  // when given, is added: "the window changed size").
  Result<std::string> stop(const std::string& why = {});

  // After a drawn frame of `extent`, `seconds` after the previous one: calls
  // `picture` (the frame, read back) when a video frame is due and writes it
  // as many times as frames are due. A size change stops the recording and
  // returns its line; a write error is an error.
  Result<std::optional<std::string>> frame(VkExtent2D extent, double seconds,
                                           const std::function<image::Rgba8Image()>& picture);

 private:
  std::filesystem::path folder_;
  app::VideoFormat format_;
  double fps_;
  std::optional<app::VideoWriter> writer_;
  std::filesystem::path path_;
  int counter_ = 0;
  double clock_ = 0.0;  // seconds since the start
  uint64_t due_ = 0;    // frames the clock has reached so far
  VkExtent2D extent_{};
};

}  // namespace skinview::viewer
