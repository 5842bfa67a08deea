#pragma once
// DirectX .x import (text, binary, MSZIP-compressed; 32- or 64-bit floats)
// into the engine's raw SkinnedModel, as the glTF importer makes it.
// docs/x-import.md describes the mapping; in short:
//
// - Every Frame becomes a bone (parents first), its FrameTransformMatrix the
//   local bind transform. Meshes outside any frame hang from a root bone.
// - Meshes: n-gon faces triangulated as fans; MeshNormals (its own face list)
//   and the per-vertex MeshTextureCoords and MeshVertexColors; a vertex used
//   with two normals is split. MeshMaterialList and Material (faceColor,
//   TextureFilename) become submeshes and materials.
// - Skins: every SkinWeights (frame name, vertex indices, weights, the offset
//   matrix = inverse bind in the mesh's space) is a palette entry (frame,
//   offset); the mesh frame's own transform is ignored, as D3DX's skinned mesh
//   did. A mesh without SkinWeights follows its frame rigidly, and so do the
//   vertices no SkinWeights names. Vertices keep every influence up to
//   scene::kMaxInfluences, renormalised unless keepWeights (the glTF policy
//   and notes).
// - Animations: every AnimationSet, selectable by name or index; each
//   Animation targets a frame by reference ({Name}); AnimationKey types 0
//   (rotation, stored w x y z), 1 (scale), 2 (position), 4 (matrix, split
//   into the three); times are ticks of AnimTicksPerSecond (4800 when absent,
//   D3DX's default).
// - Conventions: D3D's left-handed coordinates and row vectors are mapped to
//   the engine's right-handed column vectors in one place (x_conventions.hpp):
//   z is mirrored, matrices transposed, face winding reversed.
// - Unknown templates and template declarations are skipped with one note
//   naming them.
//
// Errors name the file, the line (text) or byte offset (binary) and the
// template; every count is checked against the data present before it sizes
// anything, and the caps of x::XLimits bound the rest (docs/limits.md).
#include <filesystem>
#include <string>
#include <string_view>

#include "engine/model/x/x_document.hpp"
#include "engine/scene/skinned_model.hpp"
#include "engine/util/result.hpp"

namespace skinview::model {

inline constexpr std::string_view kXExtension = ".x";

struct XLoadOptions {
  bool keepWeights = false;         // keep weights whose sum is not 1 as they are
  bool allowExternalFiles = false;  // let TextureFilename reach outside the model's folder
  x::XLimits limits;
};

// Reads and imports the .x file at `path` (textures from its folder).
Result<scene::SkinnedModel> loadXModel(const std::filesystem::path& path, const XLoadOptions& options = {});

// Imports .x bytes; `name` starts every message, `folder` is where texture
// files are looked up (empty: textures are not loaded, with a note).
Result<scene::SkinnedModel> parseXModel(std::string_view bytes, const std::string& name,
                                        const std::filesystem::path& folder, const XLoadOptions& options = {});

}  // namespace skinview::model
