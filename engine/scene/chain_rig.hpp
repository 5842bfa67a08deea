#pragma once
// A procedural test rig with many bones: a tube along +y made of `bones`
// segments of one bone each (a parent chain), its vertices weighted between
// the two nearest bones, and a travelling wave that bends every joint. It
// exists to exceed the vs_1_1 constant budget (29 bones of 3 registers in 96
// constants), so that batching is exercised; deterministic.
#include <cstddef>
#include <cstdint>

#include "engine/scene/skinned_model.hpp"

namespace skinview::scene {

// `bones` >= 2 segments of length 0.1, `ringsPerBone` rings of `sides`
// vertices each (>= 3). Animation 0, "wave": 2 s, 21 keys per bone.
SkinnedModel makeChainRig(uint32_t bones = 64, uint32_t ringsPerBone = 4, uint32_t sides = 8);

// The chain with about `vertices` vertices (at least `vertices`, less than a
// ring per bone more): about as many sides as rings, at least 8 sides. For
// the scaling benchmarks (scripts/bench): meshes of any size on any skeleton.
inline constexpr size_t kMaxChainVertices = 16'000'000;
SkinnedModel makeChainRigWithVertices(uint32_t bones, size_t vertices);

}  // namespace skinview::scene
