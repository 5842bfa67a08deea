#pragma once
// Writes the PNG files of a sequence on worker threads while the caller makes
// the next picture (a PictureQueue whose workers each have their own
// PngEncoder): bounded memory, buffers handed back, the first failure
// reported. A file is what writePng would write, byte for byte: the same
// encoder on another thread.
#include <filesystem>
#include <vector>

#include "engine/image/image.hpp"
#include "engine/image/picture_queue.hpp"
#include "engine/image/png_encode.hpp"
#include "engine/util/result.hpp"
#include "engine/util/stage_times.hpp"

namespace skinview::image {

class PngWriteQueue {
 public:
  // `workers` threads (at least 1); `capacity` pictures in flight (at least
  // `workers`). Every file gets `text` (png_io.hpp's rules). `times`, when
  // given, gets the stage "PNG encode and write" of the first picture.
  PngWriteQueue(unsigned workers, size_t capacity, TextChunks text, StageTimes* times = nullptr);

  // Hands `picture` over to be written to `path` (atomically, missing
  // folders made, as writePng); PictureQueue::submit otherwise. A failure
  // reads "cannot write 'PATH': reason".
  Result<Rgba8Image> submit(Rgba8Image picture, const std::filesystem::path& path) {
    return queue_.submit(std::move(picture), path.string());
  }
  // The first written() submissions are all on disk.
  size_t written() const { return queue_.consumed(); }
  // Waits for every picture handed over; the first error, if any.
  Result<void> finish() { return queue_.finish(); }

 private:
  const TextChunks text_;
  StageTimes* const times_;
  std::vector<PngEncoder> encoders_;  // one per worker
  PictureQueue queue_;                // last: its workers use the members above
};

}  // namespace skinview::image
