#include "engine/render/material_pipelines.hpp"

#include <algorithm>

#include "shaders/shared/material_constants.h"

namespace skinview::render {
namespace {

bool blends(uint32_t flags) { return (flags & shared::MATERIAL_ALPHA_BLEND) != 0u; }

}  // namespace

gpu::GraphicsPipelineDesc materialPipelineDesc(gpu::GraphicsPipelineDesc base, uint32_t flags) {
  if ((flags & shared::MATERIAL_DOUBLE_SIDED) != 0u) base.cullMode = VK_CULL_MODE_NONE;
  if (blends(flags)) {
    base.alphaBlend = true;
    base.depthWrite = false;
  }
  base.fragmentConstants.assign(shared::MATERIAL_FLAGS_CONSTANT_ID + 1, 0u);
  base.fragmentConstants[shared::MATERIAL_FLAGS_CONSTANT_ID] = flags;
  return base;
}

MaterialPipelines MaterialPipelines::create(const gpu::Device& device, const gpu::GraphicsPipelineDesc& base,
                                            std::vector<uint32_t> flags, std::vector<glm::vec3> centers) {
  MaterialPipelines p;
  std::vector<uint32_t> made;  // the flags of pipelines_[k]
  for (const uint32_t f : flags) {
    auto it = std::find(made.begin(), made.end(), f);
    if (it == made.end()) {
      p.pipelines_.push_back(gpu::createGraphicsPipeline(device, materialPipelineDesc(base, f)));
      made.push_back(f);
      it = made.end() - 1;
    }
    p.pipelineOf_.push_back(static_cast<uint32_t>(it - made.begin()));
  }
  p.flags_ = std::move(flags);
  p.centers_ = std::move(centers);
  for (uint32_t i = 0; i < p.flags_.size(); ++i) {
    if (!blends(p.flags_[i])) p.order_.push_back(i);
  }
  for (uint32_t i = 0; i < p.flags_.size(); ++i) {
    if (blends(p.flags_[i])) p.order_.push_back(i);
  }
  return p;
}

void MaterialPipelines::sortFor(const glm::vec3& camera) {
  // The BLEND draws are the tail of order_ (create put them there).
  const auto firstBlend = std::find_if(order_.begin(), order_.end(), [&](uint32_t i) { return blends(flags_[i]); });
  std::stable_sort(firstBlend, order_.end(), [&](uint32_t a, uint32_t b) {
    const glm::vec3 da = centers_[a] - camera, db = centers_[b] - camera;
    return glm::dot(da, da) > glm::dot(db, db);
  });
}

}  // namespace skinview::render
