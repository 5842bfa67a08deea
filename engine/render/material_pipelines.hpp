#pragma once
// The pipelines a renderer's draws need, one per distinct MATERIAL_* flags
// value among them (shared/material_constants.h), all made from one
// description. Each is specialized with its flags (the fragment shader's
// materialFlags), which also set its state (glTF 2.0, 3.9.4 and 3.9.5):
// OPAQUE and MASK write depth (MASK discards in the fragment stage); BLEND
// (MATERIAL_ALPHA_BLEND) blends over what is already drawn and writes no
// depth; a double-sided material (MATERIAL_DOUBLE_SIDED) culls no faces. It
// also keeps the draws' order, opaque and MASK ones first, then BLEND ones
// back to front, and binds each draw's pipeline as a renderer records them
// (MeshRenderer and VsSkinRenderer alike).
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/pipeline.hpp"

namespace skinview::render {

// `base` specialized with `flags` (MATERIAL_* bits), and with their state
// where they ask for one: no culling for MATERIAL_DOUBLE_SIDED, blending
// without depth writes for MATERIAL_ALPHA_BLEND. For a draw, `base` is the
// opaque, one-sided description (back faces culled).
gpu::GraphicsPipelineDesc materialPipelineDesc(gpu::GraphicsPipelineDesc base, uint32_t flags);

class MaterialPipelines {
 public:
  // `flags` and `centers` one per draw of the renderer: its MATERIAL_* bits
  // (the flags of the push constants it draws with) and the point its BLEND
  // order sorts by. gpu::VulkanError on a failed Vulkan call.
  static MaterialPipelines create(const gpu::Device& device, const gpu::GraphicsPipelineDesc& base,
                                  std::vector<uint32_t> flags, std::vector<glm::vec3> centers);

  // Orders the BLEND draws from the farthest to the nearest `camera`; the
  // others keep their order, before them. Allocates nothing.
  void sortFor(const glm::vec3& camera);

  // Calls draw(i) for every draw i in order, binding its pipeline first when
  // it differs from the last one bound (the first draw's always).
  template <typename Draw>
  void record(VkCommandBuffer cmd, Draw&& draw) const {
    VkPipeline bound = VK_NULL_HANDLE;
    for (const uint32_t i : order_) {
      if (VkPipeline p = pipelines_[pipelineOf_[i]]; p != bound) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p);
        bound = p;
      }
      draw(i);
    }
  }

 private:
  std::vector<gpu::Pipeline> pipelines_;  // one per distinct flags value
  std::vector<uint32_t> flags_;           // per draw
  std::vector<uint32_t> pipelineOf_;      // per draw: its index in pipelines_
  std::vector<glm::vec3> centers_;        // per draw
  std::vector<uint32_t> order_;           // the draws in the order record() makes them
};

}  // namespace skinview::render
