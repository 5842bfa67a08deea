#pragma once
// The pipelines a glTF material's alpha mode and sides need (glTF 2.0, 3.9.4
// and 3.9.5), all made from one description: OPAQUE and MASK share the
// depth-writing one (MASK discards in the fragment stage, by
// MATERIAL_ALPHA_MASK); BLEND blends over what is already drawn and writes no
// depth; a double-sided material culls no faces. Only the variants some draw
// uses are made. And the order of BLEND draws, back to front.
#include <array>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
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
  // `base` is the opaque, one-sided pipeline (back faces culled); `used` the
  // states of the draws. gpu::VulkanError on a failed Vulkan call.
  static MaterialPipelines create(const gpu::Device& device, const gpu::GraphicsPipelineDesc& base,
                                  std::span<const MaterialState> used);
  // The pipeline for a state create() was given.
  VkPipeline get(MaterialState state) const { return pipelines_[index(state)]; }

 private:
  static size_t index(MaterialState s) { return (s.blend ? 2u : 0u) + (s.doubleSided ? 1u : 0u); }
  std::array<gpu::Pipeline, 4> pipelines_;
};

// The draws to make, opaque ones first in their order, then the BLEND ones
// from the farthest to the nearest `camera` (by the distance to each draw's
// `centers` point): into `order`, whose storage is reused.
void drawOrder(std::span<const MaterialState> states, std::span<const glm::vec3> centers, const glm::vec3& camera,
               std::vector<uint32_t>& order);

}  // namespace skinview::render
