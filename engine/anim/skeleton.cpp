#include "engine/anim/skeleton.hpp"

#include <cmath>
#include <unordered_set>

#include "engine/anim/pose.hpp"

namespace skinview::anim {
namespace {

std::string boneLabel(const RawSkeleton& raw, size_t i) {
  return "bone " + std::to_string(i) + " '" + raw.bones[i].name + "'";
}

bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::quat& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}
bool finite(const glm::mat4& m) {
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) {
      if (!std::isfinite(m[c][r])) return false;
    }
  }
  return true;
}

}  // namespace

glm::vec3 nativeChildTranslation(float parentLength, const glm::vec3& offset) {
  return glm::vec3(0.0f, parentLength, 0.0f) + offset;
}

Result<void> validateSkeleton(const RawSkeleton& raw) {
  const size_t count = raw.bones.size();
  if (count == 0) return makeError("the skeleton has no bones");
  if (count > kMaxBones) {
    return makeError("the skeleton has " + std::to_string(count) + " bones; at most " + std::to_string(kMaxBones) +
                     " are supported");
  }
  std::unordered_set<std::string> names;
  for (size_t i = 0; i < count; ++i) {
    const RawBone& bone = raw.bones[i];
    if (bone.name.empty()) return makeError("bone " + std::to_string(i) + " has no name");
    if (!names.insert(bone.name).second) return makeError(boneLabel(raw, i) + ": the name is used by an earlier bone");
    if (bone.parent < -1 || bone.parent >= static_cast<int64_t>(count)) {
      return makeError(boneLabel(raw, i) + ": parent index " + std::to_string(bone.parent) + " is out of range (-1 to " +
                       std::to_string(count - 1) + ")");
    }
    if (bone.parent == static_cast<int32_t>(i)) return makeError(boneLabel(raw, i) + " is its own parent (a cycle)");
    if (bone.parent > static_cast<int32_t>(i)) {
      // Walk up from i: if we come back to i it is a cycle, else an ordering fault.
      int32_t at = bone.parent;
      for (size_t steps = 0; at >= 0 && steps <= count; ++steps) {
        if (at == static_cast<int32_t>(i)) {
          return makeError(boneLabel(raw, i) + ": the parent chain leads back to the bone (a cycle)");
        }
        at = raw.bones[static_cast<size_t>(at)].parent;
      }
      return makeError(boneLabel(raw, i) + ": its parent " + boneLabel(raw, static_cast<size_t>(bone.parent)) +
                       " is listed after it; bones must be stored parents first");
    }
    if (!finite(bone.bind.rotation) || !finite(bone.bind.translation) || !finite(bone.bind.scale) ||
        !std::isfinite(bone.length)) {
      return makeError(boneLabel(raw, i) + ": the bind transform has a non-finite value");
    }
    const float norm = glm::length(bone.bind.rotation);
    if (std::abs(norm - 1.0f) > 1e-3f) {
      return makeError(boneLabel(raw, i) + ": the bind rotation is not a unit quaternion (length " +
                       std::to_string(norm) + ")");
    }
  }
  if (!raw.inverseBind.empty()) {
    if (raw.inverseBind.size() != count) {
      return makeError("the skeleton has " + std::to_string(count) + " bones but " +
                       std::to_string(raw.inverseBind.size()) + " inverse bind matrices");
    }
    for (size_t i = 0; i < count; ++i) {
      if (!finite(raw.inverseBind[i])) return makeError(boneLabel(raw, i) + ": the inverse bind matrix is not finite");
    }
  }
  return {};
}

std::optional<uint32_t> Skeleton::findBone(std::string_view name) const {
  for (uint32_t i = 0; i < names.size(); ++i) {
    if (names[i] == name) return i;
  }
  return std::nullopt;
}

bool Skeleton::hasScale() const {
  for (const Transform& t : bindPose) {
    if (t.hasScale()) return true;
  }
  return false;
}

Result<Skeleton> buildSkeleton(const RawSkeleton& raw) {
  if (auto valid = validateSkeleton(raw); !valid) return valid.failure();
  Skeleton s;
  const size_t count = raw.bones.size();
  s.names.reserve(count);
  for (const RawBone& bone : raw.bones) {
    s.names.push_back(bone.name);
    s.parents.push_back(bone.parent);
    Transform bind = bone.bind;
    bind.rotation = glm::normalize(bind.rotation);
    s.bindPose.push_back(bind);
    s.lengths.push_back(bone.length);
  }
  if (!raw.inverseBind.empty()) {
    s.inverseBind = raw.inverseBind;
  } else {
    std::vector<glm::mat4> model(count);
    if (auto ok = localToModel(s.parents, s.bindPose, model); !ok) return ok.failure();
    s.inverseBind.resize(count);
    for (size_t i = 0; i < count; ++i) s.inverseBind[i] = glm::inverse(model[i]);
  }
  return s;
}

}  // namespace skinview::anim
