#pragma once
// The one definition of what a picture looks like when the caller chooses
// nothing: `skinview render`, `view`, `compare` and an embedding program all
// start from these.
#include <glm/glm.hpp>

namespace skinview::view {

// Clear colour: a dark blue-grey, RGBA in [0, 1], written to the image as is.
inline const glm::vec4 kDefaultBackground{0.11f, 0.12f, 0.14f, 1.0f};

// The camera: degrees about +y from +z toward +x, degrees above the ground,
// and the vertical field of view in degrees (view/camera.hpp's OrbitCamera).
inline constexpr float kDefaultAzimuthDegrees = 20.0f;
inline constexpr float kDefaultElevationDegrees = 15.0f;
inline constexpr float kDefaultFovYDegrees = 40.0f;

}  // namespace skinview::view
