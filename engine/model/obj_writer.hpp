#pragma once
// Wavefront OBJ output of a triangle mesh, for inspecting poses in other tools
// and for comparing them in tests. One OBJ vertex (v, and vt / vn when given)
// per input vertex, in input order: nothing is welded or reordered, so OBJ
// vertex k (1-based) is input vertex k - 1. Numbers are printed with %.9g,
// enough digits for every float to read back to the same value.
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include <glm/glm.hpp>

#include "engine/util/result.hpp"

namespace skinview::model {

// A mesh to write; the spans are borrowed for the call only.
struct ObjMeshView {
  std::span<const glm::vec3> positions;
  std::span<const glm::vec3> normals;    // empty, or one per position
  std::span<const glm::vec2> texcoords;  // empty, or one per position
  std::span<const uint32_t> indices;     // triangle list, indices < positions.size()
};

// The OBJ text. `comment` lines (split at '\n') go first, each after "# ".
// Faces are "f a/a/a ..." with texcoords and normals, "a//a" with normals
// only, "a/a" with texcoords only, "a" with neither. Fails, naming the
// element, on mismatched span sizes, an index count not a multiple of 3, or an
// index out of range.
Result<std::string> formatObj(const ObjMeshView& mesh, std::string_view comment = {});

// formatObj written to `path`; the message names the path.
Result<void> writeObj(const std::filesystem::path& path, const ObjMeshView& mesh, std::string_view comment = {});

}  // namespace skinview::model
