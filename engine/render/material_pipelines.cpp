#include "engine/render/material_pipelines.hpp"

#include <algorithm>

namespace skinview::render {

MaterialState materialState(std::optional<uint32_t> material, const scene::MaterialLibrary& library) {
  if (!material || *material >= library.materials.size()) return {};
  const scene::Material& m = library.materials[*material];
  return {m.alphaMode == scene::AlphaMode::Blend, m.doubleSided};
}

MaterialPipelines MaterialPipelines::create(const gpu::Device& device, const gpu::GraphicsPipelineDesc& base,
                                            std::vector<MaterialState> states, std::vector<glm::vec3> centers) {
  MaterialPipelines p;
  std::array<bool, 4> wanted{true, false, false, false};  // the base one, always
  for (const MaterialState& s : states) wanted[index(s)] = true;
  for (size_t i = 0; i < 4; ++i) {
    if (!wanted[i]) continue;
    gpu::GraphicsPipelineDesc desc = base;
    if (i & 1u) desc.cullMode = VK_CULL_MODE_NONE;
    if (i & 2u) {
      desc.alphaBlend = true;
      desc.depthWrite = false;
    }
    p.pipelines_[i] = gpu::createGraphicsPipeline(device, desc);
  }
  p.states_ = std::move(states);
  p.centers_ = std::move(centers);
  for (uint32_t i = 0; i < p.states_.size(); ++i) {
    if (!p.states_[i].blend) p.order_.push_back(i);
  }
  for (uint32_t i = 0; i < p.states_.size(); ++i) {
    if (p.states_[i].blend) p.order_.push_back(i);
  }
  return p;
}

void MaterialPipelines::sortFor(const glm::vec3& camera) {
  // The BLEND draws are the tail of order_ (create put them there).
  const auto firstBlend = std::find_if(order_.begin(), order_.end(), [&](uint32_t i) { return states_[i].blend; });
  std::stable_sort(firstBlend, order_.end(), [&](uint32_t a, uint32_t b) {
    const glm::vec3 da = centers_[a] - camera, db = centers_[b] - camera;
    return glm::dot(da, da) > glm::dot(db, db);
  });
}

}  // namespace skinview::render
