#pragma once
// The weights heat map: a model whose look shows how strongly each vertex
// follows one bone. The weight rides in the texture coordinate, (w, 0.5),
// over a 256x1 colour ramp, so that both the lit mesh renderer and any
// vs_1_1 shader that passes a texture coordinate through (oT0) draw it, and
// the ramp is looked up per pixel rather than blended per vertex. The
// weights are the vertices' own, so the map follows the mesh as it animates.
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"

namespace skinview::scene {

// A bone by name (exact) or by index; the message lists the bones (names
// with indices, the first 40) when there is no such bone.
Result<uint32_t> findBoneArgument(const anim::Skeleton& skeleton, const std::string& nameOrIndex);

// Per vertex, the summed weight of the influences whose palette entry is
// `bone` (0 when none is), in [0, 1] for normalised weights.
std::vector<float> boneWeights(const SkinnedRuntime& runtime, uint32_t bone);

// The display colour of weight w (clamped to [0, 1]): dark blue at 0, through
// cyan, green and yellow, to red at 1.
glm::vec3 heatColor(float w);

// `runtime` with texcoords (w, 0.5), white vertex colours, and every submesh
// drawn with the one material of a new library: the heat ramp texture
// (linear, clamped, no mipmaps), factor 1.
SkinnedRuntime weightHeatMapRuntime(const SkinnedRuntime& runtime, uint32_t bone);

}  // namespace skinview::scene
