#include "engine/scene/skinned_runtime.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/anim/pose.hpp"

namespace skinview::scene {

skin::SkinningInput SkinnedRuntime::skinningInput() const {
  return skin::SkinningInput{influences, joints, weights, positions, normals};
}

namespace {

bool finite(const glm::vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
bool finite(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finite(const glm::vec4& v) { return finite(glm::vec3(v)) && std::isfinite(v.w); }
bool finite(const glm::mat4& m) { return finite(m[0]) && finite(m[1]) && finite(m[2]) && finite(m[3]); }

Result<void> validateVertices(const SkinnedMesh& mesh) {
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const SkinnedVertex& v = mesh.vertices[i];
    const char* bad = !finite(v.position) ? "position"
                      : !finite(v.normal)  ? "normal"
                      : !finite(v.texcoord) ? "texture coordinate"
                      : !finite(v.color)   ? "colour"
                                           : nullptr;
    if (bad) return makeError("mesh: vertex " + std::to_string(i) + " has a non-finite " + bad);
    if (glm::dot(v.normal, v.normal) == 0.0f) return makeError("mesh: vertex " + std::to_string(i) + " has a zero normal");
  }
  return {};
}

Result<void> validateSubmeshes(const SkinnedMesh& mesh, const MaterialLibrary& materials) {
  uint64_t covered = 0;
  for (size_t s = 0; s < mesh.submeshes.size(); ++s) {
    const Submesh& sub = mesh.submeshes[s];
    const std::string where = "mesh: submesh " + std::to_string(s);
    if (sub.firstIndex != covered || sub.indexCount % 3 != 0 || sub.indexCount == 0) {
      return makeError(where + " covers indices " + std::to_string(sub.firstIndex) + ".." +
                       std::to_string(uint64_t{sub.firstIndex} + sub.indexCount) +
                       "; submeshes must be non-empty whole triangles, in order, without gaps");
    }
    covered += sub.indexCount;
    if (sub.material && *sub.material >= materials.materials.size()) {
      return makeError(where + " names material " + std::to_string(*sub.material) + "; the model has " +
                       std::to_string(materials.materials.size()));
    }
  }
  if (!mesh.submeshes.empty() && covered != mesh.indices.size()) {
    return makeError("mesh: the submeshes cover " + std::to_string(covered) + " of " +
                     std::to_string(mesh.indices.size()) + " indices");
  }
  for (size_t m = 0; m < materials.materials.size(); ++m) {
    const Material& material = materials.materials[m];
    if (!finite(material.baseColorFactor)) return makeError("material " + std::to_string(m) + ": non-finite base colour");
    if (const std::optional<uint32_t> t = missingTexture(material, materials.textures.size())) {
      return makeError("material " + std::to_string(m) + " names texture " + std::to_string(*t) + "; the model has " +
                       std::to_string(materials.textures.size()));
    }
    if (!finite(material.emissiveFactor)) {
      return makeError("material " + std::to_string(m) + ": non-finite emissive factor");
    }
  }
  for (size_t t = 0; t < materials.textures.size(); ++t) {
    const Texture& texture = materials.textures[t];
    if (texture.width == 0 || texture.height == 0 ||
        texture.rgba.size() != uint64_t{texture.width} * texture.height * 4) {
      return makeError("texture " + std::to_string(t) + " (" + texture.name + "): " + std::to_string(texture.rgba.size()) +
                       " bytes for " + std::to_string(texture.width) + "x" + std::to_string(texture.height) + " RGBA");
    }
  }
  return {};
}

}  // namespace

namespace {

// buildSkinnedRuntime; `owned`, when given, is `model` itself, whose large
// parts are moved rather than copied once everything is checked.
Result<SkinnedRuntime> buildRuntime(const SkinnedModel& model, SkinnedModel* owned) {
  SkinnedRuntime r;
  Result<anim::Skeleton> skeleton = anim::buildSkeleton(model.skeleton);
  if (!skeleton) return makeError("skeleton: " + skeleton.error());
  r.skeleton = std::move(skeleton).value();
  if (auto ok = validateMorphSets(model.morphs, model.mesh.vertices.size()); !ok) return ok.failure();
  std::vector<uint32_t> morphTargets;
  for (const MorphSet& set : model.morphs) morphTargets.push_back(static_cast<uint32_t>(set.targets.size()));
  for (const anim::RawAnimation& raw : model.animations) {
    Result<anim::Animation> a = anim::buildAnimation(raw, r.skeleton, morphTargets);
    if (!a) return a.failure();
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
  if (auto ok = validateVertices(mesh); !ok) return ok.failure();
  if (mesh.influences < 1 || mesh.influences > kMaxInfluences) {
    return makeError("mesh: " + std::to_string(mesh.influences) + " influence slots per vertex; 1 to " +
                     std::to_string(kMaxInfluences) + " are supported");
  }
  if (mesh.joints.size() != mesh.vertices.size() * mesh.influences ||
      mesh.weights.size() != mesh.vertices.size() * mesh.influences) {
    return makeError("mesh: " + std::to_string(mesh.joints.size()) + " joints and " +
                     std::to_string(mesh.weights.size()) + " weights for " + std::to_string(mesh.vertices.size()) +
                     " vertices of " + std::to_string(mesh.influences) + " influence slots");
  }
  if (auto ok = validateSubmeshes(mesh, model.materials); !ok) return ok.failure();
  if (model.palette.empty()) {
    for (uint32_t b = 0; b < r.skeleton.boneCount(); ++b) r.paletteBones.push_back(b);
    r.paletteInverseBind = r.skeleton.inverseBind;
  } else {
    if (model.palette.size() > kMaxPaletteSize) {
      return makeError("palette: " + std::to_string(model.palette.size()) + " entries; at most " +
                       std::to_string(kMaxPaletteSize) + " are supported");
    }
    for (size_t j = 0; j < model.palette.size(); ++j) {
      const PaletteJoint& joint = model.palette[j];
      if (joint.bone >= r.skeleton.boneCount()) {
        return makeError("palette: entry " + std::to_string(j) + " names bone " + std::to_string(joint.bone) +
                         "; the skeleton has " + std::to_string(r.skeleton.boneCount()));
      }
      if (!finite(joint.inverseBind)) return makeError("palette: entry " + std::to_string(j) + " has a non-finite inverse bind");
      r.paletteBones.push_back(joint.bone);
      r.paletteInverseBind.push_back(joint.inverseBind);
    }
  }
  const size_t n = mesh.vertices.size();
  r.positions.reserve(n);
  r.normals.reserve(n);
  r.texcoords.reserve(n);
  for (const SkinnedVertex& v : mesh.vertices) {
    r.positions.push_back(v.position);
    r.normals.push_back(v.normal);
    r.texcoords.push_back(v.texcoord);
    r.colors.push_back(v.color);
  }
  r.influences = mesh.influences;
  r.joints = mesh.joints;
  r.weights = mesh.weights;
  if (auto ok = skin::validateInfluences(r.skinningInput(), r.paletteSize()); !ok) {
    return makeError("mesh: " + ok.error());
  }
  r.submeshes = mesh.submeshes;
  if (owned != nullptr) {
    r.indices = std::move(owned->mesh.indices);
    r.morphs = std::move(owned->morphs);
    r.materials = std::make_shared<const MaterialLibrary>(std::move(owned->materials));
  } else {
    r.indices = mesh.indices;
    r.morphs = model.morphs;
    r.materials = std::make_shared<const MaterialLibrary>(model.materials);
  }
  r.morphWeightOffsets = morphWeightOffsets(r.morphs);
  r.defaultMorphWeights = defaultMorphWeights(r.morphs);
  return r;
}

}  // namespace

Result<SkinnedRuntime> buildSkinnedRuntime(const SkinnedModel& model) { return buildRuntime(model, nullptr); }

Result<SkinnedRuntime> buildSkinnedRuntime(SkinnedModel&& model) { return buildRuntime(model, &model); }

LimitedInfluences limitInfluences(const SkinnedRuntime& runtime, uint32_t most) {
  LimitedInfluences out;
  out.runtime = runtime;
  most = std::max(most, 1u);
  const uint32_t slots = runtime.influences;
  const size_t n = runtime.vertexCount();
  std::vector<std::pair<float, uint16_t>> influences;
  for (size_t v = 0; v < n; ++v) {
    uint32_t used = 0;
    for (uint32_t k = 0; k < slots; ++k) used += runtime.weights[v * slots + k] != 0.0f ? 1u : 0u;
    out.mostBefore = std::max(out.mostBefore, used);
  }
  if (slots <= most) return out;
  SkinnedRuntime& r = out.runtime;
  r.influences = most;
  r.joints.assign(n * most, 0);
  r.weights.assign(n * most, 0.0f);
  for (size_t v = 0; v < n; ++v) {
    influences.clear();
    double sum = 0.0;
    for (uint32_t k = 0; k < slots; ++k) {
      const float w = runtime.weights[v * slots + k];
      if (w == 0.0f) continue;
      influences.emplace_back(w, runtime.joints[v * slots + k]);
      sum += static_cast<double>(w);
    }
    std::stable_sort(influences.begin(), influences.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    const size_t kept = std::min<size_t>(influences.size(), most);
    double keptSum = 0.0;
    for (size_t i = 0; i < kept; ++i) keptSum += static_cast<double>(influences[i].first);
    const bool reduced = kept < influences.size();
    if (reduced) ++out.reducedVertices;
    for (size_t i = 0; i < kept; ++i) {
      r.joints[v * most + i] = influences[i].second;
      r.weights[v * most + i] = reduced ? static_cast<float>(static_cast<double>(influences[i].first) * sum / keptSum)
                                        : influences[i].first;
    }
  }
  return out;
}

Result<std::vector<glm::mat4>> sampleModelPose(const SkinnedRuntime& runtime, std::optional<size_t> animation,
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
      return ok.failure();
    }
  }
  std::vector<glm::mat4> model(s.boneCount());
  if (auto ok = anim::localToModel(s.parents, local, model); !ok) return ok.failure();
  return model;
}

Result<std::vector<glm::mat4>> samplePalette(const SkinnedRuntime& runtime, std::optional<size_t> animation,
                                             float time) {
  Result<std::vector<glm::mat4>> model = sampleModelPose(runtime, animation, time);
  if (!model) return model.failure();
  std::vector<glm::mat4> palette(runtime.paletteSize());
  for (size_t j = 0; j < palette.size(); ++j) palette[j] = (*model)[runtime.paletteBones[j]] * runtime.paletteInverseBind[j];
  return palette;
}

PoseSampler::PoseSampler(const SkinnedRuntime& runtime)
    : runtime_(&runtime),
      local_(runtime.skeleton.bindPose),
      model_(runtime.skeleton.boneCount()),
      palette_(runtime.paletteSize()),
      morphWeights_(runtime.defaultMorphWeights) {}

Result<void> PoseSampler::sample(std::optional<size_t> animation, float time) {
  const SkinnedRuntime& r = *runtime_;
  std::copy(r.skeleton.bindPose.begin(), r.skeleton.bindPose.end(), local_.begin());
  if (animation) {
    if (*animation >= r.animations.size()) {
      return makeError("animation " + std::to_string(*animation) + " does not exist (the model has " +
                       std::to_string(r.animations.size()) + ")");
    }
    if (cachedAnimation_ != animation) cache_ = {};  // cursors are per animation
    cachedAnimation_ = animation;
    if (auto ok = anim::sampleAnimation(r.animations[*animation], r.skeleton, time, cache_, local_); !ok) {
      return ok.failure();
    }
  }
  std::copy(r.defaultMorphWeights.begin(), r.defaultMorphWeights.end(), morphWeights_.begin());
  if (animation && r.morphed()) {
    if (auto ok = anim::sampleMorphWeights(r.animations[*animation], time, cache_, r.morphWeightOffsets, morphWeights_);
        !ok) {
      return ok.failure();
    }
  }
  if (auto ok = anim::localToModel(r.skeleton.parents, local_, model_); !ok) return ok.failure();
  for (size_t j = 0; j < palette_.size(); ++j) palette_[j] = model_[r.paletteBones[j]] * r.paletteInverseBind[j];
  return {};
}

Result<std::vector<float>> sampleMorphWeights(const SkinnedRuntime& runtime, std::optional<size_t> animation,
                                             float time) {
  std::vector<float> weights = runtime.defaultMorphWeights;
  if (!animation || !runtime.morphed()) return weights;
  if (*animation >= runtime.animations.size()) {
    return makeError("animation " + std::to_string(*animation) + " does not exist (the model has " +
                     std::to_string(runtime.animations.size()) + ")");
  }
  anim::SamplingCache cache;
  if (auto ok = anim::sampleMorphWeights(runtime.animations[*animation], time, cache, runtime.morphWeightOffsets, weights);
      !ok) {
    return ok.failure();
  }
  return weights;
}

MorphedBind::MorphedBind(const SkinnedRuntime& runtime) : runtime_(&runtime) {
  if (runtime.morphed()) {
    positions_ = runtime.positions;
    normals_ = runtime.normals;
  }
}

Result<void> MorphedBind::apply(std::span<const float> weights) {
  const SkinnedRuntime& r = *runtime_;
  if (!r.morphed()) return {};
  return applyMorphs(r.morphs, weights.empty() ? std::span<const float>(r.defaultMorphWeights) : weights, r.positions,
                     r.normals, positions_, normals_);
}

std::span<const glm::vec3> MorphedBind::positions() const {
  return runtime_->morphed() ? std::span<const glm::vec3>(positions_) : std::span<const glm::vec3>(runtime_->positions);
}

std::span<const glm::vec3> MorphedBind::normals() const {
  return runtime_->morphed() ? std::span<const glm::vec3>(normals_) : std::span<const glm::vec3>(runtime_->normals);
}

skin::SkinningInput MorphedBind::skinningInput() const {
  skin::SkinningInput input = runtime_->skinningInput();
  input.positions = positions();
  input.normals = normals();
  return input;
}

namespace {

// The runtime's bind pose morphed in double precision (applyMorphsReference)
// into `positions` and `normals`, as the skinning input of the references.
Result<skin::SkinningInput> referenceInput(const SkinnedRuntime& runtime, std::span<const float> weights,
                                           std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals) {
  skin::SkinningInput input = runtime.skinningInput();
  if (!runtime.morphed()) return input;
  positions.resize(runtime.positions.size());
  normals.resize(runtime.normals.size());
  if (auto ok = applyMorphsReference(runtime.morphs, weights.empty() ? std::span<const float>(runtime.defaultMorphWeights) : weights,
                                     runtime.positions, runtime.normals, positions, normals);
      !ok) {
    return ok.failure();
  }
  input.positions = positions;
  input.normals = normals;
  return input;
}

}  // namespace

Result<PosedMesh> poseReference(const SkinnedRuntime& runtime, std::optional<size_t> animation, float time) {
  Result<std::vector<glm::mat4>> palette = samplePalette(runtime, animation, time);
  if (!palette) return palette.failure();
  Result<std::vector<float>> weights = sampleMorphWeights(runtime, animation, time);
  if (!weights) return weights.failure();
  std::vector<glm::vec3> morphedPositions, morphedNormals;
  Result<skin::SkinningInput> input = referenceInput(runtime, *weights, morphedPositions, morphedNormals);
  if (!input) return input.failure();
  PosedMesh posed;
  posed.positions.resize(runtime.vertexCount());
  posed.normals.resize(runtime.normals.size());
  if (auto ok = skin::skinReference(*input, *palette, skin::paletteHasScale(*palette), {posed.positions, posed.normals});
      !ok) {
    return ok.failure();
  }
  return posed;
}

Result<PosedMesh> poseShaderReference(const SkinnedRuntime& runtime, std::optional<size_t> animation, float time) {
  Result<std::vector<glm::mat4>> palette = samplePalette(runtime, animation, time);
  if (!palette) return palette.failure();
  Result<std::vector<float>> weights = sampleMorphWeights(runtime, animation, time);
  if (!weights) return weights.failure();
  return poseShaderReference(runtime, *palette, *weights);
}

Result<PosedMesh> poseShaderReference(const SkinnedRuntime& runtime, std::span<const glm::mat4> palette,
                                      std::span<const float> morphWeights) {
  PosedMesh posed;
  posed.positions.resize(runtime.vertexCount());
  posed.normals.resize(runtime.normals.size());
  std::vector<glm::vec3> morphedPositions, morphedNormals;
  Result<skin::SkinningInput> morphed = referenceInput(runtime, morphWeights, morphedPositions, morphedNormals);
  if (!morphed) return morphed.failure();
  const skin::SkinningInput input = *morphed;
  // Positions only from the reference skinner (its normals are the renderer's).
  skin::SkinningInput positionsOnly = input;
  positionsOnly.normals = {};
  if (auto ok = skin::skinReference(positionsOnly, palette, false, {posed.positions, {}}); !ok) {
    return ok.failure();
  }
  if (auto ok = skin::blendNormalsReference(input, palette, posed.normals); !ok) return ok.failure();
  return posed;
}

void writeMeshVertices(const SkinnedRuntime& runtime, std::span<const glm::vec3> positions,
                       std::span<const glm::vec3> normals, std::span<MeshVertex> out) {
  for (size_t v = 0; v < out.size() && v < positions.size(); ++v) {
    MeshVertex vertex;
    vertex.position = positions[v];
    vertex.normal = v < normals.size() ? normals[v] : glm::vec3(0.0f, 1.0f, 0.0f);
    if (v < runtime.texcoords.size()) vertex.texcoord = runtime.texcoords[v];
    if (v < runtime.colors.size()) vertex.color = runtime.colors[v];
    out[v] = vertex;
  }
}

Mesh toStaticMesh(const SkinnedRuntime& runtime, const PosedMesh& posed) {
  Mesh mesh;
  mesh.vertices.resize(posed.positions.size());
  writeMeshVertices(runtime, posed.positions, posed.normals, mesh.vertices);
  mesh.indices = runtime.indices;
  mesh.submeshes = runtime.submeshes;
  mesh.materials = runtime.materials;
  return mesh;
}

Result<Bounds> animationBounds(const SkinnedRuntime& runtime, std::optional<size_t> animation, uint32_t samples,
                               WorkerPool* pool) {
  const float duration = animation && *animation < runtime.animations.size() ? runtime.animations[*animation].duration : 0.0f;
  const uint32_t count = animation && duration > 0.0f ? std::max(samples, 2u) : 1u;
  // skinFast into buffers made once: bounds need no double precision, and
  // a render samples hundreds of poses before its first frame.
  PoseSampler sampler(runtime);
  MorphedBind bind(runtime);
  const size_t n = runtime.vertexCount();
  std::vector<glm::vec3> positions(n);
  // Each part of the vertices has bounds of its own.
  const RangeSplit split = splitRange(n, pool != nullptr ? pool->size() : 1, skin::kParallelGrain);
  std::vector<std::optional<Bounds>> partBounds(split.parts);
  std::vector<Result<void>> partResults(split.parts);
  const auto skinPart = [&](size_t part, const skin::SkinningInput& all, std::span<const glm::mat4> palette) {
    const size_t first = split.first(part);
    const size_t size = split.size(part, n);
    const uint32_t k = all.influences;
    const skin::SkinningInput input{k, all.joints.subspan(first * k, size * k), all.weights.subspan(first * k, size * k),
                                    all.positions.subspan(first, size), {}};
    const std::span<glm::vec3> out(positions.data() + first, size);
    if (auto ok = skin::skinFast(input, palette, false, {out, {}}); !ok) {
      partResults[part] = ok;
      return;
    }
    // In locals: parts' bounds share cache lines, which every vertex would
    // otherwise write.
    Bounds b = partBounds[part].value_or(Bounds{out[0], out[0]});
    for (const glm::vec3& p : out) {
      b.min = glm::min(b.min, p);
      b.max = glm::max(b.max, p);
    }
    partBounds[part] = b;
  };
  for (uint32_t i = 0; i < count && n > 0; ++i) {
    const float t = count == 1 ? 0.0f : duration * static_cast<float>(i) / static_cast<float>(count - 1);
    if (auto ok = sampler.sample(animation, t); !ok) return ok.failure();
    if (auto ok = bind.apply(sampler.morphWeights()); !ok) return ok.failure();
    const skin::SkinningInput input = bind.skinningInput();
    runParts(pool, split.parts, [&](size_t part) { skinPart(part, input, sampler.palette()); });
    for (const Result<void>& r : partResults) {
      if (!r) return r.failure();
    }
  }
  std::optional<Bounds> all;
  for (const std::optional<Bounds>& b : partBounds) {
    if (!b) continue;
    if (!all) all = *b;
    all->min = glm::min(all->min, b->min);
    all->max = glm::max(all->max, b->max);
  }
  return all.value_or(Bounds{});
}

Result<Bounds> framingBounds(const SkinnedRuntime& runtime, std::optional<size_t> animation, WorkerPool* pool) {
  const float duration = animation && *animation < runtime.animations.size() ? runtime.animations[*animation].duration : 0.0f;
  const uint32_t samples =
      duration > 0.0f ? std::clamp(static_cast<uint32_t>(std::ceil(duration * 30.0f)) + 1, 32u, 512u) : 1u;
  return animationBounds(runtime, animation, samples, pool);
}

}  // namespace skinview::scene
