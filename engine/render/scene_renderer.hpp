#pragma once
// SceneRenderer: the frame code every view of a skinned model shares (the
// headless `skinview render`, and the window): the model skinned on the CPU
// (skinFast, lit per pixel by MeshRenderer) or on the GPU (a vs_1_1 shader
// through VsSkinRenderer), optionally as a weights heat map, with the
// overlays (wireframe, ground grid, skeleton). It records into any colour +
// depth pass the caller owns; targets and presentation stay outside.
//
// Frames in flight (SceneRendererDesc::framesInFlight, FrameCopies): each
// prepareFrame writes the next copy of the per-frame buffers, which the
// frame submitted framesInFlight frames before read; the caller waits for
// that frame first (the offscreen renderer does, when it has as many slots).
// With one (the default), the caller waits for each frame before the next.
#include <vulkan/vulkan.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/render_pass.hpp"
#include "engine/render/frame_copies.hpp"
#include "engine/render/mesh_renderer.hpp"
#include "engine/render/overlay_renderer.hpp"
#include "engine/render/vs_skin_renderer.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/util/stage_times.hpp"
#include "engine/util/worker_pool.hpp"
#include "engine/view/camera.hpp"
#include "engine/view/defaults.hpp"
#include "engine/view/overlay_geometry.hpp"
#include "engine/vsskin/skinning_shader.hpp"

namespace skinview::render {

enum class SkinningPath { Cpu, Gpu };

struct SceneLook {
  glm::vec4 background = view::kDefaultBackground;  // clear colour, RGBA in [0, 1], written as is
  bool skeleton = false;   // bones drawn over everything, visible through the mesh
  bool wireframe = false;  // triangle edges over the surface (device feature fillModeNonSolid)
  bool grid = false;       // a ground grid under the model, hidden behind it
  std::optional<uint32_t> weightsBone;  // a heat map of this bone's weights (scene/weight_heat_map.hpp)
  // The vs_1_1 path's colour arithmetic: D3D9's, in display space (the
  // default: what the shaders were written for), or the glTF way, the
  // shader's colours decoded to linear, lit with the linear texel and encoded
  // (fixed_function.frag, MATERIAL_LINEAR_LIGHT). The CPU path is always linear.
  bool vsLinearLight = false;
};

struct SceneRendererDesc {
  gpu::PassInfo pass;
  SkinningPath skinning = SkinningPath::Cpu;
  // The GPU path's shader (loaded for this runtime); unused on the CPU path.
  std::optional<vsskin::SkinningShader> shader;
  SceneLook look;
  // Where the model goes over everything that will be shown (the whole
  // animation): places the grid and sizes the joint markers.
  scene::Bounds bounds;
  // Builds every overlay up front (the wireframe pipeline when the device
  // has fillModeNonSolid enabled, room for the grid and the skeleton), so
  // that setOverlays can switch them per frame: the window's toggles.
  bool overlaysSwitchable = false;
  // The threads the CPU path skins a mesh of 2 * skin::kParallelGrain
  // vertices or more on (skin::skinFastParallel: the same bits as one
  // thread), and both paths make the textures' mip chains on (one texture
  // per thread); null: the calling thread alone. Not owned; outlives the
  // renderer.
  WorkerPool* pool = nullptr;
  // Gets the stages of create() (buffers, textures, pipelines; the
  // translation of the shader on the GPU path) when given; not owned.
  StageTimes* times = nullptr;
  // 1 or 2 (kMaxFramesInFlight): how many frames may be on the device at
  // once. Two hold the skinned vertices (the whole vertex buffer on the CPU
  // path, the stream on the GPU path), uniforms, constants and overlay
  // lines twice.
  uint32_t framesInFlight = 1;
};

// The device features a look needs beyond the defaults.
gpu::FeatureRequirements sceneFeatures(const SceneLook& look);

class SceneRenderer {
 public:
  // Copies what it needs of `runtime` (a heat-map variant when
  // look.weightsBone is set). Fails with a readable reason: a bone out of
  // range, a shader that cannot draw this model or the heat map (it must
  // pass a texture coordinate through), a translation error.
  static Result<SceneRenderer> create(const gpu::Device& device, const scene::SkinnedRuntime& runtime,
                                      const SceneRendererDesc& desc);
  // The same sharing `runtime` instead of copying it (a large mesh is then
  // held once in memory). The textures' pixels are read here alone: the
  // caller may free them afterwards (scene::withoutTexturePixels).
  static Result<SceneRenderer> create(const gpu::Device& device, std::shared_ptr<const scene::SkinnedRuntime> runtime,
                                      const SceneRendererDesc& desc);

