#pragma once
// The MODEL argument of the model commands (info, pose, export-native): a
// model file loaded by its name ending (engine/model/model_loader.hpp), or the
// built-in arm when none is given.
#include <string>

#include <CLI/CLI.hpp>

#include "engine/scene/skinned_model.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"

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
};

// Adds MODEL and --keep-weights to `cmd`.
void addModelArguments(CLI::App& cmd, ModelArguments& args);

// `args.path` empty: the built-in arm. Otherwise the loader's message on
// failure (it names the file). The importer's notes stay in
// model.importNotes; printImportNotes shows them.
Result<ModelSource> loadModelArgument(const ModelArguments& args);

// The importer's notes, one "note: ..." line each, on stderr.
void printImportNotes(const ModelSource& source);

// "available: 0 'walk', 1 'run'" (or that there are none), for messages.
std::string listAnimations(const scene::SkinnedRuntime& runtime);

// --anim NAME|INDEX: an exact name first (a model may name an animation "1"),
// then an index; the error lists the available animations.
Result<size_t> findAnimation(const scene::SkinnedRuntime& runtime, const std::string& anim);

}  // namespace skinview::app
