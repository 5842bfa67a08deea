#include "engine/scene/morph.hpp"

#include <algorithm>
#include <cmath>

namespace skinview::scene {
namespace {

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

Result<void> checkSizes(std::span<const MorphSet> sets, std::span<const float> weights,
                        std::span<const glm::vec3> bindPositions, std::span<const glm::vec3> bindNormals,
                        std::span<glm::vec3> outPositions, std::span<glm::vec3> outNormals) {
  size_t targets = 0;  // counted, not morphWeightOffsets: this runs every frame and allocates nothing
  for (const MorphSet& set : sets) targets += set.targets.size();
  if (weights.size() != targets) {
    return makeError("morphing: " + std::to_string(weights.size()) + " weights for " + std::to_string(targets) +
                     " targets");
  }
  if (outPositions.size() != bindPositions.size() || outNormals.size() != bindNormals.size() ||
      (!bindNormals.empty() && bindNormals.size() != bindPositions.size())) {
    return makeError("morphing: the output is not sized like the bind pose");
  }
  for (const MorphSet& set : sets) {
    if (size_t{set.firstVertex} + set.vertexCount > bindPositions.size()) {
      return makeError("morphing: morph set '" + set.name + "' is outside the mesh");
    }
  }
  return {};
}

template <typename Real>
Result<void> morph(std::span<const MorphSet> sets, std::span<const float> weights,
                   std::span<const glm::vec3> bindPositions, std::span<const glm::vec3> bindNormals,
                   std::span<glm::vec3> outPositions, std::span<glm::vec3> outNormals) {
  if (auto ok = checkSizes(sets, weights, bindPositions, bindNormals, outPositions, outNormals); !ok) return ok;
  std::copy(bindPositions.begin(), bindPositions.end(), outPositions.begin());
  std::copy(bindNormals.begin(), bindNormals.end(), outNormals.begin());
  using Vec = glm::vec<3, Real>;
  std::vector<Vec> sumP, sumN;
  size_t w = 0;
  for (const MorphSet& set : sets) {
    const size_t first = set.firstVertex, n = set.vertexCount;
    const bool normals = !outNormals.empty();
    if constexpr (std::is_same_v<Real, double>) {
      sumP.assign(n, Vec(0.0));
      if (normals) sumN.assign(n, Vec(0.0));
    }
    for (size_t t = 0; t < set.targets.size(); ++t) {
      const Real weight = static_cast<Real>(weights[w + t]);
      if (weight == Real(0)) continue;
      const MorphTarget& target = set.targets[t];
      if constexpr (std::is_same_v<Real, double>) {
        for (size_t v = 0; v < target.positions.size(); ++v) sumP[v] += weight * Vec(target.positions[v]);
        if (normals) {
          for (size_t v = 0; v < target.normals.size(); ++v) sumN[v] += weight * Vec(target.normals[v]);
        }
      } else {
        glm::vec3* p = outPositions.data() + first;
        for (size_t v = 0; v < target.positions.size(); ++v) p[v] += weight * target.positions[v];
        if (normals) {
          glm::vec3* nrm = outNormals.data() + first;
          for (size_t v = 0; v < target.normals.size(); ++v) nrm[v] += weight * target.normals[v];
        }
      }
    }
    if constexpr (std::is_same_v<Real, double>) {
      for (size_t v = 0; v < n; ++v) outPositions[first + v] = glm::vec3(glm::dvec3(bindPositions[first + v]) + sumP[v]);
      if (normals) {
        for (size_t v = 0; v < n; ++v) outNormals[first + v] = glm::vec3(glm::dvec3(bindNormals[first + v]) + sumN[v]);
      }
    }
    w += set.targets.size();
  }
  return {};
}

}  // namespace

Result<void> validateMorphSets(std::span<const MorphSet> sets, size_t vertexCount) {
  std::vector<std::pair<uint32_t, uint32_t>> ranges;  // first, end
  for (size_t s = 0; s < sets.size(); ++s) {
    const MorphSet& set = sets[s];
    const std::string where = "morph set " + std::to_string(s) + " ('" + set.name + "')";
    if (size_t{set.firstVertex} + set.vertexCount > vertexCount) {
      return makeError(where + ": vertices " + std::to_string(set.firstVertex) + " to " +
                       std::to_string(size_t{set.firstVertex} + set.vertexCount) + " are outside the mesh of " +
                       std::to_string(vertexCount));
    }
    if (set.targets.size() > kMaxMorphTargets) {
      return makeError(where + ": " + std::to_string(set.targets.size()) + " targets; at most " +
                       std::to_string(kMaxMorphTargets) + " are supported");
    }
    if (set.weights.size() != set.targets.size()) {
      return makeError(where + ": " + std::to_string(set.weights.size()) + " default weights for " +
                       std::to_string(set.targets.size()) + " targets");
    }
    for (size_t t = 0; t < set.targets.size(); ++t) {
      const MorphTarget& target = set.targets[t];
      const std::string tw = where + ", target " + std::to_string(t) + " ('" + target.name + "')";
      if (!std::isfinite(set.weights[t])) return makeError(tw + ": the default weight is not finite");
      for (const auto* list : {&target.positions, &target.normals}) {
        const char* what = list == &target.positions ? "position" : "normal";
        if (!list->empty() && list->size() != set.vertexCount) {
          return makeError(tw + ": " + std::to_string(list->size()) + " " + what + " deltas for " +
                           std::to_string(set.vertexCount) + " vertices");
        }
        for (size_t v = 0; v < list->size(); ++v) {
          if (!finite((*list)[v])) {
            return makeError(tw + ": the " + what + " delta of vertex " + std::to_string(v) + " is not finite");
          }
        }
      }
    }
    if (set.vertexCount > 0) ranges.emplace_back(set.firstVertex, set.firstVertex + set.vertexCount);
  }
  std::sort(ranges.begin(), ranges.end());
  for (size_t i = 1; i < ranges.size(); ++i) {
    if (ranges[i].first < ranges[i - 1].second) {
      return makeError("morph sets overlap at vertex " + std::to_string(ranges[i].first));
    }
  }
  return {};
}

std::vector<uint32_t> morphWeightOffsets(std::span<const MorphSet> sets) {
  std::vector<uint32_t> offsets{0};
  for (const MorphSet& set : sets) offsets.push_back(offsets.back() + static_cast<uint32_t>(set.targets.size()));
  return offsets;
}

std::vector<float> defaultMorphWeights(std::span<const MorphSet> sets) {
  std::vector<float> weights;
  for (const MorphSet& set : sets) weights.insert(weights.end(), set.weights.begin(), set.weights.end());
  return weights;
}

Result<void> applyMorphs(std::span<const MorphSet> sets, std::span<const float> weights,
                         std::span<const glm::vec3> bindPositions, std::span<const glm::vec3> bindNormals,
                         std::span<glm::vec3> outPositions, std::span<glm::vec3> outNormals) {
  return morph<float>(sets, weights, bindPositions, bindNormals, outPositions, outNormals);
}

Result<void> applyMorphsReference(std::span<const MorphSet> sets, std::span<const float> weights,
                                  std::span<const glm::vec3> bindPositions, std::span<const glm::vec3> bindNormals,
                                  std::span<glm::vec3> outPositions, std::span<glm::vec3> outNormals) {
  return morph<double>(sets, weights, bindPositions, bindNormals, outPositions, outNormals);
}

}  // namespace skinview::scene
