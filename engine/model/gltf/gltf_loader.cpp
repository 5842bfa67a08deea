// loadGltfModel: reads the file with tinygltf, then runs the import steps
// (gltf_skeleton, gltf_material, gltf_mesh, gltf_animation) and validates the
// result once more with buildSkinnedRuntime.
#include "engine/model/gltf_loader.hpp"

#include <algorithm>
#include <array>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>

#include <stb/stb_image.h>

#include "engine/model/gltf/gltf_context.hpp"
#include "engine/scene/skinned_runtime.hpp"

namespace skinview::model {
namespace {

constexpr uint64_t kMaxFileBytes = 1ull << 30;  // 1 GiB
constexpr std::array<std::string_view, 1> kSupportedRequiredExtensions = {"KHR_mesh_quantization"};

// tinygltf's messages end in newlines and may hold several lines.
std::string oneLine(std::string text) {
  while (!text.empty() && (text.back() == '\n' || text.back() == '\r')) text.pop_back();
  std::replace(text.begin(), text.end(), '\n', ';');
  return text;
}

struct ImageLoadState {
  std::vector<std::string> failures;
  uint32_t maxTexels = 0;
};

// Decodes with tinygltf's stb_image loader, but an image that cannot be
// decoded (or is too large) leaves the image empty and a note instead of
// failing the whole file: the material then keeps its factor.
bool loadImageTolerantly(tinygltf::Image* image, int index, std::string* err, std::string* warn, int width, int height,
                         const unsigned char* bytes, int size, void* user) {
  auto* state = static_cast<ImageLoadState*>(user);
  int w = 0, h = 0, comp = 0;
  if (stbi_info_from_memory(bytes, size, &w, &h, &comp) &&
      uint64_t(w > 0 ? w : 0) * uint64_t(h > 0 ? h : 0) > state->maxTexels) {
    state->failures.push_back("images[" + std::to_string(index) + "] is " + std::to_string(w) + "x" +
                              std::to_string(h) + ", over the texel limit; it is not loaded");
    return true;
  }
  std::string error;
  if (!tinygltf::LoadImageData(image, index, &error, warn, width, height, bytes, size, nullptr)) {
    state->failures.push_back("images[" + std::to_string(index) + "] could not be decoded (" + oneLine(error) + ")");
    image->image.clear();
  }
  (void)err;
  return true;
}

}  // namespace

Result<scene::SkinnedModel> loadGltfModel(const std::filesystem::path& path, const GltfLoadOptions& options) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(file + ": no such file");
  if (!std::filesystem::is_regular_file(path, ec)) return makeError(file + ": not a regular file");
  const uint64_t bytes = std::filesystem::file_size(path, ec);
  if (ec) return makeError(file + ": cannot read its size (" + ec.message() + ")");
  if (bytes > kMaxFileBytes) {
    return makeError(file + ": " + std::to_string(bytes) + " bytes is over the 1 GiB limit for model files");
  }
  std::array<char, 4> magic{};
  {
    std::ifstream in(path, std::ios::binary);
    if (!in) return makeError(file + ": cannot be opened");
    in.read(magic.data(), magic.size());
  }
  const bool binary = std::string_view(magic.data(), magic.size()) == "glTF";

  gltf::GltfLimits limits;
  tinygltf::Model gltfModel;
  tinygltf::TinyGLTF reader;
  ImageLoadState images;
  images.maxTexels = limits.maxTextureTexels;
  reader.SetImageLoader(&loadImageTolerantly, &images);
  std::string err, warn;
  const bool loaded = binary ? reader.LoadBinaryFromFile(&gltfModel, &err, &warn, file)
                             : reader.LoadASCIIFromFile(&gltfModel, &err, &warn, file);
  if (!loaded) {
    if (err.empty()) err = binary ? "not a valid .glb file" : "not a valid glTF file";
    return makeError(file + ": " + oneLine(err));
  }

  scene::SkinnedModel model;
  model.name = path.stem().string();
  gltf::ImportContext ctx{gltfModel, options, limits, model, {}, {}};
  try {
    for (const std::string& required : gltfModel.extensionsRequired) {
      if (std::find(kSupportedRequiredExtensions.begin(), kSupportedRequiredExtensions.end(), required) ==
          kSupportedRequiredExtensions.end()) {
        gltf::fail("requires the extension " + required + ", which skinview does not support");
      }
    }
    // tinygltf's own warnings, but for images: those are reported below, once.
    std::string line;
    std::istringstream warnings(warn);
    while (std::getline(warnings, line)) {
      if (line.empty() || line.find("for image[") != std::string::npos || line.rfind("File not found", 0) == 0) continue;
      ctx.note("tinygltf: " + line);
    }
    for (const std::string& failure : images.failures) ctx.note(failure);
    gltf::importSkeleton(ctx);
    gltf::importMaterials(ctx);
    gltf::importMeshes(ctx);
    gltf::importAnimations(ctx);
  } catch (const gltf::GltfError& e) {
    return makeError(file + ": " + e.what());
  }
  for (std::string& note : model.importNotes) note = path.filename().string() + ": " + note;
  if (Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(model); !runtime) {
    return makeError(file + ": " + runtime.error());
  }
  return model;
}

}  // namespace skinview::model
