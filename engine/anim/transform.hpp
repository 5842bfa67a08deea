#pragma once
// Local bone transforms and the quaternion operations the animation runtime
// relies on, each with an explicit contract (GLM's own slerp and mix differ in
// details such as the shortest-arc rule between versions).
#include <optional>
#include <string>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skinview::anim {

// Translation * rotation * scale, applied to a point in that order from the
// right (scale first). Rotation is a unit quaternion.
struct Transform {
  glm::quat rotation{1.0f, 0.0f, 0.0f, 0.0f};  // w, x, y, z
  glm::vec3 translation{0.0f};
  glm::vec3 scale{1.0f};

  glm::mat4 matrix() const;
  bool hasScale() const;  // any scale component differs from 1 by more than 1e-6
};

// `m` (an affine matrix: last row 0, 0, 0, 1) as translation, rotation and
// scale. A mirror becomes a negative x scale. Returns the reason when it
// cannot be one: a non-finite number, a projective last row, a singular
// matrix, or shear (which a TRS bone cannot hold).
std::optional<std::string> decomposeMatrix(const glm::mat4& m, Transform& out);

// Spherical linear interpolation along the shortest arc: q and -q are the same
// rotation, so b is negated when dot(a, b) < 0. Returns a unit quaternion;
// t = 0 gives a (up to sign), t = 1 gives b (up to sign), with constant
// angular speed in between. Near-parallel inputs fall back to normalised lerp.
glm::quat slerpShortest(const glm::quat& a, const glm::quat& b, float t);

}  // namespace skinview::anim
