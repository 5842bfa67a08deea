#pragma once
// An orbit camera and automatic framing of bounds (no Vulkan: the renderer,
// the viewer and the command line share it).
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "engine/scene/mesh.hpp"
#include "engine/view/defaults.hpp"

namespace skinview::view {

// A camera orbiting `target`. Angles in degrees: azimuth about +y from +z
// toward +x, elevation above the xz plane (-90 to 90: straight up or down the
// image's up is the direction of increasing elevation, so a top view keeps
// the orientation of its azimuth). Distance in scene units.
struct OrbitCamera {
  glm::vec3 target{0.0f};
  float azimuthDegrees = kDefaultAzimuthDegrees;
  float elevationDegrees = kDefaultElevationDegrees;
  float distance = 5.0f;
  float fovYDegrees = kDefaultFovYDegrees;
  float nearPlane = 0.1f;
  float farPlane = 100.0f;

  glm::vec3 eye() const;
  glm::mat4 view() const;
  // Right-handed, clip z in [0, w], clip y up (the renderer's viewport flips it: engine/gpu/pipeline.hpp).
  glm::mat4 projection(float aspect) const;
};

// A camera at the given angles, as close as it can be while all eight corners
// of `bounds` stay inside both the horizontal and the vertical field of view
// (with `margin` >= 1 of room), and near/far planes just around the box.
OrbitCamera frameBounds(const scene::Bounds& bounds, float aspect, float azimuthDegrees = kDefaultAzimuthDegrees,
                        float elevationDegrees = kDefaultElevationDegrees, float fovYDegrees = kDefaultFovYDegrees,
                        float margin = 1.05f);

// One distance for a camera that orbits: the largest frameBounds distance over
// `azimuths` (degrees; the result has the first), with near and far planes
// around the bounds' sphere, so that no azimuth clips the box.
OrbitCamera frameBoundsOrbit(const scene::Bounds& bounds, float aspect, std::span<const float> azimuths,
                             float elevationDegrees, float fovYDegrees, float margin = 1.05f);

// A camera at an explicit distance from the bounds' centre, near and far
// planes around the box (near at least a thousandth of the distance when the
// camera is inside it).
OrbitCamera aimCamera(const scene::Bounds& bounds, float azimuthDegrees, float elevationDegrees, float distance,
                      float fovYDegrees);

// Moves the near and far planes out (never in) so that all of `box` is
// between them: extra geometry drawn with the model, such as a ground grid.
// The near plane stays at least 1/1000 of the distance.
void includeInDepthRange(OrbitCamera& camera, const scene::Bounds& box);

// Named viewpoints: front (+z, the way glTF models face), back, left, right
// (and side, the same as right), top, bottom, three-quarter (azimuth 35,
// elevation 20).
struct CameraPreset {
  std::string_view name;
  float azimuthDegrees;
  float elevationDegrees;
};
std::span<const CameraPreset> cameraPresets();
std::optional<CameraPreset> findCameraPreset(std::string_view name);

}  // namespace skinview::view
