#pragma once
// Internal to the glTF importer: the state one import shares between its
// steps (scene, meshes, materials, animations) and the one error type they
// throw. Nothing here escapes parseGltfModel: GltfError becomes a Result error
// there, prefixed with the file name.
#include <cstdint>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <tiny_gltf.h>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/skinned_model.hpp"
#include "engine/util/text_file.hpp"

namespace skinview::model::gltf {

// A fault in the file; the message names the glTF element ("accessors[3]:
// ...") but not the file (parseGltfModel adds it).
struct GltfError : std::runtime_error {
  explicit GltfError(const std::string& message, ErrorKind kind_ = ErrorKind::Failed)
      : std::runtime_error(message), kind(kind_) {}
  ErrorKind kind;
};

[[noreturn]] inline void fail(const std::string& message) { throw GltfError(message); }
// A file the options refuse to read (outside the model's folder without
// allowExternalFiles): ErrorKind::NotPermitted, so that a caller can say how
// to allow it.
[[noreturn]] inline void refuse(const std::string& message) { throw GltfError(message, ErrorKind::NotPermitted); }

struct ImportContext {
  const tinygltf::Model& gltf;
  GltfLoadOptions options;
  const GltfLimits& limits;  // options.limits, for short
  scene::SkinnedModel& out;
  // glTF node index -> bone index, for nodes in the imported scene and the
  // joints (with their trees) that its skins name outside it.
  std::vector<int32_t> boneOfNode;
  // Whether node n is in the scene (drawn): false for the trees imported only
  // because a skin's joints lie in them.
  std::vector<bool> inScene;
  // Once-per-file notes (a set so each message appears once).
  std::set<std::string> noted;
  // Budgets over the whole import: components decoded by all accessor reads
  // (GltfLimits::maxDecodedComponents; an accessor may be read many times),
  // and animation keys (maxAnimationKeys).
  uint64_t decodedComponents = 0;
  uint64_t animationKeys = 0;
  // glTF node index -> its morph set in out.morphs (nodes whose mesh has
  // morph targets), for the animations' weights channels.
  std::map<int, uint32_t> morphSetOfNode;
  // Compressed data (gltf_compression.hpp). EXT_meshopt_compression fallback
  // buffers by index, with their declared byteLength (tinygltf holds one
  // placeholder byte for each); the placeholder buffer view; buffer views decoded from meshopt, by index,
  // decoded on first use; accessors filled from KHR_draco_mesh_compression,
  // by index, as tightly packed elements of the accessor's own type and
  // componentType; and the bytes both decoders have produced
  // (GltfLimits::maxDecompressedBytes).
  std::map<int, uint64_t> fallbackBuffers;
  int placeholderView = -1;  // the buffer view patchCompressedJson added, or -1
  std::map<int, std::vector<unsigned char>> meshoptViews;
  std::map<int, std::vector<unsigned char>> dracoAccessors;
  uint64_t decompressedBytes = 0;
  // The decoded images (gltf.images, writable), from which importMaterials
  // moves an image's pixels into the one texture left to use them instead of
  // copying them; null: they are copied.
  std::vector<tinygltf::Image>* takeableImages = nullptr;

  void note(const std::string& message) {
    if (noted.insert(message).second) out.importNotes.push_back(message);
  }
  // The bone of glTF node `node`; `where` names the referring element.
  uint32_t boneFor(int node, const std::string& where) const;
};

// "nodes[3]", "accessors[12]" and the like.
inline std::string element(const char* array, size_t index) {
  return std::string(array) + "[" + std::to_string(index) + "]";
}

// "268435456 bytes (256 MiB)", "1073741824 bytes (1 GiB)": a size for limit
// messages, the unit spelled by formatByteCount as every other cap's is.
inline std::string bytesText(uint64_t bytes) {
  std::string s = std::to_string(bytes) + " bytes";
  if (bytes >= (1u << 20) && bytes % (1u << 20) == 0) s += " (" + formatByteCount(bytes) + ")";
  return s;
}

// Refuses a name longer than GltfLimits::maxNameBytes; `where` is the element
// ("nodes[3]").
inline void checkName(const ImportContext& ctx, const std::string& name, const std::string& where) {
  if (name.size() > ctx.limits.maxNameBytes) {
    fail(where + ".name: " + std::to_string(name.size()) + " bytes is over the limit of " +
         std::to_string(ctx.limits.maxNameBytes) + " bytes for names");
  }
}

// The morph targets of one mesh instance (node `nodeIndex`), gathered
// primitive by primitive as the mesh importer appends their vertices
// (gltf_morph.cpp): target names from mesh.extras.targetNames, default
// weights from node.weights, else mesh.weights, else 0. Every primitive must
// have the mesh's target count (glTF 2.0, 3.7.2.2).
class MorphSetBuilder {
 public:
  MorphSetBuilder(ImportContext& ctx, size_t nodeIndex);
  // After primitive `prim`'s `vertexCount` vertices were appended to the
  // mesh; `where` names the primitive.
  void addPrimitive(const tinygltf::Primitive& prim, size_t vertexCount, const std::string& where);
  // Adds the set to ctx.out.morphs (when the mesh has targets and vertices).
  void finish();

 private:
  ImportContext& ctx_;
  size_t node_;
  size_t targetCount_ = 0;
  scene::MorphSet set_;
  std::vector<bool> hasPositions_, hasNormals_;
};

// Steps of the import, in the order loadGltfModel runs them.
void importSkeleton(ImportContext& ctx);    // nodes -> bones (fills boneOfNode)
void importMaterials(ImportContext& ctx);   // materials, textures, images
void importMeshes(ImportContext& ctx);      // mesh nodes -> vertices, submeshes, palette
void importAnimations(ImportContext& ctx);  // animations -> raw tracks

}  // namespace skinview::model::gltf
