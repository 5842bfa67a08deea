#pragma once
// Small glTF documents built by the model tests (gltf_features_test.cpp,
// gltf_morph_test.cpp): loading one from a fresh folder, a triangle, a mesh
// node, the reference pose of the loaded model.
#include <filesystem>
#include <optional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "tests/model/gltf_test_support.hpp"

namespace skinview::testing::gltf {


// Writes the document as .gltf in a fresh folder and loads it.
inline Result<scene::SkinnedModel> load(const Builder& b, const model::GltfLoadOptions& options = {}) {
  const std::filesystem::path path = freshDir() / "doc.gltf";
  writeText(path, gltfText(b.doc, b.bin));
  return model::loadGltfModel(path, options);
}

// One triangle in the xy plane, three vertices.
inline const std::vector<glm::vec3> kTriangle = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};

inline void addMeshNode(Builder& b, Json primitive, Json node = Json::object()) {
  b.doc["meshes"].push_back({{"primitives", Json::array({primitive})}});
  node["mesh"] = b.doc["meshes"].size() - 1;
  b.doc["nodes"].push_back(node);
}

inline std::vector<glm::vec3> posedPositions(const scene::SkinnedModel& m, std::optional<size_t> anim = {}, float t = 0) {
  auto runtime = scene::buildSkinnedRuntime(m);
  EXPECT_TRUE(runtime) << runtime.error();
  if (!runtime) return {};
  auto posed = scene::poseReference(*runtime, anim, t);
  EXPECT_TRUE(posed) << posed.error();
  return posed ? posed->positions : std::vector<glm::vec3>{};
}

}  // namespace skinview::testing::gltf
