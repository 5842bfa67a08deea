// parseGltfModel: pre-scans the JSON (gltf_json_scan), checks every URI
// (gltf_uri), parses with tinygltf through callbacks that open only the checked
// files, then runs the import steps (gltf_skeleton, gltf_material, gltf_mesh,
// gltf_animation) and validates the result once more with buildSkinnedRuntime.
// loadGltfModel reads a file and hands it to parseGltfModel.
#include "engine/model/gltf_loader.hpp"

#include <algorithm>
#include <array>
#include <climits>
#include <cstring>
#include <fstream>
#include <map>
#include <optional>
#include <new>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <stb/stb_image.h>

#include "engine/model/gltf/gltf_compression.hpp"
#include "engine/model/gltf/gltf_context.hpp"
#include "engine/model/gltf/gltf_json_scan.hpp"
#include "engine/model/gltf/gltf_uri.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::model {
namespace {

// Extensions the importer reads: a file may require these.
constexpr std::array<std::string_view, 6> kSupportedExtensions = {
    "KHR_mesh_quantization", "KHR_materials_unlit",  "KHR_texture_transform", "KHR_materials_emissive_strength",
    gltf::kMeshoptExtension, gltf::kDracoExtension};

bool supported(std::string_view extension) {
  return std::find(kSupportedExtensions.begin(), kSupportedExtensions.end(), extension) != kSupportedExtensions.end();
}

// tinygltf's messages end in newlines and may hold several lines.
std::string oneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ';');
  return text;
}

// An image whose header passed the limits, decoded once the parse is done
// (on the pool).
struct PendingImage {
  int index = 0;
  int requestedWidth = 0, requestedHeight = 0;  // what tinygltf asked of the loader
  std::vector<unsigned char> encoded;           // a copy: tinygltf frees its bytes after the call
  std::string failure;                          // set by the decode
};

struct ImageLoadState {
  std::vector<std::pair<int, std::string>> failures;  // image index -> its note
  WorkerPool* pool = nullptr;  // given: images wait in `pending` for decodeImages; null: decoded at once
  std::vector<PendingImage> pending;
  uint32_t maxTexels = 0;
  uint64_t maxBytes = 0;   // decoded pixels of all images
  uint64_t usedBytes = 0;  // decoded pixels of the images taken so far (from their headers)
};

// Decodes `bytes` into `image` with tinygltf's stb_image loader; the note of
// a failure (the image left empty), or "". Never throws: running out of
// memory is that image's failure (a pool's part must not throw).
std::string decodeImage(tinygltf::Image& image, int index, int requestedWidth, int requestedHeight,
                        const unsigned char* bytes, int size) {
  std::string error, warning;  // tinygltf's warnings about images are not shown (see parseGltfModel)
  std::string failure;
  try {
    if (!tinygltf::LoadImageData(&image, index, &error, &warning, requestedWidth, requestedHeight, bytes, size,
                                 nullptr)) {
      failure = "images[" + std::to_string(index) + "] could not be decoded (" + oneLine(error) + ")";
    }
  } catch (const std::bad_alloc&) {
    failure = "images[" + std::to_string(index) + "] could not be decoded (out of memory)";
  }
  if (!failure.empty()) std::vector<unsigned char>().swap(image.image);
  return failure;
}

