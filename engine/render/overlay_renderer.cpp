#include "engine/render/overlay_renderer.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string>

#include "engine/gpu/check.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/pipeline.hpp"
#include "shaders/overlay.frag.spv.h"
#include "shaders/overlay.vert.spv.h"

namespace skinview::render {

OverlayRenderer OverlayRenderer::create(const gpu::Device& device, const gpu::PassInfo& pass, uint32_t maxVertices,
                                        uint32_t framesInFlight) {
  OverlayRenderer r;
  r.frames_ = FrameCopies::make(framesInFlight, "OverlayRenderer");
  r.capacity_ = std::max(maxVertices, 2u);
  r.vertices_ = gpu::createBuffer(device, VkDeviceSize{r.capacity_} * r.frames_.count * sizeof(view::OverlayVertex),
                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);

  const VkPushConstantRange push{VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4)};
  VkPipelineLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  info.pushConstantRangeCount = 1;
  info.pPushConstantRanges = &push;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
  r.layout_ = gpu::PipelineLayout(device, layout);

  gpu::GraphicsPipelineDesc desc;
  desc.layout = r.layout_;
  desc.renderPass = pass.renderPass;
  desc.samples = pass.samples;
  desc.vertexSpirv = overlay_vert_spv;
  desc.fragmentSpirv = overlay_frag_spv;
  desc.bindings = {{0, sizeof(view::OverlayVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.attributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(view::OverlayVertex, position)},
      {1, 0, VK_FORMAT_R8G8B8A8_UNORM, offsetof(view::OverlayVertex, rgba)},
  };
  desc.topology = VK_PRIMITIVE_TOPOLOGY_LINE_LIST;
  desc.cullMode = VK_CULL_MODE_NONE;
  // Hidden behind surfaces, never hiding each other: no depth writes.
  desc.depthTest = true;
  desc.depthWrite = false;
  desc.depthCompare = VK_COMPARE_OP_LESS_OR_EQUAL;
  r.depthTestedPipeline_ = gpu::createGraphicsPipeline(device, desc);
  desc.depthTest = false;
  r.onTopPipeline_ = gpu::createGraphicsPipeline(device, desc);
  return r;
}

void OverlayRenderer::setLines(std::span<const view::OverlayVertex> depthTested, std::span<const view::OverlayVertex> onTop) {
  if (depthTested.size() % 2 != 0 || onTop.size() % 2 != 0) {
    throw std::invalid_argument("OverlayRenderer::setLines: a line list needs an even number of vertices");
  }
  if (depthTested.size() + onTop.size() > capacity_) {
    throw std::invalid_argument("OverlayRenderer::setLines: " + std::to_string(depthTested.size() + onTop.size()) +
                                " vertices for room for " + std::to_string(capacity_));
  }
  auto* out = static_cast<view::OverlayVertex*>(vertices_.mapped) + size_t{frames_.current} * capacity_;
  std::copy(depthTested.begin(), depthTested.end(), out);
  std::copy(onTop.begin(), onTop.end(), out + depthTested.size());
  depthTestedCount_ = static_cast<uint32_t>(depthTested.size());
  onTopCount_ = static_cast<uint32_t>(onTop.size());
}

void OverlayRenderer::recordRange(VkCommandBuffer cmd, VkExtent2D extent, VkPipeline pipeline, uint32_t first,
                                  uint32_t count) const {
  if (count == 0) return;
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  gpu::setViewportYUp(cmd, extent);
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_VERTEX_BIT, 0, sizeof(glm::mat4), &viewProjection_);
  const VkBuffer buffer = vertices_.buffer;
  const VkDeviceSize offset = VkDeviceSize{frames_.current} * capacity_ * sizeof(view::OverlayVertex);
  vkCmdBindVertexBuffers(cmd, 0, 1, &buffer, &offset);
  vkCmdDraw(cmd, count, 1, first, 0);
}

void OverlayRenderer::recordDepthTested(VkCommandBuffer cmd, VkExtent2D extent) const {
  recordRange(cmd, extent, depthTestedPipeline_, 0, depthTestedCount_);
}

void OverlayRenderer::recordOnTop(VkCommandBuffer cmd, VkExtent2D extent) const {
  recordRange(cmd, extent, onTopPipeline_, depthTestedCount_, onTopCount_);
}

}  // namespace skinview::render
