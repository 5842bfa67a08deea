#pragma once
// SwapchainTarget: a window surface's swapchain as a colour + depth target
// for the same frame code as the offscreen target (gpu::PassInfo), recreated
// in place when the window changes size. The render pass outlives
// recreation (same formats and sample count), so pipelines built for
// passInfo() stay valid across resizes.
//
// Presentation contract (the call sites state the accepted results):
// acquire() and present() accept VK_SUBOPTIMAL_KHR and VK_ERROR_OUT_OF_DATE_KHR
// and report them as "recreate", everything else that is not VK_SUCCESS throws
// gpu::VulkanError through VK_CHECK.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <vector>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/gpu/render_pass.hpp"
#include "engine/util/result.hpp"

namespace skinview::gpu {

struct SwapchainOptions {
  // FIFO (vsync) when true; otherwise IMMEDIATE, else MAILBOX, else FIFO.
  bool vsync = false;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

// What acquire() gives: the image to draw into, or that the swapchain must be
// recreated first (out of date; nothing was acquired).
struct AcquiredImage {
  std::optional<uint32_t> index;
  bool suboptimal = false;  // acquired, but recreate after presenting
};

class SwapchainTarget {
 public:
  // Fails with a readable reason: the device's queue cannot present to the
  // surface, no usable surface format, a zero-sized surface is not a failure
  // (see recreate). `surface` must outlive the target.
  static Result<SwapchainTarget> create(const Device& device, VkSurfaceKHR surface, VkExtent2D framebufferSize,
                                        const SwapchainOptions& options);

  SwapchainTarget(SwapchainTarget&&) noexcept = default;
  SwapchainTarget& operator=(SwapchainTarget&&) noexcept = default;
  ~SwapchainTarget();

  // Waits for the device to be idle and rebuilds the swapchain, its images,
  // depth and framebuffers for `framebufferSize` (clamped to the surface's
  // limits). A zero extent (a minimised window) leaves the target without
  // images: ready() is false until a later recreate with a real size.
  void recreate(VkExtent2D framebufferSize);
  bool ready() const { return !framebuffers_.empty(); }

  // Acquires the next image, signalling `imageAvailable` when it is ready.
  AcquiredImage acquire(VkSemaphore imageAvailable);
  // Presents image `index` after `renderFinished`. Returns false when the
  // swapchain must be recreated (suboptimal or out of date).
  bool present(uint32_t index, VkSemaphore renderFinished);

  PassInfo passInfo() const { return {renderPass_, samples_}; }
  VkRenderPass renderPass() const { return renderPass_; }
  VkExtent2D extent() const { return extent_; }
  VkFormat format() const { return format_; }
  uint32_t imageCount() const { return static_cast<uint32_t>(images_.size()); }
  VkImage image(uint32_t index) const { return images_[index]; }
  VkFramebuffer framebuffer(uint32_t index) const { return framebuffers_[index]; }
  // One per image: a present waits on the semaphore of its own image, so a
  // semaphore is never reused while a presentation may still hold it.
  VkSemaphore renderFinished(uint32_t index) const { return renderFinished_[index]; }
  // Whether images can be copied out (VK_IMAGE_USAGE_TRANSFER_SRC_BIT): screenshots.
  bool copyable() const { return copyable_; }

 private:
  SwapchainTarget() = default;
  void destroyImages();

  const Device* device_ = nullptr;  // not owned; outlives the target
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;  // not owned
  SwapchainOptions options_;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkColorSpaceKHR colorSpace_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  VkFormat depthFormat_ = VK_FORMAT_UNDEFINED;
  VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
  VkSampleCountFlagBits samples_ = VK_SAMPLE_COUNT_1_BIT;
  bool copyable_ = false;
  RenderPass renderPass_;
  // Recreated with the swapchain:
  Swapchain swapchain_;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;  // owned by swapchain_
  std::vector<ImageView> views_;
  ImageResource depth_;
  ImageResource multisampleColor_;
  std::vector<Framebuffer> framebuffers_;
  std::vector<Semaphore> renderFinished_;
};

// The surface format the target picks from `available`: B8G8R8A8_UNORM or
// R8G8B8A8_UNORM with the sRGB colour space (shader output written as is, as
// the offscreen target does, so a window screenshot equals `render`), else
// the first one offered.
VkSurfaceFormatKHR chooseSurfaceFormat(const std::vector<VkSurfaceFormatKHR>& available);

}  // namespace skinview::gpu
