#pragma once
// A static triangle mesh in host memory: what the first renderer draws.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/material.hpp"

namespace skinview::scene {

// The vertex layout of shaders/mesh.vert (location 0 position, 1 normal,
// 2 texcoord, 3 colour).
struct MeshVertex {
  glm::vec3 position;                    // object space, metres by convention
  glm::vec3 normal;                      // object space, unit length
  glm::vec2 texcoord{0.0f};              // glTF convention: (0, 0) is the image's first texel
  glm::vec4 color{1.0f};                 // linear RGBA multiplier (glTF COLOR_0), white by default
};
static_assert(sizeof(MeshVertex) == 48);
static_assert(offsetof(MeshVertex, texcoord) == 24);
static_assert(offsetof(MeshVertex, color) == 32);

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }  // of the enclosing sphere about center()
};

struct Mesh {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise front faces seen from outside
  // Draw ranges with their materials. Empty: the whole index list in the
  // default look. Otherwise the ranges cover the index list.
  std::vector<Submesh> submeshes;
  // Shared, immutable: a posed copy of a mesh per frame must not copy textures.
  // May be null when no submesh names a material.
  std::shared_ptr<const MaterialLibrary> materials;

  Bounds bounds() const;
};

}  // namespace skinview::scene
