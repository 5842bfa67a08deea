#pragma once
// glTF 2.0 import (.gltf with embedded or external buffers, and .glb) through
// tinygltf, into the engine's raw SkinnedModel. docs/gltf-import.md describes
// the mapping; in short:
//
// - Every node of the scene (the default scene, else scene 0, else every root
//   node) becomes a bone, parents first, named by the node's name ("node N"
//   when it has none; a repeated name gets " #N" appended). TRS or matrix
//   transforms become the bone's local bind transform (a matrix is decomposed;
//   one with shear is refused).
// - Every TRIANGLES primitive of every mesh node is appended to one mesh, each
//   primitive one Submesh with its material. TRIANGLE_STRIP and TRIANGLE_FAN
//   are converted to lists; POINTS and LINES primitives are skipped with a note.
// - Skinned primitives (the node has a skin, the primitive JOINTS_0 and
//   WEIGHTS_0): vertices stay in the skin's space (the mesh node's own
//   transform is ignored, as glTF requires) and their joints index palette
//   entries (joint node, inverse bind). Unskinned primitives follow their node
//   rigidly (one palette entry: node, identity). Skinned vertices whose
//   weights are all zero follow the mesh node the same way.
// - Influences: at most 8 (JOINTS_0/1, WEIGHTS_0/1); the four largest are
//   kept. Weights are renormalised to sum to 1 unless keepWeights is set.
//   Both are counted and reported in SkinnedModel::importNotes.
// - Animations: all of them; translation, rotation and scale channels on any
//   node; LINEAR, STEP, CUBICSPLINE. Morph-target weight channels are noted
//   and ignored.
// - Materials: baseColorFactor and baseColorTexture (PNG or JPEG, embedded or
//   file) with its sampler; an image that cannot be loaded leaves the factor
//   alone and a note.
//
// Errors name the file and the glTF element ("CesiumMan.gltf: accessors[3]:
// ..."), and never crash: every index, offset, stride and count is checked
// before use.
#include <cstdint>
#include <filesystem>
#include <string_view>

#include "engine/scene/skinned_model.hpp"
#include "engine/util/result.hpp"

namespace skinview::model {

inline constexpr std::string_view kGltfExtension = ".gltf";
inline constexpr std::string_view kGlbExtension = ".glb";

struct GltfLoadOptions {
  bool keepWeights = false;  // keep weights whose sum is not 1 as they are
};

// Loads a .gltf or .glb file (chosen by content: a .glb starts with "glTF").
// The result has passed scene::buildSkinnedRuntime.
Result<scene::SkinnedModel> loadGltfModel(const std::filesystem::path& path, const GltfLoadOptions& options = {});

}  // namespace skinview::model
