#pragma once
// Internal to the glTF importer: what a glTF's buffer and image URIs may
// reach, and the tinygltf file-system callbacks that enforce it.
//
// glTF 2.0 (section 3.4 and 2.8) has URIs as RFC 3986 references: a data: URI,
// or a reference relative to the glTF file (percent-escapes decoded, so
// "%2e%2e/" is "../"). We read a relative reference only when it resolves
// inside the model's folder: after "." and ".." are resolved lexically, and
// again after symbolic links are resolved (a link inside the folder that
// leads out of it is outside). Absolute paths and URIs with another scheme
// (http:, file:, ...) are refused; GltfLoadOptions::allowExternalFiles lifts
// the folder rule and lets absolute paths through, but never other schemes.
//
// Every URI is checked, with a message naming the element and the URI, before
// tinygltf runs; the callbacks then let tinygltf open only the files that
// passed, by the resolved path (so the check is on the path really opened),
// and re-check the size when reading.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <string_view>
#include <vector>

#include <tiny_gltf.h>

#include "engine/model/gltf/gltf_json_scan.hpp"
#include "engine/model/gltf_loader.hpp"
#include "engine/util/result.hpp"

namespace skinview::model::gltf {

// Percent-decodes the path of a URI reference (RFC 3986, 2.1). Fails, with a
// reason, on a '%' not followed by two hex digits and on an escaped NUL.
Result<std::string> percentDecode(std::string_view uri);

// The external files one glTF may read, and tinygltf callbacks over them. The
// object must outlive the tinygltf load it is given to (callbacks() points
// at it) and must not move meanwhile.
class ExternalFiles {
 public:
  ExternalFiles(const ExternalFiles&) = delete;
  ExternalFiles& operator=(const ExternalFiles&) = delete;

  // Checks every buffer and image URI of `scan` against the rules above and
  // limits.maxDataUriBytes / maxExternalFileBytes / maxResourceBytes. A
  // refused URI, an unsupported data URI of a buffer, and a missing buffer file
  // are errors (not prefixed with the file name); a missing or unsupported
  // image is a note in `notes` (the material then keeps its factor).
  static Result<std::unique_ptr<ExternalFiles>> check(const JsonScan& scan, const std::filesystem::path& baseDir,
                                                      const GltfLoadOptions& options,
                                                      std::vector<std::string>& notes);

  // The base_dir to give tinygltf's LoadASCIIFromString/LoadBinaryFromMemory.
  const std::string& tinygltfBaseDir() const { return tinygltfBaseDir_; }
  tinygltf::FsCallbacks callbacks();
  // What the callbacks refused (a path tinygltf asked for that no checked URI
  // leads to, a file that grew past its limit): reported when tinygltf fails.
  const std::vector<std::string>& refusals() const { return refusals_; }

 private:
  ExternalFiles() = default;

  static bool fileExists(const std::string& path, void* self);
  static std::string expandFilePath(const std::string& path, void* self);
  static bool readWholeFile(std::vector<unsigned char>* out, std::string* err, const std::string& path, void* self);
  static bool writeWholeFile(std::string* err, const std::string& path, const std::vector<unsigned char>& contents,
                             void* self);

  uint64_t maxFileBytes_ = 0;
  std::string tinygltfBaseDir_;
  // tinygltf's joined path (base_dir + "/" + its own decoding of the URI) ->
  // the resolved path of the file that passed the checks.
  std::map<std::string, std::string> resolved_;
  std::set<std::string> allowed_;  // the values of resolved_
  std::vector<std::string> refusals_;
};

}  // namespace skinview::model::gltf
