#include "engine/gpu/render_pass.hpp"

#include "engine/gpu/check.hpp"
#include "engine/gpu/loader.hpp"

#include <string>

namespace skinview::gpu {

RenderPass createColorDepthRenderPass(const Device& device, const RenderPassDesc& desc) {
  const bool multisampled = desc.samples != VK_SAMPLE_COUNT_1_BIT;
  VkAttachmentDescription attachments[3]{};
  attachments[0].format = desc.colorFormat;
  attachments[0].samples = desc.samples;
  attachments[0].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  // Multisampled colour lives only until the resolve at the end of the subpass.
  attachments[0].storeOp = multisampled ? VK_ATTACHMENT_STORE_OP_DONT_CARE : VK_ATTACHMENT_STORE_OP_STORE;
  attachments[0].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[0].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[0].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  attachments[0].finalLayout = multisampled ? VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL : desc.colorFinalLayout;
  attachments[1].format = desc.depthFormat;
  attachments[1].samples = desc.samples;
  attachments[1].loadOp = VK_ATTACHMENT_LOAD_OP_CLEAR;
  attachments[1].storeOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[1].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[1].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[1].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  attachments[1].finalLayout = VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL;
  attachments[2].format = desc.colorFormat;
  attachments[2].samples = VK_SAMPLE_COUNT_1_BIT;
  attachments[2].loadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;  // every pixel is written by the resolve
  attachments[2].storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  attachments[2].stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  attachments[2].stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  attachments[2].initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  attachments[2].finalLayout = desc.colorFinalLayout;

  VkAttachmentReference colorRef{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkAttachmentReference depthRef{1, VK_IMAGE_LAYOUT_DEPTH_STENCIL_ATTACHMENT_OPTIMAL};
  VkAttachmentReference resolveRef{2, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &colorRef;
  subpass.pResolveAttachments = multisampled ? &resolveRef : nullptr;
  subpass.pDepthStencilAttachment = &depthRef;

  VkSubpassDependency dependencies[2]{};
  // Earlier use of the attachments (a previous frame's readback or
  // presentation, a previous depth test) completes before this pass writes them.
  dependencies[0].srcSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[0].dstSubpass = 0;
  dependencies[0].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                 VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT |
                                 VK_PIPELINE_STAGE_TRANSFER_BIT;
  dependencies[0].dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                 VK_PIPELINE_STAGE_EARLY_FRAGMENT_TESTS_BIT | VK_PIPELINE_STAGE_LATE_FRAGMENT_TESTS_BIT;
  dependencies[0].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT |
                                  VK_ACCESS_TRANSFER_READ_BIT;
  dependencies[0].dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT | VK_ACCESS_COLOR_ATTACHMENT_READ_BIT |
                                  VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_READ_BIT |
                                  VK_ACCESS_DEPTH_STENCIL_ATTACHMENT_WRITE_BIT;
  // The colour writes are visible to whatever consumes the final layout.
  dependencies[1].srcSubpass = 0;
  dependencies[1].dstSubpass = VK_SUBPASS_EXTERNAL;
  dependencies[1].srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependencies[1].srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  if (desc.colorFinalLayout == VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL) {
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_TRANSFER_BIT;
    dependencies[1].dstAccessMask = VK_ACCESS_TRANSFER_READ_BIT;
  } else if (desc.colorFinalLayout == VK_IMAGE_LAYOUT_GENERAL) {
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_HOST_BIT;
    dependencies[1].dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  } else {
    dependencies[1].dstStageMask = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT;
    dependencies[1].dstAccessMask = 0;
  }

  VkRenderPassCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  info.attachmentCount = multisampled ? 3 : 2;
  info.pAttachments = attachments;
  info.subpassCount = 1;
  info.pSubpasses = &subpass;
  info.dependencyCount = 2;
  info.pDependencies = dependencies;
  VkRenderPass pass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(device, &info, nullptr, &pass));
  return RenderPass(device, pass);
}

Framebuffer createColorDepthFramebuffer(const Device& device, VkRenderPass pass, VkExtent2D extent, VkImageView color,
                                        VkImageView depth, VkImageView multisampleColor) {
  const bool multisampled = multisampleColor != VK_NULL_HANDLE;
  // Attachment order of createColorDepthRenderPass: colour, depth, resolve.
  const VkImageView views[3] = {multisampled ? multisampleColor : color, depth, color};
  VkFramebufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  info.renderPass = pass;
  info.attachmentCount = multisampled ? 3 : 2;
  info.pAttachments = views;
  info.width = extent.width;
  info.height = extent.height;
  info.layers = 1;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFramebuffer(device, &info, nullptr, &framebuffer));
  return Framebuffer(device, framebuffer);
}

VkFormat chooseDepthFormat(const Device& device) {
  VkFormatProperties props{};
  vkGetPhysicalDeviceFormatProperties(device.physical(), VK_FORMAT_D32_SFLOAT, &props);
  if (props.optimalTilingFeatures & VK_FORMAT_FEATURE_DEPTH_STENCIL_ATTACHMENT_BIT) return VK_FORMAT_D32_SFLOAT;
  return VK_FORMAT_D16_UNORM;
}

std::vector<uint32_t> supportedSampleCounts(const Device& device) {
  const VkSampleCountFlags flags =
      device.limits().framebufferColorSampleCounts & device.limits().framebufferDepthSampleCounts;
  std::vector<uint32_t> counts;
  for (uint32_t count = 1; count <= 64; count *= 2) {
    if (flags & count) counts.push_back(count);  // VkSampleCountFlagBits value n is n samples
  }
  return counts;
}

Result<VkSampleCountFlagBits> sampleCountFlag(const Device& device, uint32_t count) {
  const std::vector<uint32_t> counts = supportedSampleCounts(device);
  for (uint32_t supported : counts) {
    if (supported == count) return static_cast<VkSampleCountFlagBits>(count);
  }
  std::string list;
  for (uint32_t supported : counts) list += (list.empty() ? "" : ", ") + std::to_string(supported);
  return makeError(std::to_string(count) + " samples per pixel are not supported by " + device.info().name +
                   "; it supports " + list);
}

}  // namespace skinview::gpu
