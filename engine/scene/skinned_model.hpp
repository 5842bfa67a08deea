#pragma once
// SkinnedModel: everything a skinned model needs, in the raw (editable,
// importable) form: the mesh with up to four influences per vertex, the bone
// hierarchy and the animations. Loaders produce it; the runtime is built from
// it with buildSkinnedRuntime (skinned_runtime.hpp).
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/anim/animation.hpp"
#include "engine/anim/skeleton.hpp"

namespace skinview::scene {

inline constexpr uint32_t kMaxInfluences = 4;

struct SkinnedVertex {
  glm::vec3 position{0.0f};  // bind pose, model space
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 texcoord{0.0f};
  std::array<uint16_t, kMaxInfluences> joints{};  // bone indices
  std::array<float, kMaxInfluences> weights{};    // used as given; unused slots 0
};

struct SkinnedMesh {
  std::vector<SkinnedVertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise front faces
};

struct SkinnedModel {
  std::string name;
  anim::RawSkeleton skeleton;
  SkinnedMesh mesh;
  std::vector<anim::RawAnimation> animations;
};

}  // namespace skinview::scene
