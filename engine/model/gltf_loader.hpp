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
// - Influences: every JOINTS_n/WEIGHTS_n set, up to scene::kMaxInfluences
//   per vertex (the largest beyond). Weights are renormalised to sum to 1
//   unless keepWeights is set.
//   Both are counted and reported in SkinnedModel::importNotes.
// - Animations: all of them; translation, rotation and scale channels on any
//   node, and morph weights; LINEAR, STEP, CUBICSPLINE.
// - Morph targets: POSITION and NORMAL deltas of every mesh instance, applied
//   before skinning (scene::MorphSet).
// - Materials: base colour factor and texture (PNG or JPEG, embedded or file)
//   with its sampler and KHR_texture_transform, alpha modes, doubleSided,
//   KHR_materials_unlit, the emissive factor; an image that cannot be loaded
//   leaves the factor alone and a note.
// - Compressed meshes: EXT_meshopt_compression and KHR_draco_mesh_compression,
//   decoded with libmeshoptimizer and libdraco (KHR_mesh_quantization's
//   integer attributes read as any).
//
// Files: buffer and image URIs are RFC 3986 references (percent-escapes are
// decoded) that resolve only inside the model's own folder (after resolving
// "..", and symbolic links); anything else is refused unless
// GltfLoadOptions::allowExternalFiles is set. Data URIs and external files are
// size-capped before they are decoded or read (GltfLimits; docs/limits.md).
//
// Errors name the file and the glTF element ("CesiumMan.gltf: accessors[3]:
// ..."), and never crash: every index, offset, stride and count is checked
// before use, and every count a file claims is capped before it sizes an
// allocation or a loop.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string_view>

#include "engine/scene/skinned_model.hpp"
#include "engine/util/result.hpp"
#include "engine/util/worker_pool.hpp"

namespace skinview::model {

inline constexpr std::string_view kGltfExtension = ".gltf";
inline constexpr std::string_view kGlbExtension = ".glb";

// Size bounds that keep a hostile file from making us allocate or loop without
// limit (a sparse accessor, a strip or a reused accessor needs no buffer bytes
// per element). Each is documented, with its message, in docs/limits.md.
struct GltfLimits {
  uint64_t maxFileBytes = 1ull << 30;             // the .gltf/.glb itself: 1 GiB
  uint64_t maxExternalFileBytes = 1ull << 30;     // each external buffer or image file: 1 GiB
  uint64_t maxDataUriBytes = 256ull << 20;        // each data: URI, as text (base64): 256 MiB
  uint64_t maxResourceBytes = 2ull << 30;         // all external files and data URIs together: 2 GiB
  uint32_t maxJsonDepth = 64;                     // nesting of JSON arrays and objects
  uint64_t maxJsonValues = 1u << 24;              // values in the JSON: 16,777,216
  uint64_t maxAccessorElements = 1u << 24;        // one accessor's count: 16,777,216
  uint64_t maxAccessorComponents = 1u << 26;      // one accessor's count x components: 67,108,864
  uint64_t maxDecodedComponents = 1ull << 30;     // all accessor reads of one import together
  uint64_t maxVertices = 1u << 24;                // all primitives' POSITION counts together
  uint64_t maxIndices = 1u << 26;                 // triangle-list indices of the model
  uint64_t maxAnimations = 4096;
  uint64_t maxAnimationKeys = 1u << 24;           // key times over all channels of all animations
  uint32_t maxNameBytes = 1024;                   // node (bone), animation, material, image names
  uint32_t maxTextureTexels = 1u << 26;           // one image: 8192 x 8192
  uint64_t maxImageBytes = 1ull << 30;            // all decoded images' pixels together: 1 GiB
  uint64_t maxDecompressedBytes = 1ull << 30;     // all meshopt and draco output together: 1 GiB
};

struct GltfLoadOptions {
  bool keepWeights = false;         // keep weights whose sum is not 1 as they are
  bool allowExternalFiles = false;  // let URIs reach files outside the model's folder
  GltfLimits limits{};
  // Where the images are decoded, one per thread (not owned; null: on the
  // caller). The model is the same either way.
  WorkerPool* pool = nullptr;
};

// Parses a glTF already in memory: .gltf JSON text or .glb bytes (chosen by
// content: a .glb starts with "glTF"). External buffer and image URIs resolve
// against `baseDir` (the folder the model's file lies in) under the rules
// above. Every error message starts with `name` (usually the file path), note
// messages with its last path component. Never crashes or hangs, whatever the
// bytes. The result has passed scene::buildSkinnedRuntime.
Result<scene::SkinnedModel> parseGltfModel(std::span<const std::byte> bytes, const std::filesystem::path& baseDir,
                                           std::string_view name, const GltfLoadOptions& options = {});

// Reads a .gltf or .glb file (at most options.limits.maxFileBytes) and parses
// it with parseGltfModel, the folder of `path` as the base folder.
Result<scene::SkinnedModel> loadGltfModel(const std::filesystem::path& path, const GltfLoadOptions& options = {});

}  // namespace skinview::model
