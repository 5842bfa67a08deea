#pragma once
// OffscreenTarget: a colour + depth framebuffer whose colour the host reads.
// Headless rendering on lavapipe works this way because lavapipe has no
// VK_EXT_headless_surface.
//
// How the host reads the colour (OffscreenReadback):
// - in place, on a CPU device (lavapipe) that renders into a linear image in
//   host memory (gpu::createHostReadImage): the render pass leaves it in
//   GENERAL with its writes made visible to the host. A frame then costs no
//   copy on the device and no readback buffer: a 1280x720 frame is 3.7 MB
//   less memory traffic and 3.7 MB less memory;
// - by a copy of an optimally tiled image into a host buffer, everywhere else
//   (and on request, so that both ways are tested on lavapipe). On a GPU,
//   rendering into linear host memory would be slower than the copy.
// The pixels are the same bytes either way (tests/render/released_textures_test.cpp,
// OffscreenReadback.*).
//
// Colour is VK_FORMAT_R8G8B8A8_UNORM, not SRGB: shader outputs are written as
// they are, in display space, as on D3D9-era hardware (no sRGB write by
// default). The translated vs_1_1 shaders compute colours meant to be shown
// unchanged, and a readback of a UNORM image is exactly the PNG's bytes.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <vector>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/gpu/render_pass.hpp"
#include "engine/image/image.hpp"
#include "engine/util/result.hpp"

namespace skinview::gpu {

inline constexpr VkFormat kOffscreenColorFormat = VK_FORMAT_R8G8B8A8_UNORM;
// The documented largest target side, in pixels (also capped by the device's
// maxFramebufferWidth/Height and maxImageDimension2D).
inline constexpr uint32_t kMaxOffscreenDimension = 8192;

// Checks 1 <= width, height <= the documented and device maxima; the error
// names the size and the limit.
Result<void> validateOffscreenExtent(VkExtent2D extent, const VkPhysicalDeviceLimits& limits);

enum class OffscreenReadback {
  Automatic,  // in place where the device renders into host memory, else a copy
  Copy,       // always a copy into a readback buffer
};

// With samples > 1 (MSAA), colour and depth are multisampled transient
// images resolved into the single-sample colour image that is read back.
//
// A target has one or more slots: colour images (each with its framebuffer
// and, read through a copy, its readback buffer) that frames are drawn into
// in turn, so that the host reads one frame's pixels while the device draws
// the next (render::OffscreenRenderer). Depth and multisampled colour live
// only within a frame's pass and are shared: frames submitted one after the
// other to the queue use them in turn, ordered by the render pass's
// dependency from VK_SUBPASS_EXTERNAL (createColorDepthRenderPass).
class OffscreenTarget {
 public:
  VkExtent2D extent() const { return extent_; }
  VkRenderPass renderPass() const { return renderPass_; }
  VkSampleCountFlagBits samples() const { return samples_; }
  // What pipelines drawing into this target are built for.
  PassInfo passInfo() const { return {renderPass_, samples_}; }
  uint32_t slots() const { return static_cast<uint32_t>(slots_.size()); }
  VkFramebuffer framebuffer(uint32_t slot = 0) const { return slots_[slot].framebuffer; }

  // Whether the host reads the colour image in place (no readback buffer).
  bool readsInPlace() const { return readsInPlace_; }

  // Records, after the render pass has ended, what makes the colour readable
  // by the host: with a copy, the copy of the colour image (in
  // TRANSFER_SRC_OPTIMAL) into the readback buffer and the barrier that makes
  // it visible to the host; in place, nothing (the pass's own dependency does).
  void recordReadback(VkCommandBuffer cmd, uint32_t slot = 0) const;

  // The pixels of the last completed readback of `slot`, where they are in
  // host memory: valid until the next frame into that slot is submitted.
  // Call after the submission that recorded recordReadback has finished (its
  // fence has signalled).
  image::Rgba8View pixels(uint32_t slot = 0) const;
  // A copy of them.
  image::Rgba8Image readPixels(uint32_t slot = 0) const;
  // The same into `out`, which is resized only when its size differs: a
  // loop that renders many frames reuses one image.
  void readPixelsInto(image::Rgba8Image& out, uint32_t slot = 0) const;

 private:
  friend Result<OffscreenTarget> createOffscreenTarget(const Device& device, VkExtent2D extent,
                                                      VkSampleCountFlagBits samples, OffscreenReadback readback,
                                                      uint32_t slots);
  struct Slot {
    ImageResource color;       // single-sample: what is read back (linear and mapped in place)
    Framebuffer framebuffer;   // destroyed before the images it names
    BufferResource readback;   // the copy's only
  };
  VkExtent2D extent_{};
  bool readsInPlace_ = false;
  VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
  ImageResource multisampleColor_;  // samples_ > 1 only; shared by the slots
  ImageResource depth_;             // shared by the slots
  RenderPass renderPass_;
  std::vector<Slot> slots_;
};

// The most slots a target has: two let the device draw one frame while the
// host reads the one before.
inline constexpr uint32_t kMaxOffscreenSlots = 2;

// `samples` must be one the device supports (gpu::sampleCountFlag checks a
// user's value with a readable message); otherwise an error. `slots`: 1 to
// kMaxOffscreenSlots (more is clamped to it, 0 taken as 1).
Result<OffscreenTarget> createOffscreenTarget(const Device& device, VkExtent2D extent,
                                              VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT,
                                              OffscreenReadback readback = OffscreenReadback::Automatic,
                                              uint32_t slots = 1);

}  // namespace skinview::gpu
