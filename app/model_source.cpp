#include "app/model_source.hpp"

#include <charconv>

#include <fmt/core.h>

#include "engine/model/model_loader.hpp"
#include "engine/scene/arm.hpp"

namespace skinview::app {

Result<ModelSource> loadModelArgument(const std::string& path) {
  if (path.empty()) return ModelSource{scene::makeArmModel(), "the built-in arm", ""};
  Result<scene::SkinnedModel> model = model::loadModel(path);
  if (!model) return makeError(model.error());
  return ModelSource{std::move(model).value(), path, path};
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
