// KHR_draco_mesh_compression (see gltf_compression.hpp): a primitive's
// compressed mesh decoded with libdraco into the packed elements of its
// accessors.
#include <draco/compression/decode.h>

#include <algorithm>
#include <cstring>
#include <limits>

#include "engine/model/gltf/gltf_accessor.hpp"
#include "engine/model/gltf/gltf_compression.hpp"

namespace skinview::model::gltf {
namespace {

const char* dracoTypeName(draco::DataType t) {
  switch (t) {
    case draco::DT_INT8: return "INT8";
    case draco::DT_UINT8: return "UINT8";
    case draco::DT_INT16: return "INT16";
    case draco::DT_UINT16: return "UINT16";
    case draco::DT_INT32: return "INT32";
    case draco::DT_UINT32: return "UINT32";
    case draco::DT_INT64: return "INT64";
    case draco::DT_UINT64: return "UINT64";
    case draco::DT_FLOAT32: return "FLOAT32";
    case draco::DT_FLOAT64: return "FLOAT64";
    case draco::DT_BOOL: return "BOOL";
    default: return "an unknown type";
  }
}

bool isFloatType(draco::DataType t) { return t == draco::DT_FLOAT32 || t == draco::DT_FLOAT64; }

// Each point's value of `att` as `components` values of T, packed. Integer
// accessors take only integer attributes (libdraco range-checks integer to
// integer conversions; a float to integer one could be undefined).
template <typename T>
std::vector<unsigned char> convertPoints(const draco::PointAttribute& att, uint32_t points, uint32_t components,
                                         const std::string& where) {
  if (std::numeric_limits<T>::is_integer && isFloatType(att.data_type())) {
    fail(where + ": the draco attribute holds " + dracoTypeName(att.data_type()) +
         " values, which an integer accessor cannot take");
  }
  std::vector<unsigned char> out(size_t{points} * components * sizeof(T));
  T value[16];
  for (uint32_t p = 0; p < points; ++p) {
    const draco::AttributeValueIndex v = att.mapped_index(draco::PointIndex(p));
    if (v.value() >= att.size() ||
        !att.ConvertValue<T>(v, static_cast<int8_t>(components), value)) {
      fail(where + ": point " + std::to_string(p) + "'s value does not convert from the draco attribute's " +
           dracoTypeName(att.data_type()) + " to the accessor's componentType");
    }
    std::memcpy(out.data() + size_t{p} * components * sizeof(T), value, components * sizeof(T));
  }
  return out;
}

std::vector<unsigned char> convertAttribute(const draco::PointAttribute& att, const tinygltf::Accessor& a,
                                            uint32_t points, const std::string& where) {
  const uint32_t components = componentCount(a.type);
  if (components == 0 || components > 16) fail(where + ": the accessor's type is not one draco data can fill");
  if (att.num_components() != components) {
    fail(where + ": the draco attribute has " + std::to_string(att.num_components()) +
         " components per point, the accessor " + std::to_string(components));
  }
  switch (a.componentType) {
    case TINYGLTF_COMPONENT_TYPE_FLOAT: return convertPoints<float>(att, points, components, where);
    case TINYGLTF_COMPONENT_TYPE_BYTE: return convertPoints<int8_t>(att, points, components, where);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: return convertPoints<uint8_t>(att, points, components, where);
    case TINYGLTF_COMPONENT_TYPE_SHORT: return convertPoints<int16_t>(att, points, components, where);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: return convertPoints<uint16_t>(att, points, components, where);
    case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: return convertPoints<uint32_t>(att, points, components, where);
    default: fail(where + ": the accessor's componentType is not one draco data can fill");
  }
}

// The triangle list of `mesh` as `componentType` indices, packed.
std::vector<unsigned char> packIndices(const draco::Mesh& mesh, int componentType, const std::string& where) {
  const uint32_t bytes = componentBytes(componentType);
  const uint64_t maxIndex = bytes == 1 ? 0xffu : bytes == 2 ? 0xffffu : 0xffffffffu;
  std::vector<unsigned char> out(size_t{mesh.num_faces()} * 3 * bytes);
  unsigned char* o = out.data();
  for (uint32_t f = 0; f < mesh.num_faces(); ++f) {
    const draco::Mesh::Face& face = mesh.face(draco::FaceIndex(f));
    for (size_t k = 0; k < 3; ++k) {
      const uint32_t index = face[k].value();
      if (index >= mesh.num_points() || index > maxIndex) {
        fail(where + ": face " + std::to_string(f) + " names point " + std::to_string(index) + " of " +
             std::to_string(mesh.num_points()) + (index > maxIndex ? ", more than the indices' componentType holds" : ""));
      }
      if (bytes == 1) *o = static_cast<unsigned char>(index);
      if (bytes == 2) {
        const auto v = static_cast<uint16_t>(index);
        std::memcpy(o, &v, 2);
      }
      if (bytes == 4) std::memcpy(o, &index, 4);
      o += bytes;
    }
  }
  return out;
}

const tinygltf::Accessor& accessorAt(const ImportContext& ctx, int index, const std::string& where) {
  if (index < 0 || static_cast<size_t>(index) >= ctx.gltf.accessors.size()) {
    fail(where + ": accessor " + std::to_string(index) + " does not exist (the file has " +
         std::to_string(ctx.gltf.accessors.size()) + ")");
  }
  return ctx.gltf.accessors[static_cast<size_t>(index)];
}

}  // namespace

void decodeDracoPrimitive(ImportContext& ctx, const tinygltf::Primitive& prim, const std::string& where) {
  const auto found = prim.extensions.find(kDracoExtension);
  if (found == prim.extensions.end()) return;
  const std::string ew = where + ".extensions." + kDracoExtension;
  const tinygltf::Value& ext = found->second;
  if (!ext.IsObject()) fail(ew + ": is not an object");
  if (!ext.Has("bufferView") || !ext.Get("bufferView").IsInt()) fail(ew + ".bufferView: is missing or not an integer");
  if (!ext.Has("attributes") || !ext.Get("attributes").IsObject()) fail(ew + ".attributes: is missing or not an object");
  if (prim.indices < 0) fail(ew + ": the primitive has no indices; a draco mesh's triangles need an indices accessor");
  if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1) {
    fail(ew + ": the primitive's mode is " + std::to_string(prim.mode) + "; draco meshes are triangle lists (mode 4)");
  }
  const tinygltf::Value& attributes = ext.Get("attributes");
  // The accessors this primitive's draco data fills: every attribute named in
  // the extension, and the indices.
  struct Target {
    std::string name;
    int accessor = -1;
    int dracoId = -1;
  };
  std::vector<Target> targets;
  for (const std::string& name : attributes.Keys()) {
    const tinygltf::Value& id = attributes.Get(name);
    if (!id.IsInt() || id.GetNumberAsInt() < 0) fail(ew + ".attributes." + name + ": is not a draco attribute id (an unsigned integer)");
    const auto it = prim.attributes.find(name);
    if (it == prim.attributes.end()) fail(ew + ".attributes." + name + ": the primitive has no attribute " + name);
    targets.push_back({name, it->second, id.GetNumberAsInt()});
  }
  // A mesh instanced by several nodes: its primitives were decoded already.
  const bool decoded = std::all_of(targets.begin(), targets.end(),
                                   [&](const Target& t) { return ctx.dracoAccessors.count(t.accessor) != 0; }) &&
                       ctx.dracoAccessors.count(prim.indices) != 0;
  if (decoded) return;

