#pragma once
// Shader modules, graphics pipelines, and the one place where clip space meets
// the framebuffer.
#include <vulkan/vulkan.h>

#include <span>
#include <vector>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"

namespace skinview::gpu {

ShaderModule createShaderModule(const Device& device, std::span<const uint32_t> spirv);

struct GraphicsPipelineDesc {
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VkRenderPass renderPass = VK_NULL_HANDLE;
  std::span<const uint32_t> vertexSpirv;
  std::span<const uint32_t> fragmentSpirv;
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkPrimitiveTopology topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPolygonMode polygonMode = VK_POLYGON_MODE_FILL;
  VkCullModeFlags cullMode = VK_CULL_MODE_BACK_BIT;
  // Counter-clockwise in y-up clip space; with the flipped viewport below this
  // is also VK_FRONT_FACE_COUNTER_CLOCKWISE in Vulkan's terms.
  VkFrontFace frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  bool depthTest = true;
  bool depthWrite = true;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineCache cache = VK_NULL_HANDLE;
};

// Viewport and scissor are dynamic state (set with setViewportYUp).
Pipeline createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc);

// Sets a viewport of negative height (core since Vulkan 1.1) and a full
// scissor. This is the single y flip of the project: shaders, ours and those
// translated from D3D, produce clip space with y up, as D3D and OpenGL do;
// Vulkan's framebuffer y points down. Depth needs no remap: D3D and Vulkan both
// use z in [0, w].
void setViewportYUp(VkCommandBuffer cmd, VkExtent2D extent);

}  // namespace skinview::gpu
