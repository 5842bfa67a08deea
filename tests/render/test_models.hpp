#pragma once
// The models the render tests draw, by name: "arm", "chain64" (the 64-bone
// chain rig), or a path under ../shared/models. Header-only: it uses the test
// executable's SKINVIEW_SOURCE_DIR.
#include <gtest/gtest.h>

#include <filesystem>
#include <memory>
#include <string>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/chain_rig.hpp"
#include "engine/scene/skinned_model.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"

namespace skinview::testing {

inline Result<scene::SkinnedModel> loadTestModel(const std::string& name) {
  if (name == "arm") return scene::makeArmModel();
  if (name == "chain64") return scene::makeChainRig(64);
  return model::loadGltfModel(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "../shared/models" / name);
}

// The runtime of a loaded `model`, shared as `skinview render` holds it;
// null, with a test failure, when the model or its runtime failed.
inline std::shared_ptr<scene::SkinnedRuntime> sharedRuntime(Result<scene::SkinnedModel> model) {
  if (!model) {
    ADD_FAILURE() << model.error();
    return nullptr;
  }
  Result<scene::SkinnedRuntime> built = scene::buildSkinnedRuntime(std::move(*model));
  if (!built) {
    ADD_FAILURE() << built.error();
    return nullptr;
  }
  return std::make_shared<scene::SkinnedRuntime>(std::move(built).value());
}

}  // namespace skinview::testing
