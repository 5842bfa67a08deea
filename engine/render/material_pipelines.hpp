#pragma once
// The pipelines a glTF material's alpha mode and sides need (glTF 2.0, 3.9.4
// and 3.9.5), all made from one description: OPAQUE and MASK share the
// depth-writing one (MASK discards in the fragment stage, by
// MATERIAL_ALPHA_MASK); BLEND blends over what is already drawn and writes no
// depth; a double-sided material culls no faces. Only the variants some draw
// uses are made. It also keeps the draws' order, opaque and MASK ones first,
// then BLEND ones back to front, and binds each draw's pipeline as a
// renderer records them (MeshRenderer and VsSkinRenderer alike).
#include <array>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/pipeline.hpp"
#include "engine/scene/material.hpp"

namespace skinview::render {

struct MaterialState {
  bool blend = false;
  bool doubleSided = false;
};
// `material` of `library` (nullopt: the default look, opaque and one-sided).
MaterialState materialState(std::optional<uint32_t> material, const scene::MaterialLibrary& library);

class MaterialPipelines {
 public:
  // `base` is the opaque, one-sided pipeline (back faces culled); `states`
  // and `centers` one per draw of the renderer, its state and the point its
  // BLEND order sorts by. gpu::VulkanError on a failed Vulkan call.
  static MaterialPipelines create(const gpu::Device& device, const gpu::GraphicsPipelineDesc& base,
                                  std::vector<MaterialState> states, std::vector<glm::vec3> centers);

  // Orders the BLEND draws from the farthest to the nearest `camera`; the
  // others keep their order, before them. Allocates nothing.
  void sortFor(const glm::vec3& camera);

  // The opaque, one-sided pipeline, which record() expects bound.
  VkPipeline base() const { return pipelines_[0]; }

  // Calls draw(i) for every draw i in order, binding its pipeline first when
  // it differs from the last one bound (base(), bound by the caller).
  template <typename Draw>
  void record(VkCommandBuffer cmd, Draw&& draw) const {
    VkPipeline bound = pipelines_[0];
    for (const uint32_t i : order_) {
      if (VkPipeline p = pipelines_[index(states_[i])]; p != bound) {
        vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p);
        bound = p;
      }
      draw(i);
    }
  }

 private:
  static size_t index(MaterialState s) { return (s.blend ? 2u : 0u) + (s.doubleSided ? 1u : 0u); }
  std::array<gpu::Pipeline, 4> pipelines_;
  std::vector<MaterialState> states_;  // per draw
  std::vector<glm::vec3> centers_;     // per draw
  std::vector<uint32_t> order_;        // the draws in the order record() makes them
};

}  // namespace skinview::render
