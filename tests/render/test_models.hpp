#pragma once
// The models the render tests draw, by name: "arm", "chain64" (the 64-bone
// chain rig), or a path under ../shared/models. Header-only: it uses the test
// executable's SKINVIEW_SOURCE_DIR.
#include <filesystem>
#include <string>

#include "engine/model/gltf_loader.hpp"
#include "engine/scene/arm.hpp"
#include "engine/scene/chain_rig.hpp"
#include "engine/scene/skinned_model.hpp"
#include "engine/util/result.hpp"

namespace skinview::testing {

inline Result<scene::SkinnedModel> loadTestModel(const std::string& name) {
  if (name == "arm") return scene::makeArmModel();
  if (name == "chain64") return scene::makeChainRig(64);
  return model::loadGltfModel(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "../shared/models" / name);
}

}  // namespace skinview::testing
