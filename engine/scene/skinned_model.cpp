#include "engine/scene/skinned_model.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace skinview::scene {

void SkinnedMesh::addVertex(const SkinnedVertex& vertex, std::span<const uint16_t> vertexJoints,
                            std::span<const float> vertexWeights) {
  if (vertexJoints.size() != vertexWeights.size() || vertexJoints.size() > influences) {
    throw std::invalid_argument("SkinnedMesh::addVertex: " + std::to_string(vertexJoints.size()) + " joints and " +
                                std::to_string(vertexWeights.size()) + " weights for " + std::to_string(influences) +
                                " slots");
  }
  vertices.push_back(vertex);
  joints.insert(joints.end(), vertexJoints.begin(), vertexJoints.end());
  weights.insert(weights.end(), vertexWeights.begin(), vertexWeights.end());
  joints.resize(vertices.size() * influences, 0);
  weights.resize(vertices.size() * influences, 0.0f);
}

void SkinnedMesh::setInfluenceSlots(uint32_t slots) {
  if (slots == 0) throw std::invalid_argument("SkinnedMesh::setInfluenceSlots: a vertex has at least one slot");
  if (slots == influences) return;
  const size_t n = vertices.size();
  std::vector<uint16_t> j(n * slots, 0);
  std::vector<float> w(n * slots, 0.0f);
  for (size_t v = 0; v < n; ++v) {
    for (uint32_t k = 0; k < influences; ++k) {
      const size_t from = v * influences + k;
      if (k < slots) {
        j[v * slots + k] = joints[from];
        w[v * slots + k] = weights[from];
      } else if (joints[from] != 0 || weights[from] != 0.0f) {
        throw std::invalid_argument("SkinnedMesh::setInfluenceSlots: vertex " + std::to_string(v) + " uses slot " +
                                    std::to_string(k) + " of the " + std::to_string(slots) + " kept");
      }
    }
  }
  joints = std::move(j);
  weights = std::move(w);
  influences = slots;
}

}  // namespace skinview::scene
