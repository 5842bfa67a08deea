#pragma once
// SkinnedModel: everything a skinned model needs, in the raw (editable,
// importable) form: the mesh with its influences per vertex, the bone
// hierarchy and the animations. Loaders produce it; the runtime is built from
// it with buildSkinnedRuntime (skinned_runtime.hpp).
#include <array>
#include <cstdint>
#include <initializer_list>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/anim/animation.hpp"
#include "engine/anim/skeleton.hpp"
#include "engine/scene/material.hpp"
#include "engine/scene/morph.hpp"

namespace skinview::scene {

// The most influences (joint, weight pairs) a vertex keeps: importers keep
// every influence a file gives up to this many, and above it the largest ones
// with a note (a bound on the memory one bad vertex can make every vertex
// take). The CPU skinners take any count; a vs_1_1 shader blends at most eight
// (scene::limitInfluences makes a runtime such a shader can take).
inline constexpr uint32_t kMaxInfluences = 32;
// Vertex joints are 16-bit palette indices.
inline constexpr size_t kMaxPaletteSize = 65536;

// A vertex's attributes; its influences are in SkinnedMesh::joints/weights.
struct SkinnedVertex {
  glm::vec3 position{0.0f};  // bind pose, model space
  glm::vec3 normal{0.0f, 1.0f, 0.0f};
  glm::vec2 texcoord{0.0f};
  glm::vec4 color{1.0f};  // linear RGBA multiplier (glTF COLOR_0)
};

struct SkinnedMesh {
  std::vector<SkinnedVertex> vertices;
  // The influences, `influences` slots per vertex, vertex after vertex:
  // vertex v's are joints/weights[v * influences, (v + 1) * influences).
  // Joints index SkinnedModel::palette, or bones when the palette is empty
  // (native models). Weights are used as given; a vertex with fewer
  // influences fills its other slots with joint 0 and weight 0.
  uint32_t influences = 4;
  std::vector<uint16_t> joints;
  std::vector<float> weights;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise front faces
  // Draw ranges with materials (see Submesh); empty: one range, default look.
  std::vector<Submesh> submeshes;

  // Appends `vertex` with these influences (as many joints as weights, at
  // most `influences`; the other slots are left empty). std::invalid_argument
  // when they do not fit: a caller error, not a file's.
  void addVertex(const SkinnedVertex& vertex, std::span<const uint16_t> vertexJoints,
                 std::span<const float> vertexWeights);
  void addVertex(const SkinnedVertex& vertex, std::initializer_list<uint16_t> vertexJoints,
                 std::initializer_list<float> vertexWeights) {
    addVertex(vertex, std::span<const uint16_t>(vertexJoints.begin(), vertexJoints.size()),
              std::span<const float>(vertexWeights.begin(), vertexWeights.size()));
  }
  std::span<uint16_t> jointsOf(size_t v) { return {joints.data() + v * influences, influences}; }
  std::span<const uint16_t> jointsOf(size_t v) const { return {joints.data() + v * influences, influences}; }
  std::span<float> weightsOf(size_t v) { return {weights.data() + v * influences, influences}; }
  std::span<const float> weightsOf(size_t v) const { return {weights.data() + v * influences, influences}; }
  // Lays the influences out with `slots` per vertex (at least 1): added
  // slots are empty; slots removed must be empty (joint 0, weight 0), else
  // std::invalid_argument. Linear in the influences.
  void setInfluenceSlots(uint32_t slots);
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
  // Morph targets, each set over its own range of mesh vertices, applied to
  // the bind pose before skinning; animations drive their weights
  // (anim::MorphTrack::set indexes this list).
  std::vector<MorphSet> morphs;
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
