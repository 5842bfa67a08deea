#include "engine/scene/mesh.hpp"

#include <glm/common.hpp>

namespace skinview::scene {

const char* alphaModeName(AlphaMode mode) {
  switch (mode) {
    case AlphaMode::Opaque: return "OPAQUE";
    case AlphaMode::Mask: return "MASK";
    case AlphaMode::Blend: return "BLEND";
  }
  return "?";
}

Bounds Mesh::bounds() const {
  if (vertices.empty()) return {};
  Bounds b{vertices.front().position, vertices.front().position};
  for (const MeshVertex& v : vertices) {
    b.min = glm::min(b.min, v.position);
    b.max = glm::max(b.max, v.position);
  }
  return b;
}

}  // namespace skinview::scene
