#pragma once
// Morph targets (glTF's blend shapes): per-vertex position and normal deltas
// blended by weights into the bind pose, which the skin then deforms (glTF
// 2.0, 3.7.2.2: morph first, then skin). Plain host data and jobs over spans;
// no Vulkan.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/util/result.hpp"

namespace skinview::scene {

// Targets of one set, at most (a bound on what one file can make every frame
// cost; glTF names none, and characters have tens to a few hundred).
inline constexpr uint32_t kMaxMorphTargets = 1024;

// One target's deltas, one per vertex of its set's range. An empty list: the
// target does not move that attribute.
struct MorphTarget {
  std::string name;  // glTF mesh.extras.targetNames, else "target N"
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

// The targets of one mesh instance (a glTF node with a morphed mesh): they
// move the vertices [firstVertex, firstVertex + vertexCount) of the model's
// mesh. `weights` are the instance's default weights, one per target (glTF
// node.weights, else mesh.weights, else 0): what a frame uses for a set no
// animation track drives.
struct MorphSet {
  std::string name;  // the node's name, for messages and `skinview info`
  uint32_t firstVertex = 0;
  uint32_t vertexCount = 0;
  std::vector<MorphTarget> targets;
  std::vector<float> weights;
};

// Checks the sets against a mesh of `vertexCount` vertices: each range inside
// it, no two overlapping; at most kMaxMorphTargets targets; every delta list
// empty or one per vertex of the range, finite; one finite default weight per
// target. The message names the set, the target and the vertex.
Result<void> validateMorphSets(std::span<const MorphSet> sets, size_t vertexCount);

// Where each set's weights start in the concatenation of every set's weights
// (set order), plus the total at the end: sets.size() + 1 entries.
std::vector<uint32_t> morphWeightOffsets(std::span<const MorphSet> sets);
// Every set's default weights, concatenated.
std::vector<float> defaultMorphWeights(std::span<const MorphSet> sets);

// The morphed bind pose: out = bind + sum_t weights[t] * delta_t over each
// set's range, the other vertices copied. `weights` are every set's,
// concatenated (morphWeightOffsets). Normals are not renormalised (the
// skinners do that, or, for a vs_1_1 shader, the shader does). `bindNormals`
// and `outNormals` may be empty together. Single precision, target by target
// (a loop the compiler vectorises); `out` may not alias `bind`. Fails on sizes
// that do not fit.
Result<void> applyMorphs(std::span<const MorphSet> sets, std::span<const float> weights,
                         std::span<const glm::vec3> bindPositions, std::span<const glm::vec3> bindNormals,
                         std::span<glm::vec3> outPositions, std::span<glm::vec3> outNormals);

// The same summed in double precision and rounded once: the reference the
// double-precision skinner starts from.
Result<void> applyMorphsReference(std::span<const MorphSet> sets, std::span<const float> weights,
                                  std::span<const glm::vec3> bindPositions, std::span<const glm::vec3> bindNormals,
                                  std::span<glm::vec3> outPositions, std::span<glm::vec3> outNormals);

}  // namespace skinview::scene