  const std::span<const unsigned char> bytes = bufferViewBytes(ctx, ext.Get("bufferView").GetNumberAsInt(), ew + ".bufferView");
  draco::DecoderBuffer buffer;
  buffer.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  draco::StatusOr<draco::EncodedGeometryType> type = draco::Decoder::GetEncodedGeometryType(&buffer);
  if (!type.ok()) fail(ew + ": the draco data is corrupt: libdraco says \"" + type.status().error_msg_string() + "\"");
  if (type.value() != draco::TRIANGULAR_MESH) fail(ew + ": the draco data is a point cloud, not a triangle mesh");
  draco::Decoder decoder;
  draco::StatusOr<std::unique_ptr<draco::Mesh>> result = decoder.DecodeMeshFromBuffer(&buffer);
  if (!result.ok()) fail(ew + ": the draco data is corrupt: libdraco says \"" + result.status().error_msg_string() + "\"");
  const std::unique_ptr<draco::Mesh> mesh = std::move(result).value();
  const uint32_t points = mesh->num_points();
  if (points == 0) fail(ew + ": the draco mesh has no points");

  for (const Target& t : targets) {
    const std::string tw = ew + ".attributes." + t.name;
    const tinygltf::Accessor& a = accessorAt(ctx, t.accessor, tw);
    if (a.count != points) {
      fail(tw + ": " + element("accessors", static_cast<size_t>(t.accessor)) + " has count " + std::to_string(a.count) +
           " but the draco mesh " + std::to_string(points) + " points");
    }
    const draco::PointAttribute* att = mesh->GetAttributeByUniqueId(static_cast<uint32_t>(t.dracoId));
    if (att == nullptr) fail(tw + ": the draco mesh has no attribute with id " + std::to_string(t.dracoId));
    chargeDecompressed(ctx, uint64_t{points} * componentCount(a.type) * componentBytes(a.componentType), tw);
    ctx.dracoAccessors[t.accessor] = convertAttribute(*att, a, points, tw);
  }
  {
    const std::string iw = ew + " (indices)";
    const tinygltf::Accessor& a = accessorAt(ctx, prim.indices, iw);
    const uint64_t indexCount = uint64_t{mesh->num_faces()} * 3;
    if (a.count != indexCount) {
      fail(iw + ": " + element("accessors", static_cast<size_t>(prim.indices)) + " has count " + std::to_string(a.count) +
           " but the draco mesh has " + std::to_string(mesh->num_faces()) + " triangles");
    }
    if (a.type != TINYGLTF_TYPE_SCALAR || (a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE &&
                                          a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT &&
                                          a.componentType != TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT)) {
      fail(iw + ": " + element("accessors", static_cast<size_t>(prim.indices)) + " is not a SCALAR of an unsigned integer type");
    }
    chargeDecompressed(ctx, indexCount * componentBytes(a.componentType), iw);
    ctx.dracoAccessors[prim.indices] = packIndices(*mesh, a.componentType, iw);
  }
}

}  // namespace skinview::model::gltf
