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

}  // namespace skinview::anim
