#include "engine/view/camera.hpp"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

namespace skinview::view {

glm::vec3 OrbitCamera::eye() const {
  const float az = glm::radians(azimuthDegrees);
  const float el = glm::radians(elevationDegrees);
  return target + distance * glm::vec3(std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az));
}

glm::mat4 OrbitCamera::view() const {
  // The derivative of eye() with respect to elevation: perpendicular to the
  // view direction at every angle, +y at elevation 0, and still defined
  // straight up or down, where +y is parallel to the view.
  const float az = glm::radians(azimuthDegrees);
  const float el = glm::radians(elevationDegrees);
  const glm::vec3 up(-std::sin(el) * std::sin(az), std::cos(el), -std::sin(el) * std::cos(az));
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

}  // namespace skinview::view

namespace skinview::view {
namespace {

// Near and far planes around a sphere of `radius` about the target.
void sphereDepthRange(OrbitCamera& camera, float radius) {
  const float r = std::max(radius, 1e-4f) * 1.05f;
  camera.nearPlane = std::max(camera.distance - r, camera.distance * 0.001f);
  camera.farPlane = camera.distance + r;
}

constexpr CameraPreset kPresets[] = {
    {"front", 0.0f, 0.0f},  {"back", 180.0f, 0.0f}, {"right", 90.0f, 0.0f},   {"side", 90.0f, 0.0f},
    {"left", -90.0f, 0.0f}, {"top", 0.0f, 90.0f},   {"bottom", 0.0f, -90.0f}, {"three-quarter", 35.0f, 20.0f},
};

}  // namespace

OrbitCamera frameBoundsOrbit(const scene::Bounds& bounds, float aspect, std::span<const float> azimuths,
                             float elevationDegrees, float fovYDegrees, float margin) {
  OrbitCamera camera = frameBounds(bounds, aspect, azimuths.empty() ? 0.0f : azimuths[0], elevationDegrees,
                                   fovYDegrees, margin);
  for (float azimuth : azimuths) {
    camera.distance = std::max(
        camera.distance, frameBounds(bounds, aspect, azimuth, elevationDegrees, fovYDegrees, margin).distance);
  }
  sphereDepthRange(camera, bounds.radius());
  return camera;
}

OrbitCamera aimCamera(const scene::Bounds& bounds, float azimuthDegrees, float elevationDegrees, float distance,
                      float fovYDegrees) {
  OrbitCamera camera;
  camera.target = bounds.center();
  camera.azimuthDegrees = azimuthDegrees;
  camera.elevationDegrees = elevationDegrees;
  camera.fovYDegrees = fovYDegrees;
  camera.distance = distance;
  sphereDepthRange(camera, bounds.radius());
  return camera;
}

void includeInDepthRange(OrbitCamera& camera, const scene::Bounds& box) {
  const glm::mat4 view = camera.view();
  float nearest = camera.nearPlane, farthest = camera.farPlane;
  for (int i = 0; i < 8; ++i) {
    const glm::vec3 corner{(i & 1) ? box.max.x : box.min.x, (i & 2) ? box.max.y : box.min.y,
                           (i & 4) ? box.max.z : box.min.z};
    const float depth = -(view * glm::vec4(corner, 1.0f)).z;  // the camera looks down -z
    nearest = std::min(nearest, depth * 0.95f);
    farthest = std::max(farthest, depth * 1.05f);
  }
  camera.nearPlane = std::max(nearest, camera.distance * 0.001f);
  camera.farPlane = std::max(farthest, camera.nearPlane * 2.0f);
}

std::span<const CameraPreset> cameraPresets() { return kPresets; }

std::optional<CameraPreset> findCameraPreset(std::string_view name) {
  for (const CameraPreset& preset : kPresets) {
    if (preset.name == name) return preset;
  }
  return std::nullopt;
}

}  // namespace skinview::view
