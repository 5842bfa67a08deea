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

glm::quat nlerpShortest(const glm::quat& a, const glm::quat& b, float t) {
  const glm::quat target = glm::dot(a, b) < 0.0f ? -b : b;
  return glm::normalize(a * (1.0f - t) + target * t);
}

float angleBetween(const glm::quat& a, const glm::quat& b) {
  const float d = std::min(std::abs(glm::dot(glm::normalize(a), glm::normalize(b))), 1.0f);
  return 2.0f * std::acos(d);
}

}  // namespace skinview::anim
