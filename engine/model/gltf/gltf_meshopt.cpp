// EXT_meshopt_compression (see gltf_compression.hpp): buffer views decoded
// with libmeshoptimizer.
#include <meshoptimizer.h>

#include <algorithm>

#include "engine/model/gltf/gltf_compression.hpp"

namespace skinview::model::gltf {
namespace {

// The library's version as "0.18" (MESHOPTIMIZER_VERSION is 180).
const std::string kMeshoptLibraryVersion =
    std::to_string(MESHOPTIMIZER_VERSION / 1000) + "." + std::to_string(MESHOPTIMIZER_VERSION % 1000 / 10);

// Vertex codec versions the library decodes: 0 only up to 0.22 (version 1
// came with 0.23).
bool vertexCodecDecodes(int version) { return version == 0 || MESHOPTIMIZER_VERSION >= 230; }

// What one view's extension object says (glTF EXT_meshopt_compression).
struct MeshoptView {
  int buffer = -1;
  uint64_t byteOffset = 0;
  uint64_t byteLength = 0;
  uint64_t byteStride = 0;
  uint64_t count = 0;
  std::string mode;
  std::string filter = "NONE";
};

// An unsigned integer field of the extension object; tinygltf keeps JSON
// integers as int, so larger values (and negative ones) are refused here.
std::optional<uint64_t> unsignedField(const tinygltf::Value& object, const char* key, const std::string& where,
                                      bool required) {
  if (!object.Has(key)) {
    if (required) fail(where + "." + key + ": is missing");
    return std::nullopt;
  }
  const tinygltf::Value& v = object.Get(key);
  if (!v.IsInt() || v.GetNumberAsInt() < 0) fail(where + "." + key + ": is not an unsigned integer below 2^31");
  return static_cast<uint64_t>(v.GetNumberAsInt());
}

std::string stringField(const tinygltf::Value& object, const char* key, const std::string& where, bool required,
                        std::string fallback = {}) {
  if (!object.Has(key)) {
    if (required) fail(where + "." + key + ": is missing");
    return fallback;
  }
  const tinygltf::Value& v = object.Get(key);
  if (!v.IsString()) fail(where + "." + key + ": is not a string");
  return v.Get<std::string>();
}

MeshoptView readExtension(const tinygltf::BufferView& view, const std::string& where) {
  const tinygltf::Value& ext = view.extensions.at(kMeshoptExtension);
  if (!ext.IsObject()) fail(where + ": is not an object");
  MeshoptView m;
  m.buffer = static_cast<int>(*unsignedField(ext, "buffer", where, true));
  m.byteOffset = unsignedField(ext, "byteOffset", where, false).value_or(0);
  m.byteLength = *unsignedField(ext, "byteLength", where, true);
  m.byteStride = *unsignedField(ext, "byteStride", where, true);
  m.count = *unsignedField(ext, "count", where, true);
  m.mode = stringField(ext, "mode", where, true);
  m.filter = stringField(ext, "filter", where, false, "NONE");
  return m;
}

// The shape rules of the extension's specification, checked before any
// decoder sees the data (libmeshoptimizer asserts on them, it does not report).
void checkShape(const MeshoptView& m, const tinygltf::BufferView& view, const std::string& where) {
  if (m.mode == "ATTRIBUTES") {
    if (m.byteStride == 0 || m.byteStride % 4 != 0 || m.byteStride > 256) {
      fail(where + ".byteStride: " + std::to_string(m.byteStride) +
           " is not a multiple of 4 in 4..256, as mode ATTRIBUTES needs");
    }
  } else if (m.mode == "TRIANGLES" || m.mode == "INDICES") {
    if (m.byteStride != 2 && m.byteStride != 4) {
      fail(where + ".byteStride: " + std::to_string(m.byteStride) + " is neither 2 nor 4, as mode " + m.mode + " needs");
    }
    if (m.mode == "TRIANGLES" && m.count % 3 != 0) {
      fail(where + ".count: " + std::to_string(m.count) + " is not a multiple of 3, as mode TRIANGLES needs");
    }
  } else {
    fail(where + ".mode: \"" + m.mode + "\" is not ATTRIBUTES, TRIANGLES or INDICES");
  }
  if (m.filter != "NONE") {
    if (m.mode != "ATTRIBUTES") fail(where + ".filter: " + m.filter + " is only allowed with mode ATTRIBUTES");
    if (m.filter == "OCTAHEDRAL") {
      if (m.byteStride != 4 && m.byteStride != 8) {
        fail(where + ".filter: OCTAHEDRAL needs byteStride 4 or 8, not " + std::to_string(m.byteStride));
      }
    } else if (m.filter == "QUATERNION") {
      if (m.byteStride != 8) fail(where + ".filter: QUATERNION needs byteStride 8, not " + std::to_string(m.byteStride));
    } else if (m.filter != "EXPONENTIAL") {
      fail(where + ".filter: \"" + m.filter + "\" is not NONE, OCTAHEDRAL, QUATERNION or EXPONENTIAL");
    }
  }
  if (m.count == 0) fail(where + ".count: is 0");
  if (view.byteStride != 0 && view.byteStride != m.byteStride) {
    fail(where + ".byteStride: " + std::to_string(m.byteStride) + " differs from the buffer view's byteStride " +
         std::to_string(view.byteStride));
  }
  // count < 2^31 and byteStride <= 256: no overflow.
  if (m.count * m.byteStride != view.byteLength) {
    fail(where + ": count " + std::to_string(m.count) + " x byteStride " + std::to_string(m.byteStride) + " is " +
         std::to_string(m.count * m.byteStride) + " bytes, but the buffer view's byteLength is " +
         std::to_string(view.byteLength));
  }
}

}  // namespace

void chargeDecompressed(ImportContext& ctx, uint64_t bytes, const std::string& where) {
  if (bytes > ctx.limits.maxDecompressedBytes - std::min(ctx.decompressedBytes, ctx.limits.maxDecompressedBytes)) {
    fail(where + ": decoding " + std::to_string(bytes) + " bytes would take the decompressed data past " +
         bytesText(ctx.limits.maxDecompressedBytes) + ", the limit");
  }
  ctx.decompressedBytes += bytes;
}

bool isMeshoptView(const tinygltf::BufferView& view) { return view.extensions.count(kMeshoptExtension) != 0; }

const std::vector<unsigned char>& meshoptViewBytes(ImportContext& ctx, int viewIndex) {
  if (auto it = ctx.meshoptViews.find(viewIndex); it != ctx.meshoptViews.end()) return it->second;
  const tinygltf::Model& g = ctx.gltf;
  const tinygltf::BufferView& view = g.bufferViews.at(static_cast<size_t>(viewIndex));
  const std::string where = element("bufferViews", static_cast<size_t>(viewIndex)) + ".extensions." + kMeshoptExtension;
  const MeshoptView m = readExtension(view, where);
  checkShape(m, view, where);
  if (m.buffer < 0 || static_cast<size_t>(m.buffer) >= g.buffers.size()) {
    fail(where + ".buffer: " + std::to_string(m.buffer) + " does not exist (the file has " +
         std::to_string(g.buffers.size()) + ")");
  }
  if (ctx.fallbackBuffers.count(m.buffer)) {
    fail(where + ".buffer: " + element("buffers", static_cast<size_t>(m.buffer)) +
         " is a fallback buffer, which holds no compressed data");
  }
  const std::vector<unsigned char>& source = g.buffers[static_cast<size_t>(m.buffer)].data;
  if (m.byteOffset > source.size() || m.byteLength > source.size() - m.byteOffset) {
    fail(where + ": bytes " + std::to_string(m.byteOffset) + ".." + std::to_string(m.byteOffset + m.byteLength) +
         " lie outside buffers[" + std::to_string(m.buffer) + "] (" + std::to_string(source.size()) + " bytes)");
  }
  const uint64_t outBytes = view.byteLength;
  chargeDecompressed(ctx, outBytes, where);
  std::vector<unsigned char> out(static_cast<size_t>(outBytes));
  const unsigned char* src = source.data() + m.byteOffset;
  const auto count = static_cast<size_t>(m.count), stride = static_cast<size_t>(m.byteStride),
             srcBytes = static_cast<size_t>(m.byteLength);
  // The stream's first byte is its codec and version (0xa0: vertex codec 0,
  // 0xe0/0xe1 triangles, 0xd0/0xd1 index sequences). Newer meshoptimizer
  // encoders can write a vertex codec this library does not read: say so,
  // rather than "corrupt".
  if (m.mode == "ATTRIBUTES" && srcBytes > 0 && (src[0] & 0xf0) == 0xa0 &&
      !vertexCodecDecodes(src[0] & 0x0f)) {
    fail(where + ": the ATTRIBUTES data is in version " + std::to_string(src[0] & 0x0f) +
         " of meshoptimizer's vertex codec; the system's libmeshoptimizer " + kMeshoptLibraryVersion +
         " decodes version 0 only");
  }
  int status = 0;
  if (m.mode == "ATTRIBUTES") {
    status = meshopt_decodeVertexBuffer(out.data(), count, stride, src, srcBytes);
  } else if (m.mode == "TRIANGLES") {
    status = meshopt_decodeIndexBuffer(out.data(), count, stride, src, srcBytes);
  } else {
    status = meshopt_decodeIndexSequence(out.data(), count, stride, src, srcBytes);
  }
  if (status != 0) {
    fail(where + ": the " + m.mode + " data (" + std::to_string(m.byteLength) + " bytes at byte " +
         std::to_string(m.byteOffset) + " of buffers[" + std::to_string(m.buffer) +
         "]) is corrupt: libmeshoptimizer's decoder refused it (code " + std::to_string(status) + ")");
  }
  if (m.filter == "OCTAHEDRAL") meshopt_decodeFilterOct(out.data(), count, stride);
  if (m.filter == "QUATERNION") meshopt_decodeFilterQuat(out.data(), count, stride);
  if (m.filter == "EXPONENTIAL") meshopt_decodeFilterExp(out.data(), count, stride);
  return ctx.meshoptViews.emplace(viewIndex, std::move(out)).first->second;
}

}  // namespace skinview::model::gltf