  SceneRenderer(SceneRenderer&&) noexcept = default;
  SceneRenderer& operator=(SceneRenderer&&) noexcept = default;

  // Poses the model at `seconds` of `animation` (nullopt: the bind pose) for
  // `camera`, and writes everything record() reads. Allocates nothing.
  Result<void> prepareFrame(std::optional<size_t> animation, float seconds, const view::OrbitCamera& camera, float aspect);

  // The same with a palette the caller sampled (one matrix per palette entry
  // of the runtime, or the one identity of a pre-skinned runtime) and morph
  // weights (scene::sampleMorphWeights; empty: the defaults): `compare` draws
  // exactly the pose it checks. The skeleton overlay needs a pose and is not
  // drawn by this form.
  Result<void> prepareFrame(std::span<const glm::mat4> palette, const view::OrbitCamera& camera, float aspect,
                            std::span<const float> morphWeights = {});

  // GPU path: replaces the vs_1_1 shader's vertex stream (vsskin::
  // buildVertexStream over this renderer's batches) for the next frames: a
  // bind pose changed on the CPU, such as CPU-skinned vertices under an
  // identity palette. Fails on the CPU path, on a stream of another size and
  // with more than one frame in flight (the copies of other frames would keep
  // the old stream).
  Result<void> setVertexStream(std::span<const uint8_t> bytes);

  // Switches the skeleton, wireframe and grid of look() for the next
  // prepareFrame. Fails when one is switched on that the renderer was not
  // built for (overlaysSwitchable false, or no fillModeNonSolid for the
  // wireframe); look() is unchanged then.
  Result<void> setOverlays(bool skeleton, bool wireframe, bool grid);

  // Records the frame's draws into the pass the renderer was made for.
  void record(VkCommandBuffer cmd, VkExtent2D extent) const;

  const SceneLook& look() const { return look_; }
  // The morph weights of the last prepareFrame by animation and time (every
  // set's, concatenated; empty without morph targets).
  std::span<const float> morphWeights() const { return sampler_->morphWeights(); }
  bool wireframeAvailable() const { return wireframeBuilt_; }
  size_t vertexCount() const { return runtime_->vertexCount(); }
  // How the model is skinned, to follow "skinned on the ": "CPU by skinFast",
  // "GPU by shaders/skin/skin4_dx9.vsh (4 influences, 2 batches of at most 29
  // bones in 96 constants)".
  const std::string& skinningDescription() const { return description_; }
  size_t batchCount() const;
  // Notes of the renderers (a texture drawn without mipmaps), one line each.
  std::vector<std::string> notes() const;

 private:
  SceneRenderer() = default;

  // Writes what record() reads for `palette` and `morphWeights`; `modelPose`
  // empty: no skeleton.
  Result<void> preparePosed(std::span<const glm::mat4> palette, std::span<const glm::mat4> modelPose,
                            std::span<const float> morphWeights, const view::OrbitCamera& camera, float aspect);

  // Shared and never moved: PoseSampler points into it.
  std::shared_ptr<const scene::SkinnedRuntime> runtime_;
  std::unique_ptr<scene::PoseSampler> sampler_;
  std::unique_ptr<scene::MorphedBind> morphed_;  // the bind pose the skinning starts from
  SceneLook look_;
  SkinningPath path_ = SkinningPath::Cpu;
  uint32_t framesInFlight_ = 1;
  bool wireframeBuilt_ = false;
  bool gridBuilt_ = false;
  bool skeletonBuilt_ = false;
  std::string description_;
  // CPU path
  std::optional<MeshRenderer> mesh_;  // its vertex buffer is the skinner's output
  WorkerPool* skinningPool_ = nullptr;  // large meshes only; null: skin on the caller
  // GPU path
  std::optional<VsSkinRenderer> skin_;
  // With morph targets: the shader's stream, its positions and normals
  // rewritten from the morphed bind pose every frame (what a D3D9 engine did).
  std::optional<vsskin::PreparedMesh> morphStream_;
  // Overlays
  std::optional<OverlayRenderer> overlay_;
  view::GroundGrid grid_;
  view::SkeletonLayout skeleton_;
  std::vector<view::OverlayVertex> skeletonLines_;
};

}  // namespace skinview::render
