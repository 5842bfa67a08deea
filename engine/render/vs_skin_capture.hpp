#pragma once
// The GPU half of the vs_1_1 skinning check: the same shader, buffers and
// batches VsSkinRenderer draws (SkinBatchBuffers, one vkCmdDrawIndexed per
// batch with its constant region), translated with vs11's output capture and
// run with rasterization discarded, so that every batched vertex's raw outputs
// land in a storage buffer. vsskin::runShaderOnCpu gives the same records on
// the CPU (vs11::captureLayout of each), the reference skinner the positions.
// Needs the device feature vertexPipelineStoresAndAtomics.
#include <array>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/render/vs_skin_renderer.hpp"
#include "engine/util/result.hpp"
#include "engine/vsskin/output_check.hpp"
#include "engine/vsskin/skinning_shader.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/vec4.hpp"

namespace skinview::render {

// One vertex's outputs in vs11's capture layout (glsl_emitter.hpp): oPos, oD0,
// oD1, oT0..oT7, (oFog, oPts, 0, 0); raw, unclamped. vsskin/output_check.hpp
// judges them (positions, screen, colours...).
using CaptureRecord = vsskin::OutputRecord;

// The capture of one shader over one prepared mesh, made once and run once
// per frame: pipeline, buffers, descriptor set, command buffer and fence live
// as long as the object, so a sequence of frames allocates nothing per frame
// (what `skinview compare` runs for every frame). One capture in flight.
class VsSkinCapture {
 public:
  // Fails, with the reason, when the device lacks vertexPipelineStoresAndAtomics,
  // the mesh was not prepared for the shader (see SkinBatchBuffers::create) or
  // the translation fails; gpu::VulkanError on a failed Vulkan call.
  //
  // `samePipelineAs`, when given (another capture on the same device), lends
  // its pipeline, layouts and pass when this capture's translated shader and
  // vertex input are the same as its own (several captures of one shader):
  // llvmpipe then compiles the shader once for all, not once each. Otherwise
  // this capture makes its own.
  static Result<VsSkinCapture> create(const gpu::Device& device, const vsskin::SkinningShader& shader,
                                      const vsskin::PreparedMesh& mesh, const VsSkinCapture* samePipelineAs = nullptr);

  // Whether this capture draws with `other`'s pipeline (create's samePipelineAs).
  bool sharesPipelineWith(const VsSkinCapture& other) const { return pipeline_ == other.pipeline_; }

  // Replaces the vertex stream's bytes (see SkinBatchBuffers::writeVertices).
  void setVertices(std::span<const uint8_t> bytes) { buffers_.writeVertices(bytes); }

  // Records the capture into `cmd`, a command buffer the caller has begun
  // and will end, submit and wait for (outside any render pass): this frame's
  // `palette` and `scene` constants are written now, so the previous
  // submission that read them must have completed. After this one has,
  // records() holds the outputs. Several captures and renders can so share
  // one submission (render::SkinningCheck records a whole frame at once).
  void record(VkCommandBuffer cmd, std::span<const glm::mat4> palette, const vsskin::SceneConstants& scene);

  // Record v of batched vertex v of the last completed capture (every batched
  // vertex lies in its own batch's vertex range, so every record is written):
  // a view of the mapped capture buffer, overwritten by the next capture.
  std::span<const CaptureRecord> records() const;

  // record() into the capture's own command buffer, submitted and waited for:
  // returns records(). gpu::VulkanError on a failed Vulkan call or a time-out.
  std::span<const CaptureRecord> run(std::span<const glm::mat4> palette, const vsskin::SceneConstants& scene);

  uint32_t vertexCount() const { return buffers_.vertexCount(); }

 private:
  VsSkinCapture() = default;
  // Members in creation order: destroyed in reverse.
  const gpu::Device* device_ = nullptr;
  // What captures of one shader and one vertex input can share: the set and
  // pipeline layouts, the pass and its framebuffer, the pipeline.
  struct Pipeline {
    std::string glsl;  // the vertex shader it was made from
    gpu::DescriptorSetLayout setLayout;
    gpu::PipelineLayout layout;
    gpu::RenderPass renderPass;
    gpu::Framebuffer framebuffer;
    gpu::Pipeline pipeline;
  };
  SkinBatchBuffers buffers_;
  gpu::BufferResource capture_;
  std::shared_ptr<const Pipeline> pipeline_;  // outlives the set; shared by captures alike
  gpu::DescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // freed with pool_
  gpu::CommandPool commandPool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;  // freed with commandPool_
  gpu::Fence fence_;
};

}  // namespace skinview::render
