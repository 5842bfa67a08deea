#pragma once
// OffscreenTarget: a colour + depth framebuffer in device memory and a host
// buffer to read the colour back into. Headless rendering on lavapipe works
// this way because lavapipe has no VK_EXT_headless_surface.
//
// Colour is VK_FORMAT_R8G8B8A8_UNORM, not SRGB: shader outputs are written as
// they are, in display space, as on D3D9-era hardware (no sRGB write by
// default). The translated vs_1_1 shaders compute colours meant to be shown
// unchanged, and a readback of a UNORM image is exactly the PNG's bytes.
#include <vulkan/vulkan.h>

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

// With samples > 1 (MSAA), colour and depth are multisampled transient
// images resolved into the single-sample colour image that is read back.
class OffscreenTarget {
 public:
  VkExtent2D extent() const { return extent_; }
  VkRenderPass renderPass() const { return renderPass_; }
  VkSampleCountFlagBits samples() const { return samples_; }
  // What pipelines drawing into this target are built for.
  PassInfo passInfo() const { return {renderPass_, samples_}; }
  VkFramebuffer framebuffer() const { return framebuffer_; }

  // Records, after the render pass has ended (colour in TRANSFER_SRC_OPTIMAL),
  // the copy of the colour image into the readback buffer and the barrier that
  // makes it visible to the host.
  void recordReadback(VkCommandBuffer cmd) const;

  // The pixels of the last completed readback. Call after the submission that
  // recorded recordReadback has finished (its fence has signalled).
  image::Rgba8Image readPixels() const;
  // The same into `out`, which is resized only when its size differs: a
  // loop that renders many frames reuses one image.
  void readPixelsInto(image::Rgba8Image& out) const;

 private:
  friend Result<OffscreenTarget> createOffscreenTarget(const Device& device, VkExtent2D extent,
                                                      VkSampleCountFlagBits samples);
  VkExtent2D extent_{};
  VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
  ImageResource color_;           // single-sample: what is read back
  ImageResource multisampleColor_;  // samples_ > 1 only
  ImageResource depth_;
  RenderPass renderPass_;
  Framebuffer framebuffer_;
  BufferResource readback_;
};

// `samples` must be one the device supports (gpu::sampleCountFlag checks a
// user's value with a readable message); otherwise an error.
Result<OffscreenTarget> createOffscreenTarget(const Device& device, VkExtent2D extent,
                                              VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT);

}  // namespace skinview::gpu
