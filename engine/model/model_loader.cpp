#include "engine/model/model_loader.hpp"

#include <algorithm>
#include <array>
#include <cctype>

#include "engine/model/gltf_loader.hpp"
#include "engine/model/native_format.hpp"
#include "engine/model/x_loader.hpp"

namespace skinview::model {
namespace {

Result<scene::SkinnedModel> loadNative(const std::filesystem::path& path, const ModelLoadOptions&) {
  return loadNativeModel(path);
}

Result<scene::SkinnedModel> loadGltf(const std::filesystem::path& path, const ModelLoadOptions& options) {
  GltfLoadOptions gltfOptions;
  gltfOptions.keepWeights = options.keepWeights;
  gltfOptions.allowExternalFiles = options.allowExternalFiles;
  gltfOptions.pool = options.pool;
  return loadGltfModel(path, gltfOptions);
}

Result<scene::SkinnedModel> loadX(const std::filesystem::path& path, const ModelLoadOptions& options) {
  XLoadOptions xOptions;
  xOptions.keepWeights = options.keepWeights;
  xOptions.allowExternalFiles = options.allowExternalFiles;
  return loadXModel(path, xOptions);
}

}  // namespace

std::span<const ModelFormat> modelFormats() {
  static constexpr std::array<ModelFormat, 4> formats{{
      {kNativeExtension, "skinview native model (JSON)", &loadNative},
      {kGltfExtension, "glTF 2.0 (JSON, embedded or external buffers)", &loadGltf},
      {kGlbExtension, "glTF 2.0 binary", &loadGltf},
      {kXExtension, "DirectX .x (text, binary, compressed)", &loadX},
  }};
  return formats;
}

std::string supportedModelExtensions() {
  std::string list;
  for (const ModelFormat& f : modelFormats()) list += (list.empty() ? "" : ", ") + std::string(f.extension);
  return list;
}

Result<scene::SkinnedModel> loadModel(const std::filesystem::path& path, const ModelLoadOptions& options) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const ModelFormat& f : modelFormats()) {
    if (name.size() >= f.extension.size() && name.ends_with(f.extension)) return f.load(path, options);
  }
  return makeError(path.string() + ": unknown model file type (supported: " + supportedModelExtensions() + ")");
}

}  // namespace skinview::model
