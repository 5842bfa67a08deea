#pragma once
// VertexCapture: runs a vertex shader on the GPU over a set of vertices, with
// rasterization discarded, and reads back what the shader wrote into a
// storage buffer. This is how translated vs_1_1 shaders are checked against
// the CPU interpreter and the reference skinner, vertex by vertex.
// Needs the device feature vertexPipelineStoresAndAtomics.
#include <vulkan/vulkan.h>

#include <cstddef>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/util/result.hpp"

namespace skinview::render {

// One vertex attribute stream (its own binding): `data` holds `stride` bytes
// per vertex, read with `format` at shader location `location`.
struct CaptureAttribute {
  uint32_t location = 0;
  VkFormat format = VK_FORMAT_R32G32B32A32_SFLOAT;
  uint32_t stride = 16;
  std::span<const std::byte> data;
};

struct VertexCaptureJob {
  std::span<const uint32_t> vertexSpirv;  // writes the capture buffer (set 0, captureBinding)
  std::vector<CaptureAttribute> attributes;
  std::span<const glm::vec4> constants;   // uniform buffer at (set 0, constantBinding); may be empty
  uint32_t constantBinding = 0;
  uint32_t captureBinding = 1;
  uint32_t vertexCount = 0;
  uint32_t vec4sPerVertex = 12;           // capture record size
};

// The capture buffer's contents, vertexCount * vec4sPerVertex entries. Errors
// name the job field at fault (an attribute too short for the vertex count, a
// missing feature, no SPIR-V).
Result<std::vector<glm::vec4>> captureVertices(const gpu::Device& device, const VertexCaptureJob& job);

// The pieces captureVertices is made of, for captures that draw differently
// (engine/render/vs_skin_capture.* draws each batch's vertices with its own
// constants). A render pass with one subpass and no attachments, whose
// dependency makes vertex-shader writes visible to host reads once it ends...
gpu::RenderPass createCaptureRenderPass(const gpu::Device& device);
// ... its 1x1 framebuffer ...
gpu::Framebuffer createCaptureFramebuffer(const gpu::Device& device, VkRenderPass renderPass);
// ... a point-list pipeline of the vertex stage alone, rasterization
// discarded: a draw of N vertices runs the shader once for each, where an
// indexed triangle draw would run it again for vertices the hardware's (or
// llvmpipe's) vertex cache has lost. The shader must write gl_PointSize, as
// vs11's capture mode does. The SPIR-V need only live for the call ...
gpu::Pipeline createCapturePipeline(const gpu::Device& device, VkPipelineLayout layout, VkRenderPass renderPass,
                                    std::span<const uint32_t> vertexSpirv,
                                    std::span<const VkVertexInputBindingDescription> bindings,
                                    std::span<const VkVertexInputAttributeDescription> attributes);
// ... and the render pass around the caller's binds and draws, recorded into
// a command buffer the caller has begun (gpu::beginOneTimeCommands): it
// begins `renderPass` over the 1x1 `framebuffer`. Ending it with
// vkCmdEndRenderPass makes, through the pass's dependency, the vertex-stage
// stores visible to host reads once the submission's fence has signalled.
void beginCapturePass(VkCommandBuffer cmd, VkRenderPass renderPass, VkFramebuffer framebuffer);

}  // namespace skinview::render
