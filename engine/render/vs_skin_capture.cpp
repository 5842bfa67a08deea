#include "engine/render/vs_skin_capture.hpp"

#include <algorithm>
#include <cmath>

#include <cstring>

#include "engine/gpu/commands.hpp"
#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/render/vertex_capture.hpp"
#include "engine/render/vs_skin_renderer.hpp"
#include "engine/vsskin/spirv_cache.hpp"
#include "vs11/spirv_backend.hpp"

namespace skinview::render {
namespace {

constexpr uint32_t kConstantBinding = 0;
constexpr uint32_t kCaptureBinding = 1;

}  // namespace

Result<std::vector<CaptureRecord>> captureSkinnedOutputs(const gpu::Device& device, const vsskin::SkinningShader& shader,
                                                         const vsskin::PreparedMesh& mesh,
                                                         std::span<const glm::mat4> palette,
                                                         const vsskin::SceneConstants& scene) {
  const std::string where = shader.path.filename().string() + ": ";
  // Enabled, not merely supported: a store from the vertex stage of a device
  // created without it is a validation error.
  if (!device.enabledFeatures().vertexPipelineStoresAndAtomics) {
    return makeError(where + "vertex capture needs a device created with vertexPipelineStoresAndAtomics");
  }
  // The renderer's translation plus the capture buffer at (0, 1).
  vs11::GlslOptions glsl;
  glsl.inputs = shader.bindings;
  glsl.constantSet = 0;
  glsl.constantBinding = kConstantBinding;
  glsl.captureSet = 0;
  glsl.captureBinding = kCaptureBinding;
  const vs11::SpirvResult spirv = vsskin::emitSpirvCached(shader.program, glsl);
  if (!spirv.ok()) return makeError(where + spirv.error);

  Result<SkinBatchBuffers> created = SkinBatchBuffers::create(device, shader, mesh);
  if (!created) return makeError(created.error());
  SkinBatchBuffers& buffers = *created;
  buffers.writeConstants(palette, scene);

  // Rows of vertices no batch names (none, for a mesh from prepareMesh) stay 0.
  const VkDeviceSize captureBytes = VkDeviceSize{buffers.vertexCount()} * sizeof(CaptureRecord);
  static_assert(sizeof(CaptureRecord) == vs11::kCaptureVec4sPerVertex * 16, "the capture layout is tightly packed");
  gpu::BufferResource capture =
      gpu::createBuffer(device, captureBytes, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  std::memset(capture.mapped, 0, captureBytes);

  const VkDescriptorSetLayoutBinding bindings[2] = {
      {kConstantBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr},
      {kCaptureBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_VERTEX_BIT, nullptr}};
  gpu::DescriptorSetLayout setLayout = gpu::createDescriptorSetLayout(device, bindings);
  const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1},
                                         {VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1}};
  gpu::DescriptorPool pool = gpu::createDescriptorPool(device, sizes, 1);
  const VkDescriptorSet set = gpu::allocateDescriptorSet(device, pool, setLayout);  // freed with the pool
  gpu::writeBufferDescriptor(device, set, kConstantBinding, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
                             buffers.constantBuffer(), buffers.constantRange());
  gpu::writeBufferDescriptor(device, set, kCaptureBinding, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, capture.buffer,
                             captureBytes);
  gpu::PipelineLayout layout = gpu::createPipelineLayout(device, setLayout);

  gpu::RenderPass renderPass = createCaptureRenderPass(device);
  gpu::Framebuffer framebuffer = createCaptureFramebuffer(device, renderPass);
  gpu::Pipeline pipeline = createCapturePipeline(device, layout, renderPass, spirv.words,
                                                 buffers.vertexInput().bindings, buffers.vertexInput().attributes);

  gpu::CommandPool cmdPool = gpu::createCommandPool(device);
  const VkCommandBuffer cmd = gpu::allocateCommandBuffer(device, cmdPool);  // freed with the pool
  beginCapture(cmd, renderPass, framebuffer);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline);
  buffers.bindGeometry(cmd);
  // One draw per batch, as VsSkinRenderer::record: gl_VertexIndex is the index
  // value, and batches own disjoint vertices, so the draws write disjoint rows.
  const std::vector<vsskin::SkinBatch>& batches = buffers.batches();
  for (size_t i = 0; i < batches.size(); ++i) {
    if (batches[i].indexCount == 0) continue;
    const uint32_t offset = buffers.constantOffset(i);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, 0, 1, &set, 1, &offset);
    vkCmdDrawIndexed(cmd, batches[i].indexCount, 1, batches[i].firstIndex, 0, 0);
  }
  finishCapture(device, cmd);  // the stores are visible to the host after it

  std::vector<CaptureRecord> records(buffers.vertexCount());
  std::memcpy(records.data(), capture.mapped, captureBytes);
  return records;
}

CapturedPositionError capturedPositionError(std::span<const CaptureRecord> captured, const vsskin::PreparedMesh& mesh,
                                            std::span<const glm::vec3> reference) {
  CapturedPositionError e;
  double sum = 0.0;
  for (size_t v = 0; v < captured.size(); ++v) {
    const glm::dvec3 want(reference[mesh.batched.sourceVertex[v]]);
    const glm::dvec3 got(captured[v][0].x, captured[v][0].y, captured[v][0].z);
    double d = glm::length(got - want);
    if (!std::isfinite(d)) d = INFINITY;
    e.max = std::max(e.max, d);
    sum += d * d;
  }
  e.rms = captured.empty() ? 0.0 : std::sqrt(sum / static_cast<double>(captured.size()));
  return e;
}

}  // namespace skinview::render
