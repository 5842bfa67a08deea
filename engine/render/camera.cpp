#include "engine/render/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace skinview::render {

glm::vec3 OrbitCamera::eye() const {
  const float az = glm::radians(azimuthDegrees);
  const float el = glm::radians(elevationDegrees);
  return target + distance * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
}

glm::mat4 OrbitCamera::view() const {
  // Straight up or down, +y is no longer a usable up vector.
  const glm::vec3 up = std::abs(elevationDegrees) > 89.0f ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
  return glm::lookAt(eye(), target, up);
}

glm::mat4 OrbitCamera::projection(float aspect) const {
  return glm::perspective(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

OrbitCamera frameBounds(const scene::Bounds& bounds, float aspect, float azimuthDegrees, float elevationDegrees,
                        float fovYDegrees, float margin) {
  OrbitCamera camera;
  camera.target = bounds.center();
  camera.azimuthDegrees = azimuthDegrees;
  camera.elevationDegrees = elevationDegrees;
  camera.fovYDegrees = fovYDegrees;
  const float radius = std::max(bounds.radius(), 1e-4f) * std::max(margin, 1.0f);
  const float halfY = glm::radians(fovYDegrees) * 0.5f;
  const float halfX = std::atan(std::tan(halfY) * aspect);
  // A sphere of radius r fits a cone of half-angle a from distance r / sin(a).
  camera.distance = radius / std::sin(std::min(halfX, halfY));
  camera.nearPlane = std::max(camera.distance - 2.0f * radius, camera.distance * 0.01f);
  camera.farPlane = camera.distance + 2.0f * radius;
  return camera;
}

}  // namespace skinview::render
