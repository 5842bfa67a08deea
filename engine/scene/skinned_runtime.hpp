#pragma once
// The runtime form of a SkinnedModel: validated skeleton and animations, and
// the vertex data split into the spans the skinning jobs take.
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/anim/animation.hpp"
#include "engine/anim/skeleton.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/skinned_model.hpp"
#include "engine/skin/skinning.hpp"
#include "engine/util/aligned_allocator.hpp"
#include "engine/util/result.hpp"
#include "engine/util/worker_pool.hpp"

namespace skinview::scene {

struct SkinnedRuntime {
  anim::Skeleton skeleton;
  std::vector<anim::Animation> animations;
  std::vector<glm::vec3> positions;  // bind pose
  std::vector<glm::vec3> normals;
  std::vector<glm::vec2> texcoords;
  std::vector<glm::vec4> colors;
  uint32_t influences = 4;           // slots per vertex in joints and weights (SkinnedMesh's layout)
  std::vector<uint16_t> joints;      // influences per vertex, indices into the palette
  std::vector<float> weights;        // influences per vertex
  std::vector<uint32_t> indices;
  std::vector<Submesh> submeshes;    // empty: one range, default look
  std::shared_ptr<const MaterialLibrary> materials;  // never null
  // The palette: entry j is model(paletteBones[j]) * paletteInverseBind[j].
  // A native model has one entry per bone with the skeleton's inverse binds.
  std::vector<uint32_t> paletteBones;
  std::vector<glm::mat4> paletteInverseBind;
  // Morph targets (validated), where each set's weights start in the
  // concatenated weights (sets + 1 entries), and the default weights.
  std::vector<MorphSet> morphs;
  std::vector<uint32_t> morphWeightOffsets{0};
  std::vector<float> defaultMorphWeights;
  bool morphed() const { return !morphs.empty(); }
  size_t morphWeightCount() const { return defaultMorphWeights.size(); }

  skin::SkinningInput skinningInput() const;
  size_t vertexCount() const { return positions.size(); }
  uint32_t paletteSize() const { return static_cast<uint32_t>(paletteBones.size()); }
};

// Validates everything (skeleton, animations, morph sets, palette entries naming bones,
// finite inverse binds, influences naming palette entries, finite vertex
// attributes, indices < vertex count, a triangle list, submeshes covering the
// indices and naming materials and textures that exist) and builds the
// runtime form. The message names the model element at fault.
Result<SkinnedRuntime> buildSkinnedRuntime(const SkinnedModel& model);
// The same taking the indices, morph sets and materials (the textures) from
// `model` instead of copying them; the model is left valid but emptied of
// those.
Result<SkinnedRuntime> buildSkinnedRuntime(SkinnedModel&& model);

// A runtime whose vertices have at most `most` influences (a vs_1_1 shader
// blends at most eight): each vertex keeps its `most` largest, largest first,
// scaled so that they sum to what all of them summed to (1 for weights that
// did). A runtime already within `most` slots comes back as it is.
struct LimitedInfluences {
  SkinnedRuntime runtime;
  size_t reducedVertices = 0;  // vertices that lost an influence with a non-zero weight
  uint32_t mostBefore = 0;     // the most non-zero influences a vertex had
};
LimitedInfluences limitInfluences(const SkinnedRuntime& runtime, uint32_t most);

struct PosedMesh {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec3> normals;
};

// The morph weights at `time` of `animation` (every set's, concatenated:
// runtime.morphWeightOffsets): the defaults, with the sets the animation
// drives sampled. Empty for a runtime without morph targets.
Result<std::vector<float>> sampleMorphWeights(const SkinnedRuntime& runtime, std::optional<size_t> animation, float time);

// The bind pose morphed by a frame's weights, in buffers sized once (a render
// loop allocates nothing): positions and normals as the skinners take them.
// Without morph targets, the runtime's own bind pose with no copy. Keeps a
// pointer to `runtime`, which must outlive it and not change.
class MorphedBind {
 public:
  explicit MorphedBind(const SkinnedRuntime& runtime);
  // `weights` empty: the defaults. Fails on a weight count that does not fit.
  Result<void> apply(std::span<const float> weights);
  std::span<const glm::vec3> positions() const;
  std::span<const glm::vec3> normals() const;
  // runtime.skinningInput() with these positions and normals.
  skin::SkinningInput skinningInput() const;

