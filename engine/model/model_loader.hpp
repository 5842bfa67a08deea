#pragma once
// Model loading by file name: the one place that maps a file name ending to a
// loader. Adding a format means adding a row to modelFormats().
#include <filesystem>
#include <span>
#include <string>
#include <string_view>

#include "engine/scene/skinned_model.hpp"
#include "engine/util/result.hpp"
#include "engine/util/worker_pool.hpp"

namespace skinview::model {

// Options every loader receives; each uses what applies to its format.
struct ModelLoadOptions {
  bool keepWeights = false;         // glTF: keep weights whose sum is not 1 as they are
  bool allowExternalFiles = false;  // glTF: let buffer/image URIs reach outside the model's folder
  WorkerPool* pool = nullptr;       // glTF: decodes the images, one per thread (not owned; null: the caller)
};

struct ModelFormat {
  std::string_view extension;  // the file name ending, lower case, with the dot
  std::string_view description;
  Result<scene::SkinnedModel> (*load)(const std::filesystem::path& path, const ModelLoadOptions& options);
};

// The supported formats, in the order error messages list them.
std::span<const ModelFormat> modelFormats();

// The supported endings as "a, b" for messages.
std::string supportedModelExtensions();

// Loads `path` with the loader its name ending selects (case-insensitive).
// An unknown ending is an error naming the file and the supported endings.
Result<scene::SkinnedModel> loadModel(const std::filesystem::path& path, const ModelLoadOptions& options = {});

}  // namespace skinview::model
