#include "engine/anim/pose.hpp"

#include <string>

namespace skinview::anim {
namespace {

Result<void> sizeMismatch(const char* job, size_t a, size_t b) {
  return makeError(std::string(job) + ": span sizes differ (" + std::to_string(a) + " and " + std::to_string(b) + ")");
}

}  // namespace

Result<void> localToModel(std::span<const int32_t> parents, std::span<const Transform> local,
                          std::span<glm::mat4> model, const glm::mat4& root) {
  if (parents.size() != local.size()) return sizeMismatch("localToModel", parents.size(), local.size());
  if (model.size() != local.size()) return sizeMismatch("localToModel", model.size(), local.size());
  for (size_t i = 0; i < local.size(); ++i) {
    const int32_t parent = parents[i];
    if (parent >= static_cast<int64_t>(i)) {
      return makeError("localToModel: bone " + std::to_string(i) + " has parent " + std::to_string(parent) +
                       ", not listed before it");
    }
    const glm::mat4 localMatrix = local[i].matrix();
    model[i] = (parent < 0 ? root : model[static_cast<size_t>(parent)]) * localMatrix;
  }
  return {};
}

Result<void> buildPalette(std::span<const glm::mat4> model, std::span<const glm::mat4> inverseBind,
                          std::span<glm::mat4> palette) {
  if (model.size() != inverseBind.size()) return sizeMismatch("buildPalette", model.size(), inverseBind.size());
  if (palette.size() != model.size()) return sizeMismatch("buildPalette", palette.size(), model.size());
  for (size_t i = 0; i < model.size(); ++i) palette[i] = model[i] * inverseBind[i];
  return {};
}

Result<void> toPaletteRows(std::span<const glm::mat4> palette, std::span<PaletteRows> rows) {
  if (palette.size() != rows.size()) return sizeMismatch("toPaletteRows", palette.size(), rows.size());
  for (size_t i = 0; i < palette.size(); ++i) {
    const glm::mat4& m = palette[i];  // column-major: m[column][row]
    for (int r = 0; r < 3; ++r) rows[i].rows[r] = glm::vec4(m[0][r], m[1][r], m[2][r], m[3][r]);
  }
  return {};
}

Result<void> blendPoses(std::span<const Transform> a, std::span<const Transform> b, float weight,
                        std::span<Transform> out) {
  if (a.size() != b.size()) return sizeMismatch("blendPoses", a.size(), b.size());
  if (out.size() != a.size()) return sizeMismatch("blendPoses", out.size(), a.size());
  for (size_t i = 0; i < a.size(); ++i) {
    out[i].rotation = nlerpShortest(a[i].rotation, b[i].rotation, weight);
    out[i].translation = glm::mix(a[i].translation, b[i].translation, weight);
    out[i].scale = glm::mix(a[i].scale, b[i].scale, weight);
  }
  return {};
}

}  // namespace skinview::anim
