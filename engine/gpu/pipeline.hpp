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
  // The fragment stage's specialization constants: value i for constant_id
  // i (32-bit words: uint, int, bool or float as the shader declares them).
  // Empty: the shader's own defaults.
  std::vector<uint32_t> fragmentConstants;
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
  VkCompareOp depthCompare = VK_COMPARE_OP_LESS;
  // Constant and slope-scaled depth bias (both 0: off). Negative values pull
  // fragments toward the camera: a wireframe drawn over its own surface.
  float depthBiasConstant = 0.0f;
  float depthBiasSlope = 0.0f;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
  // Colour = src * srcAlpha + dst * (1 - srcAlpha); alpha = srcAlpha + dst
  // alpha * (1 - srcAlpha), so an opaque target stays opaque.
  bool alphaBlend = false;
  // VK_NULL_HANDLE: the device's own cache (Device::pipelineCache, kept on
  // disk by the app between runs).
  VkPipelineCache cache = VK_NULL_HANDLE;
};

// `surface` turned into the pipeline that draws the same triangles' edges over
// what `surface` drew: polygon mode LINE (device feature fillModeNonSolid),
// depth test LESS_OR_EQUAL without writes, biased toward the camera, alpha
// blended (the lines of a dense mesh would hide its shading).
GraphicsPipelineDesc wireframeOverlay(GraphicsPipelineDesc surface);

// Viewport and scissor are dynamic state (set with setViewportYUp).
Pipeline createGraphicsPipeline(const Device& device, const GraphicsPipelineDesc& desc);

// Sets a viewport of negative height (core since Vulkan 1.1) and a full
// scissor. This is the single y flip of the project: shaders, ours and those
// translated from D3D, produce clip space with y up, as D3D and OpenGL do;
// Vulkan's framebuffer y points down. Depth needs no remap: D3D and Vulkan both
// use z in [0, w].
void setViewportYUp(VkCommandBuffer cmd, VkExtent2D extent);

}  // namespace skinview::gpu
