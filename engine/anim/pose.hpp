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

}  // namespace skinview::anim
