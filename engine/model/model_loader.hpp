#pragma once
// Model loading by file name: the one place that maps a file name ending to a
// loader. Adding a format (glTF) means adding a row to modelFormats().
//
// Header-only for now because engine/CMakeLists.txt lists no model_loader.cpp;
// move the bodies to a .cpp when a loader with heavier includes joins.
#include <algorithm>
#include <array>
#include <cctype>
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "engine/model/native_format.hpp"
#include "engine/scene/skinned_model.hpp"
#include "engine/util/result.hpp"

namespace skinview::model {

struct ModelFormat {
  std::string_view extension;  // the file name ending, lower case, with the dot
  std::string_view description;
  Result<scene::SkinnedModel> (*load)(const std::filesystem::path& path);
};

inline Result<scene::SkinnedModel> loadNativeModelDefault(const std::filesystem::path& path) {
  return loadNativeModel(path);
}

// The supported formats, in the order error messages list them.
inline std::span<const ModelFormat> modelFormats() {
  static constexpr std::array<ModelFormat, 1> formats{{
      {kNativeExtension, "skinview native model (JSON)", &loadNativeModelDefault},
  }};
  return formats;
}

// The supported endings as "a, b" for messages.
inline std::string supportedModelExtensions() {
  std::string list;
  for (const ModelFormat& f : modelFormats()) list += (list.empty() ? "" : ", ") + std::string(f.extension);
  return list;
}

// Loads `path` with the loader its name ending selects (case-insensitive).
// An unknown ending is an error naming the file and the supported endings.
inline Result<scene::SkinnedModel> loadModel(const std::filesystem::path& path) {
  std::string name = path.filename().string();
  std::transform(name.begin(), name.end(), name.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  for (const ModelFormat& f : modelFormats()) {
    if (name.size() >= f.extension.size() && name.ends_with(f.extension)) return f.load(path);
  }
  return makeError(path.string() + ": unknown model file type (supported: " + supportedModelExtensions() + ")");
}

}  // namespace skinview::model
