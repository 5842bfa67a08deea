// patchCompressedJson (see gltf_compression.hpp): the JSON of a file with
// compressed meshes, changed where tinygltf 2.7.0 would refuse or misread it.
#include <nlohmann/json.hpp>

#include "engine/model/gltf/gltf_compression.hpp"

namespace skinview::model::gltf {
namespace {

// What tinygltf loads in place of a fallback buffer, and what the placeholder
// buffer view spans.
constexpr const char* kPlaceholderUri = "data:application/octet-stream;base64,AA==";

using Json = nlohmann::json;

// Indices accessors of draco primitives that have no bufferView (by index).
std::vector<size_t> dracoIndicesWithoutView(const Json& doc) {
  std::vector<size_t> out;
  const auto meshes = doc.find("meshes");
  const auto accessors = doc.find("accessors");
  if (meshes == doc.end() || !meshes->is_array() || accessors == doc.end() || !accessors->is_array()) return out;
  for (const Json& mesh : *meshes) {
    if (!mesh.is_object() || !mesh.contains("primitives") || !mesh["primitives"].is_array()) continue;
    for (const Json& prim : mesh["primitives"]) {
      if (!prim.is_object() || !prim.contains("extensions") || !prim["extensions"].is_object() ||
          !prim["extensions"].contains(kDracoExtension)) {
        continue;
      }
      const auto indices = prim.find("indices");
      if (indices == prim.end() || !indices->is_number_unsigned()) continue;
      const auto a = indices->get<uint64_t>();
      if (a >= accessors->size() || !(*accessors)[a].is_object() || (*accessors)[a].contains("bufferView")) continue;
      out.push_back(static_cast<size_t>(a));
    }
  }
  return out;
}

}  // namespace

std::optional<std::string> patchCompressedJson(std::string_view json, JsonScan& scan, CompressedJsonPatch& patch) {
  for (size_t b = 0; b < scan.buffers.size(); ++b) {
    ScannedBuffer& buffer = scan.buffers[b];
    if (!buffer.meshoptFallback) continue;
    if (!buffer.byteLength) {
      fail(element("buffers", b) + ".byteLength: is missing or not an unsigned integer (an " + kMeshoptExtension +
           " fallback buffer)");
    }
    patch.fallbackBuffers[static_cast<int>(b)] = *buffer.byteLength;
    buffer.uri = kPlaceholderUri;
    buffer.byteLength = 1;
  }
  // A text search decides whether draco needs the document parsed: a false
  // hit costs one parse, never a change.
  const bool mayHaveDraco = json.find(kDracoExtension) != std::string_view::npos;
  if (patch.fallbackBuffers.empty() && !mayHaveDraco) return std::nullopt;
  // The scan has parsed this text under the same limits: valid JSON of
  // bounded size and depth.
  Json doc = Json::parse(json);
  bool changed = false;
  for (const auto& [b, bytes] : patch.fallbackBuffers) {
    (void)bytes;
    doc["buffers"][static_cast<size_t>(b)] = {{"byteLength", 1}, {"uri", kPlaceholderUri}};
    changed = true;
  }
  const std::vector<size_t> indices = mayHaveDraco ? dracoIndicesWithoutView(doc) : std::vector<size_t>{};
  if (!indices.empty() && doc.contains("bufferViews") && doc["bufferViews"].is_array() && !scan.buffers.empty()) {
    Json& views = doc["bufferViews"];
    patch.placeholderView = static_cast<int>(views.size());
    views.push_back({{"buffer", 0}, {"byteLength", 1}});
    for (size_t a : indices) doc["accessors"][a]["bufferView"] = patch.placeholderView;
    changed = true;
  }
  if (!changed) return std::nullopt;
  // tinygltf's own parser keeps strings that are not valid UTF-8 byte for
  // byte; "replace" keeps dump() from throwing on them (a name at most
  // changes, never a number).
  return doc.dump(-1, ' ', false, Json::error_handler_t::replace);
}

}  // namespace skinview::model::gltf
