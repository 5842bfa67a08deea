#pragma once
// The colour + depth render pass shared by the offscreen target and (later)
// the swapchain; pipelines built for one are compatible with any other pass
// made here with the same formats and sample count.
#include <vulkan/vulkan.h>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"

namespace skinview::gpu {

struct RenderPassDesc {
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  // The layout colour is left in: TRANSFER_SRC_OPTIMAL for readback,
  // PRESENT_SRC_KHR for a swapchain. The pass makes the matching dependency.
  VkImageLayout colorFinalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
};

RenderPass createColorDepthRenderPass(const Device& device, const RenderPassDesc& desc);

// D32_SFLOAT when it can be a depth attachment, else D16_UNORM (which the
// specification guarantees).
VkFormat chooseDepthFormat(const Device& device);

}  // namespace skinview::gpu
