#include "engine/model/obj_writer.hpp"


#include <iterator>

#include <fmt/format.h>
#include "engine/util/text_file.hpp"

namespace skinview::model {

Result<std::string> formatObj(const ObjMeshView& mesh, std::string_view comment) {
  const size_t count = mesh.positions.size();
  if (!mesh.normals.empty() && mesh.normals.size() != count) {
    return makeError(fmt::format("OBJ mesh: {} normals for {} positions", mesh.normals.size(), count));
  }
  if (!mesh.texcoords.empty() && mesh.texcoords.size() != count) {
    return makeError(fmt::format("OBJ mesh: {} texture coordinates for {} positions", mesh.texcoords.size(), count));
  }
  if (mesh.indices.size() % 3 != 0) {
    return makeError(fmt::format("OBJ mesh: {} indices is not a whole number of triangles", mesh.indices.size()));
  }
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= count) {
      return makeError(fmt::format("OBJ mesh: index {} (triangle {}) is {}, out of range for {} vertices", i, i / 3,
                                   mesh.indices[i], count));
    }
  }

  std::string out;
  out.reserve(count * 96 + mesh.indices.size() * 12 + comment.size() + 64);
  auto sink = std::back_inserter(out);
  while (!comment.empty()) {
    const size_t end = comment.find('\n');
    fmt::format_to(sink, "# {}\n", comment.substr(0, end));
    comment = end == std::string_view::npos ? std::string_view{} : comment.substr(end + 1);
  }
  // %.9g prints every float exactly enough to read it back bit for bit; the
  // values are widened to double explicitly (the format takes doubles).
  auto d = [](float v) { return static_cast<double>(v); };
  for (const glm::vec3& p : mesh.positions) fmt::format_to(sink, "v {:.9g} {:.9g} {:.9g}\n", d(p.x), d(p.y), d(p.z));
  for (const glm::vec2& t : mesh.texcoords) fmt::format_to(sink, "vt {:.9g} {:.9g}\n", d(t.x), d(t.y));
  for (const glm::vec3& n : mesh.normals) fmt::format_to(sink, "vn {:.9g} {:.9g} {:.9g}\n", d(n.x), d(n.y), d(n.z));

  const bool hasT = !mesh.texcoords.empty();
  const bool hasN = !mesh.normals.empty();
  auto corner = [&](uint32_t index) {
    const uint64_t k = uint64_t{index} + 1;  // OBJ indices are 1-based
    if (hasT && hasN) {
      fmt::format_to(sink, " {}/{}/{}", k, k, k);
    } else if (hasN) {
      fmt::format_to(sink, " {}//{}", k, k);
    } else if (hasT) {
      fmt::format_to(sink, " {}/{}", k, k);
    } else {
      fmt::format_to(sink, " {}", k);
    }
  };
  for (size_t i = 0; i < mesh.indices.size(); i += 3) {
    out += 'f';
    corner(mesh.indices[i]);
    corner(mesh.indices[i + 1]);
    corner(mesh.indices[i + 2]);
    out += '\n';
  }
  return out;
}

Result<void> writeObj(const std::filesystem::path& path, const ObjMeshView& mesh, std::string_view comment) {
  Result<std::string> text = formatObj(mesh, comment);
  if (!text) return makeError(path.string() + ": " + text.error());
  return writeTextFile(path, *text);
}

}  // namespace skinview::model
