#include "engine/render/vertex_capture.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/gpu/pipeline.hpp"

namespace skinview::render {
namespace {

Result<void> validateJob(const gpu::Device& device, const VertexCaptureJob& job) {
  if (job.vertexSpirv.empty()) return makeError("vertex capture: no vertex shader");
  if (job.vertexCount == 0) return makeError("vertex capture: no vertices");
  if (job.vec4sPerVertex == 0) return makeError("vertex capture: the capture record is empty");
  for (size_t i = 0; i < job.attributes.size(); ++i) {
    const CaptureAttribute& a = job.attributes[i];
    if (a.data.size() < size_t{a.stride} * job.vertexCount) {
      return makeError("vertex capture: attribute " + std::to_string(i) + " (location " + std::to_string(a.location) +
                       ") holds " + std::to_string(a.data.size()) + " bytes; " + std::to_string(job.vertexCount) +
                       " vertices of stride " + std::to_string(a.stride) + " need more");
    }
  }
  // Enabled, not merely supported: using a feature the device was created
  // without is a validation error.
  if (!device.enabledFeatures().vertexPipelineStoresAndAtomics) {
    return makeError("vertex capture: the device was created without vertexPipelineStoresAndAtomics");
  }
  return {};
}

}  // namespace

Result<std::vector<glm::vec4>> captureVertices(const gpu::Device& device, const VertexCaptureJob& job) {
  if (auto ok = validateJob(device, job); !ok) return ok.failure();

  // Inputs, constants and the capture buffer, all host-visible.
  std::vector<gpu::BufferResource> streams;
  for (const CaptureAttribute& a : job.attributes) {
    const VkDeviceSize bytes = VkDeviceSize{a.stride} * job.vertexCount;
    streams.push_back(gpu::createBuffer(device, bytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible));
    std::memcpy(streams.back().mapped, a.data.data(), bytes);
  }
  const VkDeviceSize constantBytes = std::max<VkDeviceSize>(16, job.constants.size_bytes());
  gpu::BufferResource constants =
      gpu::createBuffer(device, constantBytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  std::memset(constants.mapped, 0, constantBytes);
  if (!job.constants.empty()) std::memcpy(constants.mapped, job.constants.data(), job.constants.size_bytes());
  const VkDeviceSize captureBytes = VkDeviceSize{job.vertexCount} * job.vec4sPerVertex * sizeof(glm::vec4);
  gpu::BufferResource capture =
      gpu::createBuffer(device, captureBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::HostRead);
  std::memset(capture.mapped, 0, captureBytes);

  const VkDescriptorSetLayoutBinding bindings[2] = {
      {job.constantBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
      {job.captureBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}};
  gpu::DescriptorSetLayout setLayout = gpu::createDescriptorSetLayout(device, bindings);
  const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1}, {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
  gpu::DescriptorPool pool = gpu::createDescriptorPool(device, sizes, 1);
  const VkDescriptorSet set = gpu::allocateDescriptorSet(device, pool, setLayout);  // freed with the pool
  gpu::writeBufferDescriptor(device, set, job.constantBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, constants.buffer,
                             constantBytes);
  gpu::writeBufferDescriptor(device, set, job.captureBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, capture.buffer,
                             captureBytes);
  gpu::PipelineLayout layout = gpu::createPipelineLayout(device, setLayout);

  // A render pass without attachments: the vertex stage is all that runs.
  gpu::RenderPass renderPass = createCaptureRenderPass(device);
  gpu::Framebuffer framebuffer = createCaptureFramebuffer(device, renderPass);

  std::vector<VkVertexInputBindingDescription> bindingDescs;
  std::vector<VkVertexInputAttributeDescription> attributeDescs;
  for (uint32_t i = 0; i < job.attributes.size(); ++i) {
    bindingDescs.push_back({i, job.attributes[i].stride, VK_VERTEX_INPUT_RATE_VERTEX});
    attributeDescs.push_back({job.attributes[i].location, i, job.attributes[i].format, 0});
  }
  gpu::Pipeline pipeline = createCapturePipeline(device, layout, renderPass, job.vertexSpirv, bindingDescs, attributeDescs);

  gpu::CommandPool cmdPool = gpu::createCommandPool(device);
  const VkCommandBuffer cmd = gpu::allocateCommandBuffer(device, cmdPool);  // freed with the pool
  gpu::beginOneTimeCommands(cmd);
  beginCapturePass(cmd, renderPass, framebuffer);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 0, nullptr);
  std::vector<VkBuffer> vertexBuffers;
  std::vector<VkDeviceSize> offsets(streams.size(), 0);
  for (const auto& s : streams) vertexBuffers.push_back(s.buffer);
  if (!vertexBuffers.empty()) {
    vkCmdBindVertexBuffers(cmd, 0, static_cast<uint32_t>(vertexBuffers.size()), vertexBuffers.data(), offsets.data());
  }
  vkCmdDraw(cmd, job.vertexCount, 1, 0, 0);  // one point per vertex: each runs the shader once
  vkCmdEndRenderPass(cmd);  // its dependency makes the stores visible to the host
  VK_CHECK(vkEndCommandBuffer(cmd));
  gpu::Fence fence = gpu::createFence(device);
  gpu::submitAndWait(device, cmd, fence);

  std::vector<glm::vec4> result(size_t{job.vertexCount} * job.vec4sPerVertex);
  std::memcpy(result.data(), capture.mapped, result.size() * sizeof(glm::vec4));
  return result;
}

gpu::RenderPass createCaptureRenderPass(const gpu::Device& device) {
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  VkSubpassDependency toHost{};
  toHost.srcSubpass = 0;
  toHost.dstSubpass = VK_SUBPASS_EXTERNAL;
  toHost.srcStageMask = VK_PIPELINE_STAGE_VERTEX_SHADER_BIT;
  toHost.dstStageMask = VK_PIPELINE_STAGE_HOST_BIT;
  toHost.srcAccessMask = VK_ACCESS_SHADER_WRITE_BIT;
  toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  VkRenderPassCreateInfo passInfo{};
  passInfo.sType = VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO;
  passInfo.subpassCount = 1;
  passInfo.pSubpasses = &subpass;
  passInfo.dependencyCount = 1;
  passInfo.pDependencies = &toHost;
  VkRenderPass rawPass = VK_NULL_HANDLE;
  VK_CHECK(vkCreateRenderPass(device, &passInfo, nullptr, &rawPass));
  return gpu::RenderPass(device, rawPass);
}

gpu::Framebuffer createCaptureFramebuffer(const gpu::Device& device, VkRenderPass renderPass) {
  VkFramebufferCreateInfo fbInfo{};
  fbInfo.sType = VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO;
  fbInfo.renderPass = renderPass;
  fbInfo.width = 1;
  fbInfo.height = 1;
  fbInfo.layers = 1;
  VkFramebuffer rawFramebuffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateFramebuffer(device, &fbInfo, nullptr, &rawFramebuffer));
  return gpu::Framebuffer(device, rawFramebuffer);
}

void beginCapturePass(VkCommandBuffer cmd, VkRenderPass renderPass, VkFramebuffer framebuffer) {
  VkRenderPassBeginInfo passBegin{};
  passBegin.sType = VK_STRUCTURE_TYPE_RENDER_PASS_BEGIN_INFO;
  passBegin.renderPass = renderPass;
  passBegin.framebuffer = framebuffer;
  passBegin.renderArea = {{0, 0}, {1, 1}};
  vkCmdBeginRenderPass(cmd, &passBegin, VK_SUBPASS_CONTENTS_INLINE);
}

gpu::Pipeline createCapturePipeline(const gpu::Device& device, VkPipelineLayout layout, VkRenderPass renderPass,
                                    std::span<const uint32_t> vertexSpirv,
                                    std::span<const VkVertexInputBindingDescription> bindings,
                                    std::span<const VkVertexInputAttributeDescription> attributes) {
  gpu::ShaderModule vertex = gpu::createShaderModule(device, vertexSpirv);
  VkPipelineShaderStageCreateInfo stage{};
  stage.sType = VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO;
  stage.stage = VK_SHADER_STAGE_VERTEX_BIT;
  stage.module = vertex;
  stage.pName = "main";
  VkPipelineVertexInputStateCreateInfo vertexInput{};
  vertexInput.sType = VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO;
  vertexInput.vertexBindingDescriptionCount = static_cast<uint32_t>(bindings.size());
  vertexInput.pVertexBindingDescriptions = bindings.data();
  vertexInput.vertexAttributeDescriptionCount = static_cast<uint32_t>(attributes.size());
  vertexInput.pVertexAttributeDescriptions = attributes.data();
  VkPipelineInputAssemblyStateCreateInfo assembly{};
  assembly.sType = VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO;
  assembly.topology = VK_PRIMITIVE_TOPOLOGY_POINT_LIST;
  VkPipelineRasterizationStateCreateInfo raster{};
  raster.sType = VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO;
  raster.rasterizerDiscardEnable = VK_TRUE;
  raster.polygonMode = VK_POLYGON_MODE_FILL;
  raster.cullMode = VK_CULL_MODE_NONE;
  raster.lineWidth = 1.0f;
  VkGraphicsPipelineCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO;
  info.stageCount = 1;
  info.pStages = &stage;
  info.pVertexInputState = &vertexInput;
  info.pInputAssemblyState = &assembly;
  info.pRasterizationState = &raster;
  info.layout = layout;
  info.renderPass = renderPass;
  VkPipeline rawPipeline = VK_NULL_HANDLE;
  VK_CHECK(vkCreateGraphicsPipelines(device, device.pipelineCache(), 1, &info, nullptr, &rawPipeline));
  return gpu::Pipeline(device, rawPipeline);
}

}  // namespace skinview::render
