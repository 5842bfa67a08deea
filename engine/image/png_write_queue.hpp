#pragma once
// Writes the PNG files of a sequence on worker threads while the caller makes
// the next picture: each worker has its own PngEncoder, at most `capacity`
// pictures wait or are being written (the memory of a sequence stays bounded
// however long it is), and the buffers of written pictures come back to the
// caller for the next frames. A file is what writePng would write, byte for
// byte: the same encoder on another thread.
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <filesystem>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "engine/image/image.hpp"
#include "engine/util/result.hpp"
#include "engine/util/stage_times.hpp"

namespace skinview::image {

class PngWriteQueue {
 public:
  // `workers` threads (at least 1); `capacity` pictures in flight (at least
  // `workers`). Every file gets `text` (png_io.hpp's rules). `times`, when
  // given, gets the stage "PNG encode and write" of the first picture.
  PngWriteQueue(unsigned workers, size_t capacity, TextChunks text, StageTimes* times = nullptr);
  // Waits for the pictures already handed over; call finish() to learn of
  // their errors.
  ~PngWriteQueue();
  PngWriteQueue(const PngWriteQueue&) = delete;
  PngWriteQueue& operator=(const PngWriteQueue&) = delete;

  // Hands `picture` over to be written to `path` (atomically, missing
  // folders made, as writePng). Blocks while `capacity` pictures are in
  // flight. Returns a buffer of an already written picture for the caller's
  // next frame (empty when none is free yet). Once a write has failed, fails
  // with that first error and queues nothing more.
  Result<Rgba8Image> submit(Rgba8Image picture, std::filesystem::path path);

  // How many pictures are written, counting from the first submitted with no
  // gap: the first written() submissions are all on disk.
  size_t written() const;

  // Waits for every picture handed over; the first error, if any
  // ("cannot write 'PATH': reason").
  Result<void> finish();

 private:
  struct Job {
    size_t index;
    Rgba8Image picture;
    std::filesystem::path path;
  };
  void workerLoop();

  const size_t capacity_;
  const TextChunks text_;
  StageTimes* const times_;
  mutable std::mutex mutex_;
  std::condition_variable jobReady_;
  std::condition_variable slotFree_;
  std::deque<Job> jobs_;
  std::vector<Rgba8Image> spare_;  // buffers of written pictures
  std::vector<bool> done_;         // by submission index
  size_t submitted_ = 0;
  size_t inFlight_ = 0;  // queued or being written
  size_t writtenPrefix_ = 0;
  std::optional<Error> firstError_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;  // last: started once the rest is set
};

}  // namespace skinview::image
