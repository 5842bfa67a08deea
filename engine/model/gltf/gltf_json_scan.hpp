#pragma once
// Internal to the glTF importer: a streaming pre-scan of the glTF JSON, run
// before tinygltf sees the text. tinygltf builds a whole JSON document and
// then reads every buffer and image (decoding data URIs, reading files) in one
// call, with no hook between "parsed" and "loaded"; the pre-scan is how we get
// to check, before any of that, what the file will make tinygltf do:
//
// - the JSON's size in values and its nesting depth (tinygltf's DOM takes
//   tens of bytes per value, and it converts "extras" recursively);
// - which buffers are EXT_meshopt_compression fallback buffers (no data);
// - every buffers[].uri and images[].uri (data URI lengths, file references:
//   see gltf_uri.hpp), and the byte lengths that size buffers;
// - that every image stored in a buffer view lies inside its buffer (tinygltf
//   2.7.0 hands the image decoder bufferView.byteLength bytes from
//   bufferView.byteOffset without checking them against the buffer).
//
// The scan reads values the way tinygltf 2.7.0 does (unsigned fields only from
// non-negative integers, int fields truncated from 64 bits), so that what it
// checks is what tinygltf then uses.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "engine/model/gltf_loader.hpp"
#include "engine/util/result.hpp"

namespace skinview::model::gltf {

struct ScannedBuffer {
  std::optional<std::string> uri;
  std::optional<uint64_t> byteLength;  // when an unsigned integer
  // extensions.EXT_meshopt_compression.fallback is true: the buffer holds no
  // data skinview reads (compressed buffer views decode into it).
  bool meshoptFallback = false;
};

struct ScannedBufferView {
  std::optional<int> buffer;
  uint64_t byteOffset = 0;             // tinygltf's default when absent or not unsigned
  std::optional<uint64_t> byteLength;  // when an unsigned integer
};

struct ScannedImage {
  std::optional<std::string> uri;
  std::optional<int> bufferView;
};

// The top-level arrays the scan records, indexed as in the file (an element
// that is not an object stays default; tinygltf refuses it later).
struct JsonScan {
  std::vector<ScannedBuffer> buffers;
  std::vector<ScannedBufferView> bufferViews;
  std::vector<ScannedImage> images;
  uint64_t values = 0;  // JSON values in the document
};

// Scans glTF JSON text (a .gltf file, or a .glb's JSON chunk). Errors (not
// JSON, over limits.maxJsonDepth or limits.maxJsonValues, an image buffer view
// outside its buffer or in a meshopt fallback buffer, a buffer of byteLength 0) name the element but not the
// file. The URIs it collects are checked by ExternalFiles (gltf_uri.hpp).
Result<JsonScan> scanGltfJson(std::string_view json, const GltfLimits& limits);

}  // namespace skinview::model::gltf
