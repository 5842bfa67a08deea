#include "engine/scene/skinned_runtime.hpp"

#include <algorithm>
#include <string>

#include "engine/anim/pose.hpp"

namespace skinview::scene {

skin::SkinningInput SkinnedRuntime::skinningInput() const {
  return skin::SkinningInput{kMaxInfluences, joints, weights, positions, normals};
}

Result<SkinnedRuntime> buildSkinnedRuntime(const SkinnedModel& model) {
  SkinnedRuntime r;
  Result<anim::Skeleton> skeleton = anim::buildSkeleton(model.skeleton);
  if (!skeleton) return makeError("skeleton: " + skeleton.error());
  r.skeleton = std::move(skeleton).value();
  for (const anim::RawAnimation& raw : model.animations) {
    Result<anim::Animation> a = anim::buildAnimation(raw, r.skeleton);
    if (!a) return makeError(a.error());
    r.animations.push_back(std::move(a).value());
  }
  const SkinnedMesh& mesh = model.mesh;
  if (mesh.indices.size() % 3 != 0) {
    return makeError("mesh: " + std::to_string(mesh.indices.size()) + " indices is not a whole number of triangles");
  }
  for (size_t i = 0; i < mesh.indices.size(); ++i) {
    if (mesh.indices[i] >= mesh.vertices.size()) {
      return makeError("mesh: index " + std::to_string(i) + " names vertex " + std::to_string(mesh.indices[i]) +
                       "; the mesh has " + std::to_string(mesh.vertices.size()));
    }
  }
  const size_t n = mesh.vertices.size();
  r.positions.reserve(n);
  r.normals.reserve(n);
  r.texcoords.reserve(n);
  r.joints.reserve(n * kMaxInfluences);
  r.weights.reserve(n * kMaxInfluences);
  for (const SkinnedVertex& v : mesh.vertices) {
    r.positions.push_back(v.position);
    r.normals.push_back(v.normal);
    r.texcoords.push_back(v.texcoord);
    r.joints.insert(r.joints.end(), v.joints.begin(), v.joints.end());
    r.weights.insert(r.weights.end(), v.weights.begin(), v.weights.end());
  }
  if (auto ok = skin::validateInfluences(r.skinningInput(), r.skeleton.boneCount()); !ok) {
    return makeError("mesh: " + ok.error());
  }
  r.indices = mesh.indices;
  return r;
}

Result<std::vector<glm::mat4>> samplePalette(const SkinnedRuntime& runtime, std::optional<size_t> animation,
                                             float time) {
  const anim::Skeleton& s = runtime.skeleton;
  std::vector<anim::Transform> local = s.bindPose;
  if (animation) {
    if (*animation >= runtime.animations.size()) {
      return makeError("animation " + std::to_string(*animation) + " does not exist (the model has " +
                       std::to_string(runtime.animations.size()) + ")");
    }
    anim::SamplingCache cache;
    if (auto ok = anim::sampleAnimation(runtime.animations[*animation], s, time, cache, local); !ok) {
      return makeError(ok.error());
    }
  }
  std::vector<glm::mat4> model(s.boneCount()), palette(s.boneCount());
  if (auto ok = anim::localToModel(s.parents, local, model); !ok) return makeError(ok.error());
  if (auto ok = anim::buildPalette(model, s.inverseBind, palette); !ok) return makeError(ok.error());
  return palette;
}

Result<PosedMesh> poseReference(const SkinnedRuntime& runtime, std::optional<size_t> animation, float time) {
  Result<std::vector<glm::mat4>> palette = samplePalette(runtime, animation, time);
  if (!palette) return makeError(palette.error());
  PosedMesh posed;
  posed.positions.resize(runtime.vertexCount());
  posed.normals.resize(runtime.normals.size());
  if (auto ok = skin::skinReference(runtime.skinningInput(), *palette, skin::paletteHasScale(*palette),
                                    {posed.positions, posed.normals});
      !ok) {
    return makeError(ok.error());
  }
  return posed;
}

Mesh toStaticMesh(const SkinnedRuntime& runtime, const PosedMesh& posed) {
  Mesh mesh;
  mesh.vertices.resize(posed.positions.size());
  for (size_t v = 0; v < posed.positions.size(); ++v) {
    mesh.vertices[v].position = posed.positions[v];
    mesh.vertices[v].normal = v < posed.normals.size() ? posed.normals[v] : glm::vec3(0.0f, 1.0f, 0.0f);
  }
  mesh.indices = runtime.indices;
  return mesh;
}

Result<Bounds> animationBounds(const SkinnedRuntime& runtime, std::optional<size_t> animation, uint32_t samples) {
  const float duration = animation && *animation < runtime.animations.size() ? runtime.animations[*animation].duration : 0.0f;
  const uint32_t count = animation && duration > 0.0f ? std::max(samples, 2u) : 1u;
  std::optional<Bounds> all;
  for (uint32_t i = 0; i < count; ++i) {
    const float t = count == 1 ? 0.0f : duration * static_cast<float>(i) / static_cast<float>(count - 1);
    Result<PosedMesh> posed = poseReference(runtime, animation, t);
    if (!posed) return makeError(posed.error());
    for (const glm::vec3& p : posed->positions) {
      if (!all) all = Bounds{p, p};
      all->min = glm::min(all->min, p);
      all->max = glm::max(all->max, p);
    }
  }
  return all.value_or(Bounds{});
}

}  // namespace skinview::scene
