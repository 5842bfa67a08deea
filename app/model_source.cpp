#include "app/model_source.hpp"

#include <algorithm>
#include <charconv>

#include <fmt/core.h>

#include "app/messages.hpp"
#include "engine/model/model_loader.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/chain_rig.hpp"

namespace skinview::app {
namespace {

// The global --allow-external-files, set once while the command line is parsed.
bool globalAllowExternalFiles = false;

}  // namespace

void addGlobalModelOptions(CLI::App& app) {
  app.add_flag("--allow-external-files", globalAllowExternalFiles, kAllowExternalFilesHelp);
}

void addModelArguments(CLI::App& cmd, ModelArguments& args) {
  cmd.add_option("model", args.path,
                 "Model file (" + model::supportedModelExtensions() +
                     "), or builtin:arm, builtin:chainN (a chain of N bones, 2..1024), builtin:chainN:V (the chain with about V "
                     "vertices, for scaling tests); default: the built-in arm");
  cmd.add_flag("--keep-weights", args.keepWeights,
               "glTF: keep skin weights that do not sum to 1 as they are (default: renormalise them)");
  cmd.add_flag("--allow-external-files", args.allowExternalFiles, kAllowExternalFilesHelp);
}

Result<ModelSource> loadModelArgument(const ModelArguments& args, WorkerPool* pool) {
  const std::string& path = args.path;
  if (path.empty() || path == "builtin:arm") return ModelSource{scene::makeArmModel(), "the built-in arm", ""};
  if (path.rfind("builtin:", 0) == 0) {
    // builtin:chainN or builtin:chainN:V (N bones, about V vertices).
    const std::string name = path.substr(8);
    const char* const last = name.data() + name.size();
    uint32_t bones = 0;
    size_t vertices = 0;
    auto [end, ec] = std::from_chars(name.data() + std::min<size_t>(5, name.size()), last, bones);
    if (ec == std::errc() && end != last && *end == ':') {
      auto [vend, vec] = std::from_chars(end + 1, last, vertices);
      if (vec != std::errc() || vertices == 0 || vertices > scene::kMaxChainVertices) vend = nullptr;
      end = vend;
    }
    if (name.rfind("chain", 0) == 0 && ec == std::errc() && end == last && bones >= 2 && bones <= anim::kMaxBones) {
      if (vertices == 0) {
        return ModelSource{scene::makeChainRig(bones), "the built-in " + std::to_string(bones) + "-bone chain", ""};
      }
      scene::SkinnedModel chain = scene::makeChainRigWithVertices(bones, vertices);
      const std::string label = fmt::format("the built-in {}-bone chain of {} vertices", bones, chain.mesh.vertices.size());
      return ModelSource{std::move(chain), label, ""};
    }
    return makeError("'" + path + "': no such built-in model (builtin:arm, builtin:chainN with N from 2 to " +
                     std::to_string(anim::kMaxBones) + ", builtin:chainN:V with V vertices from 1 to " +
                     std::to_string(scene::kMaxChainVertices) + ")");
  }
  model::ModelLoadOptions options;
  options.keepWeights = args.keepWeights;
  options.allowExternalFiles = args.allowExternalFiles || globalAllowExternalFiles;
  options.pool = pool;
  Result<scene::SkinnedModel> model = model::loadModel(path, options);
  if (!model && model.errorKind() == ErrorKind::NotPermitted) {
    return makeError(model.error() + "; pass --allow-external-files to allow it");
  }
  if (!model) return model.failure();
  return ModelSource{std::move(model).value(), path, path};
}

void printImportNotes(const ModelSource& source) {
  for (const std::string& note : source.model.importNotes) printNote(note);
  if (source.model.renormalisedVertices > 0) printNote(kKeepWeightsHint);
}

std::string listAnimations(const scene::SkinnedRuntime& runtime) {
  if (runtime.animations.empty()) return "the model has no animations";
  std::string list = "available:";
  for (size_t i = 0; i < runtime.animations.size(); ++i) {
    list += fmt::format("{} {} '{}'", i ? "," : "", i, runtime.animations[i].name);
  }
  return list;
}

// --anim NAME|INDEX: an exact name first (a model may name an animation "1"),
// then an index.
Result<size_t> findAnimation(const scene::SkinnedRuntime& runtime, const std::string& anim) {
  for (size_t i = 0; i < runtime.animations.size(); ++i) {
    if (runtime.animations[i].name == anim) return i;
  }
  size_t index = 0;
  auto [end, ec] = std::from_chars(anim.data(), anim.data() + anim.size(), index);
  if (!anim.empty() && ec == std::errc() && end == anim.data() + anim.size() && index < runtime.animations.size()) {
    return index;
  }
  return makeError("--anim '" + anim + "': no such animation (" + listAnimations(runtime) + ")");
}

}  // namespace skinview::app
