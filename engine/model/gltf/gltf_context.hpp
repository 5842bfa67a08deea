#pragma once
// Internal to the glTF importer: the state one import shares between its
// steps (scene, meshes, materials, animations) and the one error type they
// throw. Nothing here escapes loadGltfModel: GltfError becomes a Result error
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

namespace skinview::model::gltf {

// A fault in the file; the message names the glTF element ("accessors[3]:
// ...") but not the file (loadGltfModel adds it).
struct GltfError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

[[noreturn]] inline void fail(const std::string& message) { throw GltfError(message); }

// Size bounds that keep a hostile file from making us allocate without limit:
// a sparse accessor or a strip needs no buffer bytes per element.
struct GltfLimits {
  uint64_t maxAccessorElements = 1u << 24;
  uint64_t maxVertices = 1u << 24;
  uint64_t maxIndices = 1u << 26;
  uint32_t maxTextureTexels = 1u << 26;  // 8192 x 8192
};

struct ImportContext {
  const tinygltf::Model& gltf;
  GltfLoadOptions options;
  GltfLimits limits;
  scene::SkinnedModel& out;
  // glTF node index -> bone index, for nodes in the imported scene.
  std::vector<int32_t> boneOfNode;
  // Once-per-file notes (a set so each message appears once).
  std::set<std::string> noted;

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

// Steps of the import, in the order loadGltfModel runs them.
void importSkeleton(ImportContext& ctx);    // nodes -> bones (fills boneOfNode)
void importMaterials(ImportContext& ctx);   // materials, textures, images
void importMeshes(ImportContext& ctx);      // mesh nodes -> vertices, submeshes, palette
void importAnimations(ImportContext& ctx);  // animations -> raw tracks

}  // namespace skinview::model::gltf