// Checks an image against the limits from its header (stbi_info), before
// anything is decoded, then decodes it, or with a pool takes its bytes for
// decodeImages: an image over a limit leaves the image empty and a note
// instead of failing the whole file (the material then keeps its factor).
bool takeImageTolerantly(tinygltf::Image* image, int index, std::string* err, std::string* warn, int width,
                         int height, const unsigned char* bytes, int size, void* user) {
  auto* state = static_cast<ImageLoadState*>(user);
  const std::string name = "images[" + std::to_string(index) + "]";
  int w = 0, h = 0, comp = 0;
  if (stbi_info_from_memory(bytes, size, &w, &h, &comp)) {
    const uint64_t texels = uint64_t(w > 0 ? w : 0) * uint64_t(h > 0 ? h : 0);
    if (texels > state->maxTexels) {
      state->failures.emplace_back(index, name + " is " + std::to_string(w) + "x" + std::to_string(h) +
                                              ", over the limit of " + std::to_string(state->maxTexels) +
                                              " texels; it is not loaded");
      return true;
    }
    // tinygltf decodes to 4 channels, of 2 bytes for 16-bit images.
    const uint64_t decoded = texels * 4 * (stbi_is_16_bit_from_memory(bytes, size) ? 2 : 1);
    if (state->usedBytes + decoded > state->maxBytes) {
      state->failures.emplace_back(index, name + " (" + std::to_string(w) + "x" + std::to_string(h) +
                                              ") would take the decoded images past " +
                                              gltf::bytesText(state->maxBytes) + ", the limit; it is not loaded");
      return true;
    }
    state->usedBytes += decoded;
  }
  // A header stbi cannot read is decoded all the same: the decoder's message says why it fails.
  if (state->pool == nullptr) {
    if (std::string failure = decodeImage(*image, index, width, height, bytes, size); !failure.empty()) {
      state->failures.emplace_back(index, std::move(failure));
    }
  } else {
    image->image.clear();
    state->pending.push_back({index, width, height, std::vector<unsigned char>(bytes, bytes + size), {}});
  }
  (void)err;
  (void)warn;
  return true;
}

// Decodes every image takeImageTolerantly left pending into `model`, one per
// part on the state's pool. The notes, those of the limits included, end in
// image order, however the work was spread.
void decodeImages(tinygltf::Model& model, ImageLoadState& state) {
  runParts(state.pool, state.pending.size(), [&](size_t i) {
    PendingImage& p = state.pending[i];
    p.failure = decodeImage(model.images[static_cast<size_t>(p.index)], p.index, p.requestedWidth, p.requestedHeight,
                            p.encoded.data(), static_cast<int>(p.encoded.size()));
    std::vector<unsigned char>().swap(p.encoded);
  });
  for (const PendingImage& p : state.pending) {
    if (!p.failure.empty()) state.failures.emplace_back(p.index, p.failure);
  }
  std::stable_sort(state.failures.begin(), state.failures.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
}

// The JSON chunk of a .glb, checked as tinygltf 2.7.0's LoadBinaryFromMemory
// checks it (so the pre-scan reads exactly the text tinygltf then parses).
// The rest of the container is left to tinygltf.
Result<std::string_view> glbJsonChunk(std::span<const std::byte> bytes) {
  const auto u32 = [&](size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, bytes.data() + at, 4);  // little-endian, as the hosts we build for
    return v;
  };
  if (bytes.size() < 20) return makeError("not a valid .glb file (" + std::to_string(bytes.size()) + " bytes, shorter than its header)");
  const uint32_t length = u32(8), jsonLength = u32(12), jsonType = u32(16);
  const uint64_t jsonEnd = 20ull + jsonLength;
  if (jsonType != 0x4E4F534Au || jsonLength < 1 || length > bytes.size() || jsonEnd > bytes.size() || jsonEnd > length) {
    return makeError("not a valid .glb file (its header or JSON chunk is cut short or malformed)");
  }
  // The chunk after it (the BIN chunk) must end within the stated length:
  // tinygltf 2.7.0 reads it as long as it claims, and a file rewritten for a
  // compressed mesh (glbWithJson) ends at that length.
  if (jsonEnd + 8 <= length) {
    const uint64_t binEnd = jsonEnd + 8 + uint64_t{u32(static_cast<size_t>(jsonEnd))};
    if (binEnd > length) {
      return makeError("not a valid .glb file (its BIN chunk of " + std::to_string(binEnd - jsonEnd - 8) +
                       " bytes at byte " + std::to_string(jsonEnd) + " runs past the stated length of " +
                       std::to_string(length) + " bytes)");
    }
  }
  return std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, jsonLength);
}

