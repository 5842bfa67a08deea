#pragma once
// The one place where DirectX's conventions meet the engine's
// (docs/x-import.md, "Conventions"):
//   D3D     left-handed, row vectors (v' = v M), matrices stored row by row
//           with the translation in the fourth row;
//   engine  right-handed, column vectors, glm's column-major matrices.
// A mirror of z, S = diag(1, 1, -1, 1), maps one to the other: a point
// (x, y, z) becomes (x, y, -z) and a matrix M becomes S M^T S. Mirroring
// reverses the winding, so faces are reversed too (x_model.cpp).
// Rotation keys: the file stores (w, x, y, z) of the conjugate of the
// rotation that D3DXMatrixRotationQuaternion turns into the frame matrix (so
// every exporter in assimp-testmodels writes them; tested against the frame
// matrices), which mirrored is glm::quat(w, x, y, -z).
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skinview::model::x {

inline glm::vec3 pointFromX(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(-z)};
}

// 16 numbers as the file stores them (row by row, row vectors).
inline glm::mat4 matrixFromX(const double* m) {
  glm::mat4 t;
  for (int row = 0; row < 4; ++row) {
    for (int col = 0; col < 4; ++col) t[row][col] = static_cast<float>(m[row * 4 + col]);  // glm: t[column][row] = M^T
  }
  const glm::mat4 s(glm::vec4(1, 0, 0, 0), glm::vec4(0, 1, 0, 0), glm::vec4(0, 0, -1, 0), glm::vec4(0, 0, 0, 1));
  return s * t * s;
}

inline glm::quat rotationFromX(double w, double x, double y, double z) {
  return glm::quat(static_cast<float>(w), static_cast<float>(x), static_cast<float>(y), static_cast<float>(-z));
}

inline glm::vec3 scaleFromX(double x, double y, double z) {
  return {static_cast<float>(x), static_cast<float>(y), static_cast<float>(z)};
}

}  // namespace skinview::model::x
