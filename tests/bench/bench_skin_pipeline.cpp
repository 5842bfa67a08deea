#include "tests/bench/bench_skin_pipeline.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/pipeline.hpp"
#include "engine/render/mesh_renderer.hpp"
#include "shaders/fixed_function.frag.spv.h"

namespace skinview::bench {
namespace {

// As VsSkinRenderer: one white texel for untextured draws.
constexpr std::array<uint8_t, 4> kWhiteTexel{255, 255, 255, 255};
constexpr gpu::SamplerDesc kWhiteSampler{VK_FILTER_NEAREST, VK_FILTER_NEAREST, std::nullopt,
                                         VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};

}  // namespace

FixedFunctionPipeline FixedFunctionPipeline::create(const gpu::Device& device, const FixedFunctionDesc& desc) {
  if (desc.materials == nullptr) throw std::invalid_argument("FixedFunctionPipeline: no material library");
  const scene::MaterialLibrary& materials = *desc.materials;
  FixedFunctionPipeline r;

  std::vector<gpu::TextureSource> sources;
  sources.reserve(materials.textures.size() + 1);
  for (const scene::Texture& t : materials.textures) {
    sources.push_back({t.name, {t.width, t.height}, t.rgba, t.sampler.mipmapFilter.has_value()});
  }
  sources.push_back({"default white", {1, 1}, kWhiteTexel, false});
  r.textures_ = gpu::uploadTextures(device, sources);
  auto samplerFor = [&](const gpu::SamplerDesc& s) -> VkSampler {
    for (const SamplerEntry& e : r.samplers_) {
      if (e.desc == s) return e.sampler;
    }
    r.samplers_.push_back({s, gpu::createSampler(device, s)});
    return r.samplers_.back().sampler;
  };

  const VkDescriptorSetLayoutBinding constantBinding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1,
                                                     VK_SHADER_STAGE_VERTEX_BIT, nullptr};
  r.constantSetLayout_ = gpu::createDescriptorSetLayout(device, {&constantBinding, 1});
  const VkDescriptorSetLayoutBinding textureBinding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                    VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  r.materialSetLayout_ = gpu::createDescriptorSetLayout(device, {&textureBinding, 1});
  const uint32_t materialSets = static_cast<uint32_t>(materials.materials.size()) + 1;
  const VkDescriptorPoolSize poolSizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1},
                                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, materialSets}};
  r.pool_ = gpu::createDescriptorPool(device, poolSizes, 1 + materialSets);
  r.constantSet_ = gpu::allocateDescriptorSet(device, r.pool_, r.constantSetLayout_);
  gpu::writeBufferDescriptor(device, r.constantSet_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, desc.constants,
                             desc.constantRange);

  const VkDescriptorSet defaultSet = gpu::allocateDescriptorSet(device, r.pool_, r.materialSetLayout_);
  gpu::writeTextureDescriptor(device, defaultSet, 0, r.textures_.back(), samplerFor(kWhiteSampler));
  std::vector<VkDescriptorSet> librarySets;
  for (const scene::Material& m : materials.materials) {
    const VkDescriptorSet set = gpu::allocateDescriptorSet(device, r.pool_, r.materialSetLayout_);
    if (m.baseColorTexture) {
      const uint32_t t = *m.baseColorTexture;
      if (t >= materials.textures.size()) throw std::invalid_argument("material '" + m.name + "' names a missing texture");
      gpu::writeTextureDescriptor(device, set, 0, r.textures_[t],
                                  samplerFor(render::samplerDesc(materials.textures[t].sampler)));
    } else {
      gpu::writeTextureDescriptor(device, set, 0, r.textures_.back(), samplerFor(kWhiteSampler));
    }
    librarySets.push_back(set);
  }
  for (const DrawItem& item : desc.draws) {
    if (item.indexCount == 0) continue;
    Draw d{item.firstIndex, item.indexCount, item.constantOffset, defaultSet, {}};
    d.material.baseColorFactor = desc.defaultAlbedo;
    d.material.flags = 0u;
    if (item.material) {
      if (*item.material >= materials.materials.size()) throw std::invalid_argument("a draw names a missing material");
      const scene::Material& m = materials.materials[*item.material];
      d.materialSet = librarySets[*item.material];
      d.material.baseColorFactor = m.baseColorFactor;
      d.material.flags = m.baseColorTexture ? shared::MATERIAL_BASE_COLOR_TEXTURE : 0u;
    }
    r.draws_.push_back(d);
  }

  const VkDescriptorSetLayout setLayouts[] = {r.constantSetLayout_, r.materialSetLayout_};
  const VkPushConstantRange pushRange{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(shared::MaterialConstants)};
  VkPipelineLayoutCreateInfo layoutInfo{};
  layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  layoutInfo.setLayoutCount = 2;
  layoutInfo.pSetLayouts = setLayouts;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &pushRange;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
  r.layout_ = gpu::PipelineLayout(device, layout);

  gpu::GraphicsPipelineDesc pipeline;  // VsSkinRenderer's state: the defaults
  pipeline.layout = r.layout_;
  pipeline.renderPass = desc.renderPass;
  pipeline.vertexSpirv = desc.vertexSpirv;
  pipeline.fragmentSpirv = fixed_function_frag_spv;
  pipeline.bindings = desc.bindings;
  pipeline.attributes = desc.attributes;
  r.pipeline_ = gpu::createGraphicsPipeline(device, pipeline);
  return r;
}

void FixedFunctionPipeline::record(VkCommandBuffer cmd, VkExtent2D extent) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  gpu::setViewportYUp(cmd, extent);
  for (const Draw& draw : draws_) {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &constantSet_, 1, &draw.constantOffset);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 1, 1, &draw.materialSet, 0, nullptr);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(draw.material), &draw.material);
    vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, 0, 0);
  }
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