// The .glb `original` (whose JSON chunk is `oldJsonLength` bytes) with the
// JSON chunk `json` instead, padded with spaces to 4 bytes; the chunks after
// it are kept byte for byte.
std::vector<std::byte> glbWithJson(std::span<const std::byte> original, size_t oldJsonLength, std::string_view json) {
  uint32_t length = 0;
  std::memcpy(&length, original.data() + 8, 4);  // glbJsonChunk checked it: 20 + oldJsonLength <= length <= size
  const size_t tail = length - 20 - oldJsonLength;
  const size_t padded = (json.size() + 3) / 4 * 4;
  std::vector<std::byte> out(20 + padded + tail, std::byte{' '});
  std::memcpy(out.data(), original.data(), 8);  // magic, version
  const auto total = static_cast<uint32_t>(out.size()), chunk = static_cast<uint32_t>(padded);
  std::memcpy(out.data() + 8, &total, 4);
  std::memcpy(out.data() + 12, &chunk, 4);
  std::memcpy(out.data() + 16, original.data() + 16, 4);  // "JSON"
  std::memcpy(out.data() + 20, json.data(), json.size());
  std::memcpy(out.data() + 20 + padded, original.data() + 20 + oldJsonLength, tail);
  return out;
}

}  // namespace

Result<scene::SkinnedModel> parseGltfModel(std::span<const std::byte> bytes, const std::filesystem::path& baseDir,
                                           std::string_view name, const GltfLoadOptions& options) {
  const std::string file(name);
  const GltfLimits& limits = options.limits;
  if (bytes.size() > limits.maxFileBytes || bytes.size() > UINT_MAX) {  // tinygltf takes an unsigned int length
    return makeError(file + ": " + std::to_string(bytes.size()) + " bytes is over the limit of " +
                     gltf::bytesText(std::min<uint64_t>(limits.maxFileBytes, UINT_MAX)) + " for model files");
  }
  if (bytes.empty()) return makeError(file + ": is empty");
  const bool binary = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
  std::string_view json(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  if (binary) {
    Result<std::string_view> chunk = glbJsonChunk(bytes);
    if (!chunk) return makeError(file + ": " + chunk.error());
    json = *chunk;
  }
  Result<gltf::JsonScan> scan = gltf::scanGltfJson(json, limits);
  if (!scan) return makeError(file + ": " + scan.error());
  // Compressed meshes: tinygltf gets the JSON (and for a .glb the container)
  // with what tinygltf 2.7.0 cannot take replaced by placeholders.
  gltf::CompressedJsonPatch patch;
  std::string rewrittenJson;
  std::vector<std::byte> rewrittenGlb;
  try {
    if (std::optional<std::string> text = gltf::patchCompressedJson(json, *scan, patch)) {
      rewrittenJson = std::move(*text);
      if (binary) {
        rewrittenGlb = glbWithJson(bytes, json.size(), rewrittenJson);
        bytes = rewrittenGlb;
      } else {
        bytes = std::as_bytes(std::span<const char>(rewrittenJson));
      }
    }
  } catch (const gltf::GltfError& e) {
    return makeError(file + ": " + e.what());
  }
  std::vector<std::string> uriNotes;
  Result<std::unique_ptr<gltf::ExternalFiles>> files = gltf::ExternalFiles::check(*scan, baseDir, options, uriNotes);
  if (!files) return makeError(file + ": " + files.error(), files.errorKind());

  tinygltf::Model gltfModel;
  tinygltf::TinyGLTF reader;
  reader.SetFsCallbacks((*files)->callbacks());
  ImageLoadState images;
  images.maxTexels = limits.maxTextureTexels;
  images.maxBytes = limits.maxImageBytes;
  images.pool = options.pool;
  reader.SetImageLoader(&takeImageTolerantly, &images);
  std::string err, warn;
  bool loaded = false;
  try {
    const auto* data = reinterpret_cast<const unsigned char*>(bytes.data());
    const auto size = static_cast<unsigned int>(bytes.size());
    loaded = binary ? reader.LoadBinaryFromMemory(&gltfModel, &err, &warn, data, size, (*files)->tinygltfBaseDir())
                    : reader.LoadASCIIFromString(&gltfModel, &err, &warn, reinterpret_cast<const char*>(data), size,
                                                 (*files)->tinygltfBaseDir());
  } catch (const std::bad_alloc&) {
    return makeError(file + ": ran out of memory while parsing");
  } catch (const std::exception& e) {  // tinygltf 2.7.0 lets some (std::out_of_range) escape
    return makeError(file + ": not a valid glTF file (" + oneLine(e.what()) + ")");
  }
  if (!loaded) {
    if (err.empty()) err = binary ? "not a valid .glb file" : "not a valid glTF file";
    for (const std::string& refusal : (*files)->refusals()) err += "; " + refusal;
    return makeError(file + ": " + oneLine(err));
  }
  decodeImages(gltfModel, images);

  scene::SkinnedModel model;
  model.name = std::filesystem::path(file).stem().string();
  gltf::ImportContext ctx{gltfModel, options, limits, model, {}, {}, {}, 0, 0, {}, std::move(patch.fallbackBuffers), patch.placeholderView, {}, {}, 0};
  ctx.takeableImages = &gltfModel.images;  // gltfModel goes after the import
  try {
    for (const std::string& required : gltfModel.extensionsRequired) {
      if (!supported(required)) gltf::fail("requires the extension " + required + ", which skinview does not support");
    }
    // An extension used but not required: what it adds is left out, and said
    // so (EXT_mesh_gpu_instancing, say, would place more copies of a mesh).
    for (const std::string& used : gltfModel.extensionsUsed) {
      if (!supported(used)) ctx.note("uses the extension " + used + ", which skinview does not support; what it adds is not drawn");
    }
    for (const std::string& note : uriNotes) ctx.note(note);
    // tinygltf's own warnings, but for images: those are reported below, once.
    std::string line;
    std::istringstream warnings(warn);
    while (std::getline(warnings, line)) {
      if (line.empty() || line.find("for image[") != std::string::npos || line.rfind("File not found", 0) == 0) continue;
      ctx.note("tinygltf: " + line);
    }
    for (const auto& [index, failure] : images.failures) ctx.note(failure);
    gltf::importSkeleton(ctx);
    gltf::importMaterials(ctx);
    gltf::importMeshes(ctx);
    gltf::importAnimations(ctx);
  } catch (const gltf::GltfError& e) {
    return makeError(file + ": " + e.what(), e.kind);
  } catch (const std::bad_alloc&) {
    return makeError(file + ": ran out of memory while importing");
  }
  const std::string noteName = std::filesystem::path(file).filename().string();
  for (std::string& note : model.importNotes) note = noteName + ": " + note;
  if (Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(model); !runtime) {
    return makeError(file + ": " + runtime.error());
  }
  return model;
}

Result<scene::SkinnedModel> loadGltfModel(const std::filesystem::path& path, const GltfLoadOptions& options) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(file + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) return makeError(file + ": not a regular file");
  const uint64_t size = std::filesystem::file_size(path, ec);
  if (ec) return makeError(file + ": cannot read its size (" + ec.message() + ")");
  if (size > options.limits.maxFileBytes) {
    return makeError(file + ": " + std::to_string(size) + " bytes is over the limit of " +
                     gltf::bytesText(options.limits.maxFileBytes) + " for model files");
  }
  std::vector<std::byte> bytes(static_cast<size_t>(size));
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError(file + ": cannot be opened");
    in.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
    bytes.resize(static_cast<size_t>(in.gcount()));  // a file that shrank meanwhile
  }
  const std::filesystem::path folder = path.has_parent_path() ? path.parent_path() : std::filesystem::path(".");
  return parseGltfModel(bytes, folder, file, options);
}

}  // namespace skinview::model
