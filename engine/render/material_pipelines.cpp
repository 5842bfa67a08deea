#include "engine/render/material_pipelines.hpp"

#include <algorithm>

namespace skinview::render {

MaterialState materialState(std::optional<uint32_t> material, const scene::MaterialLibrary& library) {
  if (!material || *material >= library.materials.size()) return {};
  const scene::Material& m = library.materials[*material];
  return {m.alphaMode == scene::AlphaMode::Blend, m.doubleSided};
}

MaterialPipelines MaterialPipelines::create(const gpu::Device& device, const gpu::GraphicsPipelineDesc& base,
                                            std::span<const MaterialState> used) {
  MaterialPipelines p;
  std::array<bool, 4> wanted{true, false, false, false};  // the base one, always
  for (const MaterialState& s : used) wanted[index(s)] = true;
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
  return p;
}

void drawOrder(std::span<const MaterialState> states, std::span<const glm::vec3> centers, const glm::vec3& camera,
               std::vector<uint32_t>& order) {
  order.clear();
  for (uint32_t i = 0; i < states.size(); ++i) {
    if (!states[i].blend) order.push_back(i);
  }
  const size_t opaque = order.size();
  for (uint32_t i = 0; i < states.size(); ++i) {
    if (states[i].blend) order.push_back(i);
  }
  std::stable_sort(order.begin() + static_cast<std::ptrdiff_t>(opaque), order.end(), [&](uint32_t a, uint32_t b) {
    const glm::vec3 da = centers[a] - camera, db = centers[b] - camera;
    return glm::dot(da, da) > glm::dot(db, db);
  });
}

}  // namespace skinview::render
