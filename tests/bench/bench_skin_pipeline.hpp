#pragma once
// Benchmark helpers for tests/bench/gpu_skinning_bench.cpp (not engine code):
// - FixedFunctionPipeline: any vertex shader whose outputs are those of the
//   translated vs_1_1 shaders (oD0, oD1, oT0 at locations 0..2) with
//   shaders/fixed_function.frag and exactly VsSkinRenderer's descriptor sets,
//   push constants, materials and pipeline state, so that two variants differ
//   in their vertex stage only.
// - BenchFrame: OffscreenRenderer::render's frame (record, submit, wait, read
//   back), with the readback optional.
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/offscreen_target.hpp"
#include "engine/render/material_bindings.hpp"
#include "engine/render/material_pipelines.hpp"
#include "engine/image/image.hpp"
#include "engine/scene/material.hpp"
#include "engine/util/result.hpp"
#include "shaders/shared/material_constants.h"

namespace skinview::bench {

// One indexed draw: its index range, the dynamic offset of its constant
// region, its material (nullopt: the default look).
struct DrawItem {
  uint32_t firstIndex = 0;
  uint32_t indexCount = 0;
  uint32_t constantOffset = 0;
  std::optional<uint32_t> material;
};

struct FixedFunctionDesc {
  VkRenderPass renderPass = VK_NULL_HANDLE;
  std::span<const uint32_t> vertexSpirv;
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  VkBuffer constants = VK_NULL_HANDLE;  // set 0 binding 0, UNIFORM_BUFFER_DYNAMIC, vertex stage
  VkDeviceSize constantRange = 0;
  const scene::MaterialLibrary* materials = nullptr;
  glm::vec4 defaultAlbedo{1.0f};
  std::vector<DrawItem> draws;
};

class FixedFunctionPipeline {
 public:
  // Throws (gpu::VulkanError, std::invalid_argument) on failure.
  static FixedFunctionPipeline create(const gpu::Device& device, const FixedFunctionDesc& desc);

  // Sets the viewport, binds each draw's pipeline and draws; the caller binds the geometry.
  void record(VkCommandBuffer cmd, VkExtent2D extent) const;

 private:
  struct Draw {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    uint32_t constantOffset = 0;
    VkDescriptorSet materialSet = VK_NULL_HANDLE;
    shared::MaterialConstants material{};
  };
  FixedFunctionPipeline() = default;
  render::MaterialBindings materials_;  // set 1 and the push constants, as VsSkinRenderer's
  gpu::DescriptorSetLayout constantSetLayout_;
  gpu::DescriptorPool pool_;
  VkDescriptorSet constantSet_ = VK_NULL_HANDLE;
  gpu::PipelineLayout layout_;
  render::MaterialPipelines pipelines_;  // by each draw's flags, as VsSkinRenderer's
  std::vector<Draw> draws_;
};

class BenchFrame {
 public:
  static Result<BenchFrame> create(const gpu::Device& device, VkExtent2D size);

  const gpu::OffscreenTarget& target() const { return target_; }

  using DrawRecorder = std::function<void(VkCommandBuffer, VkExtent2D)>;
  // One frame: record (inside the render pass), submit, wait; with `readback`
  // also copy the colour image to the host and return it (as
  // OffscreenRenderer::render does), else an empty image.
  image::Rgba8Image render(const DrawRecorder& record, const glm::vec4& clearColor, bool readback);

 private:
  BenchFrame() = default;
  const gpu::Device* device_ = nullptr;
  gpu::OffscreenTarget target_;
  gpu::CommandPool pool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  gpu::Fence fence_;
};

}  // namespace skinview::bench
