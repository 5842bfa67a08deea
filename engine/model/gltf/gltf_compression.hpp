#pragma once
// Internal to the glTF importer: compressed geometry, decoded with the
// Debian libraries the extensions name, into the places where the accessor
// reader (gltf_accessor.cpp) finds plain bytes.
//
// - EXT_meshopt_compression (libmeshoptimizer): a buffer view with the
//   extension is decoded, on first use, from its compressed bytes in another
//   buffer into bufferView.byteLength bytes of its own (ctx.meshoptViews);
//   the view's "fallback" buffer holds no data (the JSON pre-pass below keeps
//   tinygltf from reading it). Modes ATTRIBUTES, TRIANGLES and INDICES;
//   filters NONE, OCTAHEDRAL, QUATERNION and EXPONENTIAL.
// - KHR_draco_mesh_compression (libdraco): a primitive with the extension is
//   decoded once; each of its attributes named in the extension, and its
//   indices, become the packed elements of the primitive's accessors
//   (ctx.dracoAccessors), converted to each accessor's componentType. Morph
//   targets stay plain accessors (the encoders keep the vertex order for
//   them).
//
// Every failure of a decoder, and every field the extension gets wrong, is a
// GltfError naming the buffer view or primitive, the extension and what is
// wrong. Decoded output counts against GltfLimits::maxDecompressedBytes
// before it is allocated.
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/gltf/gltf_context.hpp"
#include "engine/model/gltf/gltf_json_scan.hpp"

namespace skinview::model::gltf {

inline constexpr const char* kMeshoptExtension = "EXT_meshopt_compression";
inline constexpr const char* kDracoExtension = "KHR_draco_mesh_compression";

// What patchCompressedJson changed: the EXT_meshopt_compression fallback
// buffers (index -> declared byteLength) and the placeholder buffer view it
// added (-1 when none).
struct CompressedJsonPatch {
  std::map<int, uint64_t> fallbackBuffers;
  int placeholderView = -1;
};

// The glTF JSON for tinygltf 2.7.0 when the file holds what that version
// cannot take as it is; nullopt when nothing needs changing:
// - each EXT_meshopt_compression fallback buffer is replaced by a one-byte
//   data URI (tinygltf would read a fallback file, or refuse a .glb whose
//   fallback byteLength is past its BIN chunk), `scan` updated to match;
// - the indices accessor of a KHR_draco_mesh_compression primitive, which
//   has no bufferView (its data is in the draco stream), gets a placeholder
//   one-byte buffer view (tinygltf refuses indices without a bufferView).
//   The accessor reader never reads the placeholder: draco fills such an
//   accessor, and any other use of the placeholder is refused.
// Throws GltfError (a fallback buffer without an unsigned byteLength).
std::optional<std::string> patchCompressedJson(std::string_view json, JsonScan& scan, CompressedJsonPatch& patch);

// Charges `bytes` of decoder output to ctx.decompressedBytes before they are
// allocated; over GltfLimits::maxDecompressedBytes is a GltfError naming
// `where`.
void chargeDecompressed(ImportContext& ctx, uint64_t bytes, const std::string& where);

// Whether bufferView `view` has EXT_meshopt_compression.
bool isMeshoptView(const tinygltf::BufferView& view);

// The decoded bytes of bufferView `viewIndex` (which isMeshoptView): exactly
// its byteLength bytes, decoded on the first call and kept in ctx.
const std::vector<unsigned char>& meshoptViewBytes(ImportContext& ctx, int viewIndex);

// Decodes `prim`'s KHR_draco_mesh_compression data (when it has the
// extension; otherwise does nothing) into ctx.dracoAccessors for its
// attributes and indices. `where` names the primitive
// ("meshes[0].primitives[1]"). A primitive already decoded (a mesh used by
// several nodes) is not decoded again.
void decodeDracoPrimitive(ImportContext& ctx, const tinygltf::Primitive& prim, const std::string& where);

}  // namespace skinview::model::gltf
