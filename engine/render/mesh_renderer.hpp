#pragma once
// MeshRenderer: draws one static lit mesh (shaders/mesh.vert, mesh.frag) into
// any colour + depth render pass made by gpu::createColorDepthRenderPass. It
// records into a command buffer it does not own, so the offscreen renderer and
// the window share it; presentation stays outside.
#include <vulkan/vulkan.h>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/render/camera.hpp"
#include "engine/scene/mesh.hpp"
#include "shaders/shared/frame_uniforms.h"

namespace skinview::render {

// The default look: a warm key light from the upper left front, sky/ground
// ambient, a skin-like albedo.
shared::FrameUniforms litFrameUniforms(const OrbitCamera& camera, float aspect);

class MeshRenderer {
 public:
  // Uploads `mesh` (at least one triangle) and builds the pipeline for
  // `renderPass`. Throws gpu::VulkanError on a failed Vulkan call.
  static MeshRenderer create(const gpu::Device& device, VkRenderPass renderPass, const scene::Mesh& mesh);

  // Writes the uniform block. The caller makes sure no submitted frame that
  // reads it is still executing (one frame in flight).
  void setUniforms(const shared::FrameUniforms& uniforms);

  // Records the draw; call inside the render pass the renderer was made for.
  void record(VkCommandBuffer cmd, VkExtent2D extent) const;

 private:
  MeshRenderer() = default;
  gpu::BufferResource vertices_;
  gpu::BufferResource indices_;
  gpu::BufferResource uniforms_;
  gpu::DescriptorSetLayout setLayout_;
  gpu::DescriptorPool pool_;
  VkDescriptorSet set_ = VK_NULL_HANDLE;  // freed with pool_
  gpu::PipelineLayout layout_;
  gpu::Pipeline pipeline_;
  uint32_t indexCount_ = 0;
};

}  // namespace skinview::render
