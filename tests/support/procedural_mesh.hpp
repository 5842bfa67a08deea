#pragma once
// Meshes made by code, deterministically (the same bytes on every machine):
// the static arm of the first renderer's tests. Test support
// (skinview_cpu_test_support, moved out of engine/scene: no product code uses
// it), in the namespace of the meshes it makes.
#include <span>

#include "engine/scene/mesh.hpp"

namespace skinview::scene {

// One sample of a tube's centre line.
struct TubeSample {
  glm::vec3 point;  // centre, object space
  float radius;     // > 0
};

// A closed tube swept along `path` (at least two samples, consecutive points
// distinct), with `sides` vertices per ring (>= 3) and hemispherical end caps
// of `capRings` rings each. Frames are parallel-transported along the path, so
// the tube does not twist. Fewer samples or sides give an empty mesh.
Mesh makeSweptTube(std::span<const TubeSample> path, uint32_t sides, uint32_t capRings);

// The static built-in scene until the animated arm exists: an arm bent at the
// elbow (upper arm along +x, forearm along +y), tapering to the wrist.
Mesh makeStaticArmMesh();

}  // namespace skinview::scene
