#include "tests/support/pose_jobs.hpp"

#include <algorithm>
#include <cmath>
#include <string>

namespace skinview::anim {
namespace {

Result<void> sizeMismatch(const char* job, size_t a, size_t b) {
  return makeError(std::string(job) + ": span sizes differ (" + std::to_string(a) + " and " + std::to_string(b) + ")");
}

}  // namespace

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

glm::quat nlerpShortest(const glm::quat& a, const glm::quat& b, float t) {
  const glm::quat target = glm::dot(a, b) < 0.0f ? -b : b;
  return glm::normalize(a * (1.0f - t) + target * t);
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

float angleBetween(const glm::quat& a, const glm::quat& b) {
  const float d = std::min(std::abs(glm::dot(glm::normalize(a), glm::normalize(b))), 1.0f);
  return 2.0f * std::acos(d);
}

}  // namespace skinview::anim
