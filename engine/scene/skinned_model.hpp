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
#include "engine/scene/material.hpp"

namespace skinview::scene {

inline constexpr uint32_t kMaxInfluences = 4;
// Vertex joints are 16-bit palette indices.
inline constexpr size_t kMaxPaletteSize = 65536;

struct SkinnedVertex {
  glm::vec3 position{0.0f};  // bind pose, model space
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 texcoord{0.0f};
  glm::vec4 color{1.0f};  // linear RGBA multiplier (glTF COLOR_0)
  // Indices into SkinnedModel::palette, or bone indices when the palette is
  // empty (native models).
  std::array<uint16_t, kMaxInfluences> joints{};
  std::array<float, kMaxInfluences> weights{};    // used as given; unused slots 0
};

struct SkinnedMesh {
  std::vector<SkinnedVertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise front faces
  // Draw ranges with materials (see Submesh); empty: one range, default look.
  std::vector<Submesh> submeshes;
};

// One skinning matrix source: palette matrix = model(bone) * inverseBind.
// Imported models need this indirection: a glTF node can be a joint of two
// skins with different inverse binds, and a rigid (unskinned) mesh node
// contributes an entry with the identity inverse bind.
struct PaletteJoint {
  uint32_t bone = 0;
  glm::mat4 inverseBind{1.0f};
};

struct SkinnedModel {
  std::string name;
  anim::RawSkeleton skeleton;
  SkinnedMesh mesh;
  std::vector<anim::RawAnimation> animations;
  // Empty: one entry per bone, with the skeleton's inverse binds (native
  // models). Otherwise vertex joints index this list.
  std::vector<PaletteJoint> palette;
  MaterialLibrary materials;
  // What an importer changed or ignored, one line each, already phrased for
  // the user ("CesiumMan.gltf: 210 vertices had weights not summing to 1;
  // renormalised"). Printed once per load by the commands.
  std::vector<std::string> importNotes;
  // Vertices whose weights the importer renormalised to sum to 1 (a load
  // with keepWeights leaves them as the file has them): a caller can say how
  // to keep them in its own terms.
  size_t renormalisedVertices = 0;
};

}  // namespace skinview::scene
