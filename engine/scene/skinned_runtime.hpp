#pragma once
// The runtime form of a SkinnedModel: validated skeleton and animations, and
// the vertex data split into the spans the skinning jobs take.
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/anim/animation.hpp"
#include "engine/anim/skeleton.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/skinned_model.hpp"
#include "engine/skin/skinning.hpp"
#include "engine/util/result.hpp"

namespace skinview::scene {

struct SkinnedRuntime {
  anim::Skeleton skeleton;
  std::vector<anim::Animation> animations;
  std::vector<glm::vec3> positions;  // bind pose
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> texcoords;
  std::vector<uint16_t> joints;      // kMaxInfluences per vertex
  std::vector<float> weights;        // kMaxInfluences per vertex
  std::vector<uint32_t> indices;

  skin::SkinningInput skinningInput() const;
  size_t vertexCount() const { return positions.size(); }
};

// Validates everything (skeleton, animations, influences, indices < vertex
// count, a triangle list) and builds the runtime form. The message names the
// model element at fault.
Result<SkinnedRuntime> buildSkinnedRuntime(const SkinnedModel& model);

struct PosedMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

// The mesh skinned by the double-precision reference skinner: at `time`
// seconds of animation `animation` (clamped to its keys), or in the bind pose
// when `animation` is empty.
Result<PosedMesh> poseReference(const SkinnedRuntime& runtime, std::optional<size_t> animation, float time);

// The palette (model-space pose * inverse bind) at `time` of `animation`, or
// of the bind pose.
Result<std::vector<glm::mat4>> samplePalette(const SkinnedRuntime& runtime, std::optional<size_t> animation,
                                             float time);

// A posed mesh as a static mesh for the renderer (indices from `runtime`).
Mesh toStaticMesh(const SkinnedRuntime& runtime, const PosedMesh& posed);

// Bounds of the mesh over a whole animation (sampled `samples` times, ends
// included), or of the bind pose; for framing a camera that never loses the model.
Result<Bounds> animationBounds(const SkinnedRuntime& runtime, std::optional<size_t> animation, uint32_t samples = 32);

}  // namespace skinview::scene
