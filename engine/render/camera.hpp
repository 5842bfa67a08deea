#pragma once
// An orbit camera and automatic framing of bounds.
#include <glm/glm.hpp>

#include "engine/scene/mesh.hpp"

namespace skinview::render {

// A camera orbiting `target`. Angles in degrees: azimuth about +y from +z
// toward +x, elevation above the xz plane. Distance in scene units.
struct OrbitCamera {
  glm::vec3 target{0.0f};
  float azimuthDegrees = 35.0f;
  float elevationDegrees = 20.0f;
  float distance = 5.0f;
  float fovYDegrees = 40.0f;
  float nearPlane = 0.1f;
  float farPlane = 100.0f;

  glm::vec3 eye() const;
  glm::mat4 view() const;
  // Right-handed, clip z in [0, w], clip y up (the viewport flips it; see gpu/pipeline.hpp).
  glm::mat4 projection(float aspect) const;
};

// A camera at the given angles, as close as it can be while all eight corners
// of `bounds` stay inside both the horizontal and the vertical field of view
// (with `margin` >= 1 of room), and near/far planes just around the box.
OrbitCamera frameBounds(const scene::Bounds& bounds, float aspect, float azimuthDegrees = 35.0f,
                        float elevationDegrees = 20.0f, float fovYDegrees = 40.0f, float margin = 1.05f);

}  // namespace skinview::render
