#pragma once
// A static triangle mesh in host memory: what the first renderer draws.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace skinview::scene {

// The vertex layout of shaders/mesh.vert (location 0 position, 1 normal).
struct MeshVertex {
  glm::vec3 position;  // object space, metres by convention
  glm::vec3 normal;    // object space, unit length
};
static_assert(sizeof(MeshVertex) == 24);

struct Bounds {
  glm::vec3 min{0.0f};
  glm::vec3 max{0.0f};
  glm::vec3 center() const { return 0.5f * (min + max); }
  float radius() const { return 0.5f * glm::length(max - min); }  // of the enclosing sphere about center()
};

struct Mesh {
  std::vector<MeshVertex> vertices;
  std::vector<uint32_t> indices;  // triangle list, counter-clockwise front faces seen from outside

  Bounds bounds() const;
};

}  // namespace skinview::scene
