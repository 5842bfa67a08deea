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
  camera.distance = 1.0f;
  const float tanY = std::tan(glm::radians(fovYDegrees) * 0.5f);
  const float tanX = tanY * aspect;
  const float m = std::max(margin, 1.0f);
  // The eight corners in the camera's basis, relative to the target: a corner
  // (x, y, z) (z toward the camera) is seen at depth d - z from distance d, so
  // it is inside the view when |x| <= tanX (d - z) and |y| <= tanY (d - z).
  const glm::mat4 view = camera.view();
  float distance = 1e-4f, nearest = 0.0f, farthest = 0.0f;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner{(i & 1) ? bounds.max.x : bounds.min.x, (i & 2) ? bounds.max.y : bounds.min.y,
                           (i & 4) ? bounds.max.z : bounds.min.z};
    const glm::vec3 c = glm::mat3(view) * (corner - camera.target);
    distance = std::max({distance, m * std::abs(c.x) / tanX + c.z, m * std::abs(c.y) / tanY + c.z});
    nearest = std::max(nearest, c.z);
    farthest = std::min(farthest, c.z);
  }
  camera.distance = distance;
  const float radius = std::max(bounds.radius(), 1e-4f);
  camera.nearPlane = std::max(distance - nearest - 0.05f * radius, distance * 0.01f);
  camera.farPlane = distance - farthest + 0.05f * radius;
  return camera;
}

}  // namespace skinview::render
