#pragma once
// The colour + depth render pass shared by the offscreen target and (later)
// the swapchain; pipelines built for one are compatible with any other pass
// made here with the same formats and sample count.
#include <vulkan/vulkan.h>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/util/result.hpp"

#include <cstdint>
#include <vector>

namespace skinview::gpu {

struct RenderPassDesc {
  VkFormat colorFormat = VK_FORMAT_UNDEFINED;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  // The layout colour is left in: TRANSFER_SRC_OPTIMAL for a copy into a
  // readback buffer, GENERAL for a linear image the host reads in place
  // (gpu::createHostReadImage), PRESENT_SRC_KHR for a swapchain. The pass
  // makes the matching dependency (for GENERAL: to the host's reads).
  VkImageLayout colorFinalLayout = VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL;
  // Above 1: attachments 0 (colour) and 1 (depth) are multisampled and
  // transient (not stored), attachment 2 is the single-sample colour they
  // resolve into at the end of the subpass, left in colorFinalLayout.
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

// What a pipeline must match to draw in a pass: the pass (or a compatible
// one) and its rasterization sample count.
struct PassInfo {
  VkRenderPass renderPass = VK_NULL_HANDLE;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

RenderPass createColorDepthRenderPass(const Device& device, const RenderPassDesc& desc);

// A framebuffer of `pass` (createColorDepthRenderPass) in its attachment
// order: `color` and `depth`, and with `multisampleColor` (MSAA) that
// multisampled colour drawn into and `color` as the resolve target.
Framebuffer createColorDepthFramebuffer(const Device& device, VkRenderPass pass, VkExtent2D extent, VkImageView color,
                                        VkImageView depth, VkImageView multisampleColor = VK_NULL_HANDLE);

// D32_SFLOAT when it can be a depth attachment, else D16_UNORM (which the
// specification guarantees).
VkFormat chooseDepthFormat(const Device& device);

// The sample counts (1, 2, 4, ...) the device supports for a colour and depth
// framebuffer (framebufferColorSampleCounts & framebufferDepthSampleCounts).
std::vector<uint32_t> supportedSampleCounts(const Device& device);

// `count` as a sample count flag when the device supports it for colour and
// depth attachments; otherwise an error naming the supported counts, e.g.
// "4 samples ... (llvmpipe supports 1, 4)".
Result<VkSampleCountFlagBits> sampleCountFlag(const Device& device, uint32_t count);

}  // namespace skinview::gpu
