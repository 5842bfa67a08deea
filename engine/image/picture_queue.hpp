#pragma once
// Pictures handed from the thread that renders them to worker threads that
// consume them (encode and write a PNG, feed an encoder's pipe) while the next
// one renders. At most `capacity` pictures wait or are being consumed, so a
// sequence's memory stays bounded however long it is, and the buffers of
// consumed pictures come back to the renderer for its next frames. The first
// failure stops the queue. With one worker, pictures are consumed in the
// order they were submitted.
//
// A picture is an Rgba8Image (PictureQueue) or the bytes of a video frame as
// they go on an encoder's pipe (FrameBytesQueue: 4:2:0 or RGBA, app/pipe_feed):
// the two instantiations are made in picture_queue.cpp.
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "engine/image/image.hpp"
#include "engine/util/result.hpp"

namespace skinview::image {

template <class Picture>
class BasicPictureQueue {
 public:
  // What a consumer gets: the picture, the order it was submitted in (from
  // 0), its `tag` as submitted (where it goes: a PNG's path), and which
  // worker runs it (0 .. workers - 1: for per-thread state).
  struct Item {
    const Picture& picture;
    size_t index;
    const std::string& tag;
    unsigned worker;
  };
  using Consumer = std::function<Result<void>(const Item& item)>;

  // `workers` threads (at least 1); `capacity` pictures in flight (at least
  // `workers`).
  BasicPictureQueue(unsigned workers, size_t capacity, Consumer consume);
  // Waits for the pictures already handed over (call finish() to learn of
  // their failures).
  ~BasicPictureQueue();
  BasicPictureQueue(const BasicPictureQueue&) = delete;
  BasicPictureQueue& operator=(const BasicPictureQueue&) = delete;

  // Hands `picture` over; blocks while `capacity` pictures are in flight.
  // Returns the buffer of an already consumed picture for the caller's next
  // frame (empty when none is free yet). Once a consumer has failed, fails
  // with that first error and queues nothing more.
  Result<Picture> submit(Picture picture, std::string tag = {});

  // How many pictures are consumed, counting from the first submitted with
  // no gap: the first consumed() submissions are all done.
  size_t consumed() const;

  // Waits for every picture handed over; the first failure, if any.
  Result<void> finish();

 private:
  struct Job {
    size_t index = 0;
    Picture picture;
    std::string tag;
  };
  void workerLoop(unsigned worker);

  const size_t capacity_;
  const Consumer consume_;
  mutable std::mutex mutex_;
  std::condition_variable jobReady_;
  std::condition_variable slotFree_;
  std::deque<Job> jobs_;
  std::vector<Picture> spare_;  // buffers of consumed pictures
  std::vector<bool> done_;         // by submission index
  size_t submitted_ = 0;
  size_t inFlight_ = 0;  // queued or being consumed
  size_t consumedPrefix_ = 0;
  std::optional<Error> firstError_;
  bool stopping_ = false;
  std::vector<std::thread> workers_;  // last: started once the rest is set
};

using PictureQueue = BasicPictureQueue<Rgba8Image>;
using FrameBytesQueue = BasicPictureQueue<std::vector<uint8_t>>;
extern template class BasicPictureQueue<Rgba8Image>;
extern template class BasicPictureQueue<std::vector<uint8_t>>;

}  // namespace skinview::image
