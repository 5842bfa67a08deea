#pragma once
// Bone hierarchies: the raw form (as authored or imported, easy to edit) and
// the runtime form (arrays in parents-first order, ready for the pose jobs).
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/anim/transform.hpp"
#include "engine/util/result.hpp"

namespace skinview::anim {

inline constexpr uint32_t kMaxBones = 1024;

struct RawBone {
  std::string name;
  int32_t parent = -1;  // index of the parent in RawSkeleton::bones, -1 at a root
  Transform bind;       // local bind transform relative to the parent
  // Native-model geometry: an untransformed bone lies along its local +y axis
  // with this length (scene units); 0 for imported bones, whose ends are unknown.
  float length = 0.0f;
};

struct RawSkeleton {
  std::vector<RawBone> bones;  // parents first: bones[i].parent < i
  // Model-space inverse bind matrices as imported (glTF's inverseBindMatrices).
  // Empty: computed from the bind pose.
  std::vector<glm::mat4> inverseBind;
};

// The native convention: a child of a bone of length L sits at (0, L, 0) in the
// parent's local space, plus `offset` (parent's local space).
glm::vec3 nativeChildTranslation(float parentLength, const glm::vec3& offset);

// Checks: 1..kMaxBones bones; names non-empty and unique; every parent -1 or
// an index in range; parents listed before their children (a parent after its
// child is reported, and a cycle is reported as a cycle); finite, unit
// rotations; inverseBind empty or one per bone, finite. The message names the
// bone by index and name.
Result<void> validateSkeleton(const RawSkeleton& raw);

// The runtime skeleton. Arrays are indexed by bone, parents first.
struct Skeleton {
  std::vector<std::string> names;
  std::vector<int32_t> parents;
  std::vector<Transform> bindPose;       // local
  std::vector<float> lengths;
  std::vector<glm::mat4> inverseBind;    // model space

  uint32_t boneCount() const { return static_cast<uint32_t>(parents.size()); }
  std::optional<uint32_t> findBone(std::string_view name) const;
  bool hasScale() const;  // any bind-pose scale
};

// Validates `raw` and builds the runtime skeleton; inverse binds are taken
// from raw.inverseBind or computed as the inverse of the bind pose's model
// matrices.
Result<Skeleton> buildSkeleton(const RawSkeleton& raw);

}  // namespace skinview::anim
