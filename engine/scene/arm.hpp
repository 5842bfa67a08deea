#pragma once
// The built-in arm, made by code, deterministically: upper arm, forearm, hand
// and fingers as one skinned tube mesh, with a looping bicep-flex animation.
#include "engine/scene/skinned_model.hpp"

namespace skinview::scene {

SkinnedModel makeArmModel();

}  // namespace skinview::scene
