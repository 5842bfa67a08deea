#pragma once
// Pose jobs: small functions over spans that own nothing. Sizes are checked
// (cheaply) on every call; the data itself (parents order) was validated when
// the skeleton was built.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "engine/anim/transform.hpp"
#include "engine/util/result.hpp"

namespace skinview::anim {

// Model-space matrices from local transforms in one pass over the
// parents-first order: model[i] = model[parent[i]] * local[i], and
// model[root] = root * local[root].
// Requires parents.size() == local.size() == model.size() and parent[i] < i.
Result<void> localToModel(std::span<const int32_t> parents, std::span<const Transform> local,
                          std::span<glm::mat4> model, const glm::mat4& root = glm::mat4(1.0f));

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

// Blends two poses of the same skeleton: rotation by shortest-arc nlerp,
// translation and scale by lerp; weight 0 gives a, 1 gives b.
Result<void> blendPoses(std::span<const Transform> a, std::span<const Transform> b, float weight,
                        std::span<Transform> out);

}  // namespace skinview::anim
