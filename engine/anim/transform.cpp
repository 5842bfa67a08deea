#include "engine/anim/transform.hpp"

#include <algorithm>
#include <cmath>

namespace skinview::anim {

glm::mat4 Transform::matrix() const {
  glm::mat4 m = glm::mat4_cast(rotation);
  m[0] *= scale.x;
  m[1] *= scale.y;
  m[2] *= scale.z;
  m[3] = glm::vec4(translation, 1.0f);
  return m;
}

bool Transform::hasScale() const {
  return std::abs(scale.x - 1.0f) > 1e-6f || std::abs(scale.y - 1.0f) > 1e-6f || std::abs(scale.z - 1.0f) > 1e-6f;
}

glm::quat slerpShortest(const glm::quat& a, const glm::quat& b, float t) {
  float cosTheta = glm::dot(a, b);
  glm::quat target = b;
  if (cosTheta < 0.0f) {
    target = -b;
    cosTheta = -cosTheta;
  }
  if (cosTheta > 0.9995f) return glm::normalize(a * (1.0f - t) + target * t);
  const float theta = std::acos(std::min(cosTheta, 1.0f));
  const float sinTheta = std::sin(theta);
  const float wa = std::sin((1.0f - t) * theta) / sinTheta;
  const float wb = std::sin(t * theta) / sinTheta;
  return glm::normalize(a * wa + target * wb);
}

std::optional<std::string> decomposeMatrix(const glm::mat4& m, Transform& out) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return std::string("has a non-finite number");
    }
  }
  if (std::abs(m[0][3]) > 1e-6f || std::abs(m[1][3]) > 1e-6f || std::abs(m[2][3]) > 1e-6f ||
      std::abs(m[3][3] - 1.0f) > 1e-6f) {
    return std::string("its last row is not (0, 0, 0, 1)");
  }
  Transform t;
  t.translation = glm::vec3(m[3]);
  const glm::vec3 cols[3] = {glm::vec3(m[0]), glm::vec3(m[1]), glm::vec3(m[2])};
  t.scale = {glm::length(cols[0]), glm::length(cols[1]), glm::length(cols[2])};
  if (t.scale.x == 0.0f || t.scale.y == 0.0f || t.scale.z == 0.0f) return std::string("is singular");
  if (glm::dot(glm::cross(cols[0], cols[1]), cols[2]) < 0.0f) t.scale.x = -t.scale.x;  // a mirror
  const glm::mat3 r(cols[0] / t.scale.x, cols[1] / t.scale.y, cols[2] / t.scale.z);
  const float shear = std::max({std::abs(glm::dot(r[0], r[1])), std::abs(glm::dot(r[0], r[2])), std::abs(glm::dot(r[1], r[2]))});
  if (shear > 1e-4f) return std::string("has shear, which a TRS bone cannot hold");
  t.rotation = glm::normalize(glm::quat_cast(r));
  out = t;
  return std::nullopt;
}

}  // namespace skinview::anim