 private:
  const SkinnedRuntime* runtime_;
  std::vector<glm::vec3> positions_, normals_;  // empty without morph targets
};

// The mesh skinned by the double-precision reference skinner: at `time`
// seconds of animation `animation` (clamped to its keys), or in the bind pose
// when `animation` is empty.
Result<PosedMesh> poseReference(const SkinnedRuntime& runtime, std::optional<size_t> animation, float time);

// What a vs_1_1 skinning shader should compute, as `skinview compare` judges
// it: positions from the reference skinner (as poseReference), normals
// blended as the shaders blend them (skin::blendNormalsReference: not
// inverse-transposed, not renormalised).
Result<PosedMesh> poseShaderReference(const SkinnedRuntime& runtime, std::optional<size_t> animation, float time);
// The same for a palette already sampled (samplePalette) and morph weights
// (sampleMorphWeights; empty: the defaults), so that a caller that needs
// them too samples them once.
Result<PosedMesh> poseShaderReference(const SkinnedRuntime& runtime, std::span<const glm::mat4> palette,
                                      std::span<const float> morphWeights = {});

// The palette (model-space pose * inverse bind, one matrix per palette entry)
// at `time` of `animation`, or of the bind pose.
Result<std::vector<glm::mat4>> samplePalette(const SkinnedRuntime& runtime, std::optional<size_t> animation,
                                             float time);

// The model-space bone matrices at `time` of `animation`, or of the bind pose.
Result<std::vector<glm::mat4>> sampleModelPose(const SkinnedRuntime& runtime, std::optional<size_t> animation,
                                               float time);

// Samples poses of one runtime into buffers sized once, so that a render
// loop allocates nothing per frame. Keeps a pointer to `runtime`, which must
// outlive it and not change.
class PoseSampler {
 public:
  explicit PoseSampler(const SkinnedRuntime& runtime);

  // The pose at `time` of `animation` (clamped to its keys), or the bind
  // pose. Fails on an animation index the runtime does not have.
  Result<void> sample(std::optional<size_t> animation, float time);

  // Of the last successful sample(): model-space bone matrices (one per
  // bone), the palette (one per palette entry) and the morph weights (every
  // set's, concatenated; empty without morph targets).
  std::span<const glm::mat4> modelPose() const { return model_; }
  std::span<const glm::mat4> palette() const { return palette_; }
  std::span<const float> morphWeights() const { return morphWeights_; }

 private:
  const SkinnedRuntime* runtime_;
  std::vector<anim::Transform> local_;
  std::vector<glm::mat4> model_;
  std::vector<glm::mat4, CacheLineAllocator<glm::mat4>> palette_;  // aligned: skinFast copies nothing
  std::vector<float> morphWeights_;
  anim::SamplingCache cache_;
  std::optional<size_t> cachedAnimation_;  // whose cursors cache_ holds
};

// A posed mesh as a static mesh for the renderer (indices, texcoords, colours,
// submeshes and materials from `runtime`).
Mesh toStaticMesh(const SkinnedRuntime& runtime, const PosedMesh& posed);

// The renderer's vertices of `runtime` at `positions` and `normals` (sized
// like its vertices; normals may be empty: +y), written into `out` (as
// many): toStaticMesh's vertices without a Mesh in between, for writing them
// straight into a mapped vertex buffer.
void writeMeshVertices(const SkinnedRuntime& runtime, std::span<const glm::vec3> positions,
                       std::span<const glm::vec3> normals, std::span<MeshVertex> out);

// Bounds of the mesh over a whole animation (sampled `samples` times, ends
// included), or of the bind pose; for framing a camera that never loses the
// model. With a `pool`, a large mesh is skinned in parts on its threads: the
// same bounds (each vertex skins to the same bits; min and max do not depend
// on the order).
Result<Bounds> animationBounds(const SkinnedRuntime& runtime, std::optional<size_t> animation, uint32_t samples = 32,
                               WorkerPool* pool = nullptr);

// The bounds every view frames its camera on (`skinview render` and the
// window alike, so that their pictures agree): animationBounds with 30
// samples per second of the animation (what moves between two samples stays
// inside the framing margin), 32 to 512, ends included; the bind pose alone
// without an animation.
Result<Bounds> framingBounds(const SkinnedRuntime& runtime, std::optional<size_t> animation,
                             WorkerPool* pool = nullptr);

}  // namespace skinview::scene
