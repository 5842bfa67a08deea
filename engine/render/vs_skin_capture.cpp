#include "engine/render/vs_skin_capture.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/render/vertex_capture.hpp"
#include "engine/vsskin/spirv_cache.hpp"
#include "vs11/spirv_backend.hpp"

namespace skinview::render {
namespace {

constexpr uint32_t kConstantBinding = 0;
constexpr uint32_t kCaptureBinding = 1;

bool sameVertexInput(const SkinVertexInput& a, const SkinVertexInput& b) {
  auto sameBinding = [](const VkVertexInputBindingDescription& x, const VkVertexInputBindingDescription& y) {
    return x.binding == y.binding && x.stride == y.stride && x.inputRate == y.inputRate;
  };
  auto sameAttribute = [](const VkVertexInputAttributeDescription& x, const VkVertexInputAttributeDescription& y) {
    return x.location == y.location && x.binding == y.binding && x.format == y.format && x.offset == y.offset;
  };
  return a.usesDefaultInput == b.usesDefaultInput &&
         std::equal(a.bindings.begin(), a.bindings.end(), b.bindings.begin(), b.bindings.end(), sameBinding) &&
         std::equal(a.attributes.begin(), a.attributes.end(), b.attributes.begin(), b.attributes.end(), sameAttribute);
}

}  // namespace

Result<VsSkinCapture> VsSkinCapture::create(const gpu::Device& device, const vsskin::SkinningShader& shader,
                                            const vsskin::PreparedMesh& mesh, const VsSkinCapture* samePipelineAs) {
  const std::string where = shader.path.filename().string() + ": ";
  // Enabled, not merely supported: a store from the vertex stage of a device
  // created without it is a validation error.
  if (!device.enabledFeatures().vertexPipelineStoresAndAtomics) {
    return makeError(where + "vertex capture needs a device created with vertexPipelineStoresAndAtomics");
  }
  Result<SkinBatchBuffers> created = SkinBatchBuffers::create(device, shader, mesh);
  if (!created) return created.failure();

  VsSkinCapture c;
  c.device_ = &device;
  c.buffers_ = std::move(created).value();
  // Rows of vertices no batch names (none, for a mesh from prepareMesh) stay 0.
  const VkDeviceSize captureBytes = VkDeviceSize{c.buffers_.vertexCount()} * sizeof(CaptureRecord);
  static_assert(sizeof(CaptureRecord) == vs11::kCaptureVec4sPerVertex * 16, "the capture layout is tightly packed");
  c.capture_ = gpu::createBuffer(device, std::max<VkDeviceSize>(captureBytes, 16), VK_BUFFER_USAGE_STORAGE_BUFFER_BIT,
                                 gpu::MemoryUse::HostRead);
  std::memset(c.capture_.mapped, 0, captureBytes);

  const VkDescriptorSetLayoutBinding bindings[2] = {
      {kConstantBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
      {kCaptureBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}};
  // The renderer's translation plus the capture buffer at (0, 1).
  vs11::GlslOptions glsl;
  glsl.inputs = shader.bindings;
  glsl.constantSet = 0;
  glsl.constantBinding = kConstantBinding;
  glsl.captureSet = 0;
  glsl.captureBinding = kCaptureBinding;
  // The same GLSL (text generation only, no compile) and the same vertex
  // input make the same pipeline.
  vs11::GlslResult source = vs11::emitGlsl(shader.program, glsl);
  if (!source.error.empty()) return makeError(where + "GLSL emission failed: " + source.error);
  if (samePipelineAs && samePipelineAs->device_ == &device && samePipelineAs->pipeline_->glsl == source.source &&
      sameVertexInput(samePipelineAs->buffers_.vertexInput(), c.buffers_.vertexInput())) {
    c.pipeline_ = samePipelineAs->pipeline_;
  } else {
    // The text emitted above, compiled (VsSkinRenderer does the same).
    const vs11::SpirvResult spirv =
        vsskin::compileGlslToSpirvCached(source.source, vs11::ShaderStage::Vertex, shader.path.filename().string());
    if (!spirv.ok()) return makeError(where + "SPIR-V compilation failed: " + spirv.error);
    auto made = std::make_shared<Pipeline>();
    made->glsl = std::move(source.source);
    made->setLayout = gpu::createDescriptorSetLayout(device, bindings);
    made->layout = gpu::createPipelineLayout(device, made->setLayout);
    made->renderPass = createCaptureRenderPass(device);
    made->framebuffer = createCaptureFramebuffer(device, made->renderPass);
    made->pipeline = createCapturePipeline(device, made->layout, made->renderPass, spirv.words,
                                           c.buffers_.vertexInput().bindings, c.buffers_.vertexInput().attributes);
    c.pipeline_ = std::move(made);
  }
  const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1},
                                         {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
  c.pool_ = gpu::createDescriptorPool(device, sizes, 1);
  c.set_ = gpu::allocateDescriptorSet(device, c.pool_, c.pipeline_->setLayout);
  gpu::writeBufferDescriptor(device, c.set_, kConstantBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
                             c.buffers_.constantBuffer(), c.buffers_.constantRange());
  gpu::writeBufferDescriptor(device, c.set_, kCaptureBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, c.capture_.buffer,
                             std::max<VkDeviceSize>(captureBytes, 16));
  c.commandPool_ = gpu::createCommandPool(device, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);
  c.cmd_ = gpu::allocateCommandBuffer(device, c.commandPool_);
  c.fence_ = gpu::createFence(device);
  return c;
}

void VsSkinCapture::record(VkCommandBuffer cmd, std::span<const glm::mat4> palette,
                           const vsskin::SceneConstants& scene) {
  // The caller waited for the submission that last read the constants.
  buffers_.writeConstants(palette, scene);
  beginCapturePass(cmd, pipeline_->renderPass, pipeline_->framebuffer);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_->pipeline);
  buffers_.bindGeometry(cmd);
  // One draw per batch with its constants, as VsSkinRenderer::record, but of
  // the batch's own vertices as points: each runs the shader once, and
  // gl_VertexIndex, the row it writes, is its batched index.
  const std::vector<vsskin::SkinBatch>& batches = buffers_.batches();
  for (size_t i = 0; i < batches.size(); ++i) {
    if (batches[i].vertexCount == 0) continue;
    const uint32_t offset = buffers_.constantOffset(i);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_->layout, 0, 1, &set_, 1, &offset);
    vkCmdDraw(cmd, batches[i].vertexCount, 1, batches[i].firstVertex, 0);
  }
  vkCmdEndRenderPass(cmd);  // its dependency makes the stores visible to the host
}

std::span<const CaptureRecord> VsSkinCapture::records() const {
  return {static_cast<const CaptureRecord*>(capture_.mapped), buffers_.vertexCount()};
}

std::span<const CaptureRecord> VsSkinCapture::run(std::span<const glm::mat4> palette,
                                                  const vsskin::SceneConstants& scene) {
  gpu::beginOneTimeCommands(cmd_);
  record(cmd_, palette, scene);
  VK_CHECK(vkEndCommandBuffer(cmd_));
  gpu::submitAndWait(*device_, cmd_, fence_);
  return records();
}

}  // namespace skinview::render
