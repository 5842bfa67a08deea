#pragma once
// Animation jobs that only the tests use, moved out of engine/anim (no product
// code calls them): palette building, pose blending, playback clocks and the
// angle between two rotations. Test support in the namespace of the module it
// serves; sizes are checked as engine/anim/pose.hpp checks them.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/anim/transform.hpp"
#include "engine/util/result.hpp"

namespace skinview::anim {

// One skinning matrix as the vs_1_1 constant file holds it: three rows of the
// 3x4 affine matrix, so that m4x3 (three dp4 against the rows) transforms a
// position (x, y, z, 1).
struct PaletteRows {
  glm::vec4 rows[3];
};
static_assert(sizeof(PaletteRows) == 48);

// palette[i] = model[i] * inverseBind[i], as full matrices.
Result<void> buildPalette(std::span<const glm::mat4> model, std::span<const glm::mat4> inverseBind,
                          std::span<glm::mat4> palette);

// The rows of each matrix in `palette` (the bottom row, 0 0 0 1, is dropped).
Result<void> toPaletteRows(std::span<const glm::mat4> palette, std::span<PaletteRows> rows);

// Normalised linear interpolation along the shortest arc (for pose blending).
glm::quat nlerpShortest(const glm::quat& a, const glm::quat& b, float t);

// Blends two poses of the same skeleton: rotation by shortest-arc nlerp,
// translation and scale by lerp; weight 0 gives a, 1 gives b.
Result<void> blendPoses(std::span<const Transform> a, std::span<const Transform> b, float weight,
                        std::span<Transform> out);

// The rotation angle between two rotations, in radians, in [0, pi].
float angleBetween(const glm::quat& a, const glm::quat& b);

}  // namespace skinview::anim
