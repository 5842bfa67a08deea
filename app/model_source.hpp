#pragma once
// The MODEL argument of the model commands (info, pose, export-native): a
// model file loaded by its name ending (engine/model/model_loader.hpp), or the
// built-in arm when none is given.
#include <string>

#include <CLI/CLI.hpp>

#include "engine/scene/skinned_model.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/util/worker_pool.hpp"

namespace skinview::app {

struct ModelSource {
  scene::SkinnedModel model;
  std::string label;  // for messages: the path, or "the built-in arm"
  std::string path;   // the file, empty for the built-in arm
};

// The MODEL positional and the load options every model command takes.
struct ModelArguments {
  std::string path;  // empty: the built-in arm
  bool keepWeights = false;
  bool allowExternalFiles = false;  // the command's --allow-external-files
};

// The help text of --allow-external-files, shared by the global option and
// the commands' own.
inline constexpr const char* kAllowExternalFilesHelp =
    "glTF: let buffer and image URIs read files outside the model's folder (absolute paths, '..', symbolic "
    "links that lead out); default: refuse them";

// Adds MODEL, --keep-weights and --allow-external-files to `cmd`.
void addModelArguments(CLI::App& cmd, ModelArguments& args);

// Adds the global --allow-external-files (given before the command word) to
// the top-level app. It applies to every model the process loads, as the
// command's own flag does to that command's model.
void addGlobalModelOptions(CLI::App& app);

// `args.path` empty: the built-in arm. Otherwise the loader's message on
// failure (it names the file). External files are allowed when the command's
// or the global --allow-external-files was given. The importer's notes stay
// in model.importNotes; printImportNotes shows them. `pool` (not owned; null:
// this thread) decodes a glTF's images, one per thread.
Result<ModelSource> loadModelArgument(const ModelArguments& args, WorkerPool* pool = nullptr);

// The importer's notes, one "note: ..." line each, on stderr, and
// kKeepWeightsHint when the importer renormalised weights.
void printImportNotes(const ModelSource& source);

// How to keep the weights an importer renormalised (SkinnedModel::
// renormalisedVertices), in this command line's terms.
inline constexpr const char* kKeepWeightsHint = "--keep-weights loads the weights as the file has them";

// "available: 0 'walk', 1 'run'" (or that there are none), for messages.
std::string listAnimations(const scene::SkinnedRuntime& runtime);

// --anim NAME|INDEX: an exact name first (a model may name an animation "1"),
// then an index; the error lists the available animations.
Result<size_t> findAnimation(const scene::SkinnedRuntime& runtime, const std::string& anim);

}  // namespace skinview::app
