#include "tests/bench/bench_skin_pipeline.hpp"

#include <stdexcept>
#include <string>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/pipeline.hpp"
#include "engine/render/material_bindings.hpp"
#include "shaders/fixed_function.frag.spv.h"

namespace skinview::bench {

FixedFunctionPipeline FixedFunctionPipeline::create(const gpu::Device& device, const FixedFunctionDesc& desc) {
  if (desc.materials == nullptr) throw std::invalid_argument("FixedFunctionPipeline: no material library");
  const scene::MaterialLibrary& materials = *desc.materials;
  FixedFunctionPipeline r;
  // Set 1 and the push constants exactly as VsSkinRenderer makes them.
  shared::MaterialConstants defaultLook{};
  defaultLook.baseColorFactor = desc.defaultAlbedo;
  defaultLook.flags = 0u;
  r.materials_ = render::MaterialBindings::create(device, materials, defaultLook);

  const VkDescriptorSetLayoutBinding constantBinding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1,
                                                     VK_SHADER_STAGE_VERTEX_BIT, nullptr};
  r.constantSetLayout_ = gpu::createDescriptorSetLayout(device, {&constantBinding, 1});
  const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1};
  r.pool_ = gpu::createDescriptorPool(device, {&poolSize, 1}, 1);
  r.constantSet_ = gpu::allocateDescriptorSet(device, r.pool_, r.constantSetLayout_);
  gpu::writeBufferDescriptor(device, r.constantSet_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, desc.constants,
                             desc.constantRange);
  std::vector<uint32_t> flags;
  for (const DrawItem& item : desc.draws) {
    if (item.indexCount == 0) continue;
    if (item.material && *item.material >= materials.materials.size()) {
      throw std::invalid_argument("a draw names a missing material");
    }
    r.draws_.push_back({item.firstIndex, item.indexCount, item.constantOffset, r.materials_.descriptorSet(item.material),
                        r.materials_.constants(item.material)});
    flags.push_back(r.draws_.back().material.flags);
  }
  r.layout_ = r.materials_.createPipelineLayout(device, r.constantSetLayout_);

  gpu::GraphicsPipelineDesc pipeline;  // VsSkinRenderer's state: the defaults
  pipeline.layout = r.layout_;
  pipeline.renderPass = desc.renderPass;
  pipeline.vertexSpirv = desc.vertexSpirv;
  pipeline.fragmentSpirv = fixed_function_frag_spv;
  pipeline.bindings = desc.bindings;
  pipeline.attributes = desc.attributes;
  std::vector<glm::vec3> centers(flags.size(), glm::vec3(0.0f));  // BLEND draws keep their order
  r.pipelines_ = render::MaterialPipelines::create(device, pipeline, std::move(flags), std::move(centers));
  return r;
}

void FixedFunctionPipeline::record(VkCommandBuffer cmd, VkExtent2D extent) const {
  gpu::setViewportYUp(cmd, extent);
  pipelines_.record(cmd, [&](uint32_t i) {
    const Draw& draw = draws_[i];
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &constantSet_, 1, &draw.constantOffset);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 1, 1, &draw.materialSet, 0, nullptr);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(draw.material), &draw.material);
    vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, 0, 0);
  });
}

Result<BenchFrame> BenchFrame::create(const gpu::Device& device, VkExtent2D size) {
  Result<gpu::OffscreenTarget> target = gpu::createOffscreenTarget(device, size);
  if (!target) return makeError(target.error());
  BenchFrame f;
  f.device_ = &device;
  f.target_ = std::move(target).value();
  f.pool_ = gpu::createCommandPool(device, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);
  f.cmd_ = gpu::allocateCommandBuffer(device, f.pool_);
  f.fence_ = gpu::createFence(device);
  return f;
}

image::Rgba8Image BenchFrame::render(const DrawRecorder& record, const glm::vec4& clearColor, bool readback) {
  VkCommandBufferBeginInfo begin{};
  begin.sType = VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO;
  begin.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  VK_CHECK(vkBeginCommandBuffer(cmd_, &begin));
  VkClearValue clears[2]{};
  clears[0].color = {{clearColor.r, clearColor.g, clearColor.b, clearColor.a}};
  clears[1].depthStencil = {1.0f, 0};
  VkRenderPassBeginInfo pass{};
  pass.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  pass.renderPass = target_.renderPass();
  pass.framebuffer = target_.framebuffer();
  pass.renderArea = {{0, 0}, target_.extent()};
  pass.clearValueCount = 2;
  pass.pClearValues = clears;
  vkCmdBeginRenderPass(cmd_, &pass, VK_SUBPASS_CONTENTS_INLINE);
  record(cmd_, target_.extent());
  vkCmdEndRenderPass(cmd_);
  if (readback) target_.recordReadback(cmd_);
  VK_CHECK(vkEndCommandBuffer(cmd_));
  gpu::submitAndWait(*device_, cmd_, fence_);
  return readback ? target_.readPixels() : image::Rgba8Image{};
}

}  // namespace skinview::bench
