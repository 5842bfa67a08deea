#pragma once
// FrameCopies: frames in flight for a renderer whose buffers a frame writes
// (skinned vertices, uniforms, constants, overlay lines). With `count`
// copies, up to `count` frames may be on the device at once: each frame
// writes and binds its own copy, `current`, and beginFrame() moves to the
// next one. The caller makes sure that the frame which last used a copy has
// finished before beginFrame() returns to it, `count` frames later (the
// offscreen renderer waits for its oldest frame before submitting into its
// slot). One copy (the default) is one frame in flight: the caller waits for
// each frame before preparing the next.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "engine/gpu/offscreen_target.hpp"

namespace skinview::render {

// Two are enough to keep the device busy while the host prepares the next
// frame: as many as an offscreen target has slots (colour images).
inline constexpr uint32_t kMaxFramesInFlight = gpu::kMaxOffscreenSlots;

struct FrameCopies {
  uint32_t count = 1;
  uint32_t current = 0;

  // Throws std::invalid_argument outside 1..kMaxFramesInFlight; `who` names
  // the renderer in the message.
  static FrameCopies make(uint32_t count, const char* who) {
    if (count < 1 || count > kMaxFramesInFlight) {
      throw std::invalid_argument(std::string(who) + ": " + std::to_string(count) + " frames in flight (1 to " +
                                  std::to_string(kMaxFramesInFlight) + ")");
    }
    return FrameCopies{count, 0};
  }
  void advance() { current = (current + 1) % count; }
};

}  // namespace skinview::render
