#include "app/viewer/window_recording.hpp"

#include <cmath>

#include <fmt/core.h>

namespace skinview::viewer {

Result<std::filesystem::path> WindowRecording::start(VkExtent2D extent) {
  if (writer_) return path_;
  if (app::needsEvenSize(format_) && (extent.width % 2 != 0 || extent.height % 2 != 0)) {
    return makeError(fmt::format("the window is {}x{}: {} needs an even width and height; resize it, or record with "
                                 "--record-format gif or webp",
                                 extent.width, extent.height, app::videoFormatDescription(format_)));
  }
  const std::filesystem::path path =
      folder_ / fmt::format("skinview-rec-{:03}{}", ++counter_, app::videoFileExtension(format_));
  Result<app::VideoWriter> writer = app::VideoWriter::open(path.string(), format_, extent.width, extent.height, fps_);
  if (!writer) return writer.failure();
  writer_ = std::move(writer).value();
  path_ = path;
  clock_ = 0.0;
  due_ = 0;
  extent_ = extent;
  return path_;
}

Result<std::string> WindowRecording::stop(const std::string& why) {
  if (!writer_) return std::string();
  const uint32_t frames = writer_->framesWritten();
  Result<void> done = writer_->finish();
  writer_.reset();
  if (!done) return done.failure();
  return fmt::format("recorded {} frames ({:.2f} s) to {}{}", frames, frames / fps_, path_.string(),
                     why.empty() ? "" : " (" + why + ")");
}

Result<std::optional<std::string>> WindowRecording::frame(VkExtent2D extent, double seconds,
                                                          const std::function<image::Rgba8Image()>& picture) {
  if (!writer_) return std::optional<std::string>();
  if (extent.width != extent_.width || extent.height != extent_.height) {
    Result<std::string> line = stop("the window changed size");
    if (!line) return line.failure();
    return std::optional<std::string>(*line);
  }
  // The frames due by the time this frame was drawn: frame k at k / fps.
  const uint64_t due = static_cast<uint64_t>(std::floor(clock_ * fps_)) + 1;
  clock_ += seconds;
  if (due <= due_) return std::optional<std::string>();
  const image::Rgba8Image frame = picture();
  for (; due_ < due; ++due_) {
    if (Result<void> written = writer_->write(image::viewOf(frame)); !written) {
      writer_.reset();
      return written.failure();
    }
  }
  return std::optional<std::string>();
}

}  // namespace skinview::viewer
