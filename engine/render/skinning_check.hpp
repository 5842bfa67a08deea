#pragma once
// SkinningCheck: the verdict of `skinview compare` for one model and one
// vs_1_1 skinning shader, frame after frame (docs/gpu-skinning.md explains
// the design). Per frame it captures the shader's outputs on the GPU twice
// (identity transform: model-space positions; the frame's camera: screen
// positions and every other output), runs the same shader over the
// CPU-skinned mesh with an identity palette (the reference for the lighting
// and texture outputs), and judges each per vertex (vsskin/output_check.hpp).
// With pictures on, it also renders both meshes and compares them with the
// golden metric, forgiving the pixels that triangle edges pass through
// (image/edge_mask.hpp): coverage there flips with the last bit of a vertex
// position, so a picture check that counted it would fail correct skinning.
//
// Everything (captures, renderers, pipelines, buffers, targets) is made once
// in create() and reused for every frame, and a frame's GPU work (three
// captures and two pictures) is one submission; a frame's buffers are reused
// (it allocates only the screen positions and the verdict). A sequence is
// pipelined (advance()): while the GPU runs one frame, the CPU judges the
// frame before it and the caller poses the one after, so on two cores the
// judging costs little more than the GPU's work.
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/image/edge_mask.hpp"
#include "engine/image/image.hpp"
#include "engine/image/image_compare.hpp"
#include "engine/render/vs_skin_capture.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/offscreen_target.hpp"
#include "engine/render/scene_renderer.hpp"
#include "engine/render/vs_skin_scene.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/vsskin/output_check.hpp"
#include "engine/vsskin/skinning_shader.hpp"

namespace skinview::render {

struct SkinningCheckOptions {
  VkExtent2D size{320, 240};  // of the pictures, and of the screen the screen check projects to
  bool pictures = true;       // false: the per-vertex checks only
  vsskin::OutputTolerances tolerances;
  image::CompareThresholds pictureThresholds;
  uint32_t edgeRadius = 1;    // pixels the edge mask grows by
  // Where the pictures' renderers make their textures' mip chains (not
  // owned; null: the caller).
  WorkerPool* pool = nullptr;
};

struct FrameVerdict {
  vsskin::Finding positions;             // model units
  vsskin::Finding screen;                // pixels
  vsskin::Finding depth;                 // z / w
  std::vector<vsskin::Finding> outputs;  // each output the shader writes besides oPos
  std::optional<image::MaskedCompareResult> picture;  // with pictures on

  bool pass() const;
};

// One frame to check (see SkinningCheck::check for each field). Views: what
// they name must stay unchanged until the frame's verdict is returned.
struct FrameInput {
  std::span<const glm::mat4> palette;
  const scene::PosedMesh* reference = nullptr;
  std::span<const float> morphWeights;
};

class SkinningCheck {
 public:
  // `runtime` is the model as the GPU gets it (its influences feed the
  // shader); `bounds` frame the camera and give the diagonal the position
  // tolerance is relative to. The device needs vertexPipelineStoresAndAtomics.
  // Fails with the reason when the shader cannot take the mesh or the
  // translation fails; gpu::VulkanError on a failed Vulkan call.
  static Result<SkinningCheck> create(const gpu::Device& device, const vsskin::SkinningShader& shader,
                                      const scene::SkinnedRuntime& runtime, const scene::Bounds& bounds,
                                      const SkinningCheckOptions& options = {});

  // One frame: `palette` is the runtime's palette at this time (what the
  // GPU skins with); `reference` what the shader should compute at the same
  // time (scene::poseShaderReference of the model), one position and normal
  // per vertex of the runtime; `morphWeights` the frame's morph weights
  // (scene::sampleMorphWeights; empty: the defaults), with which the GPU side
  // is fed the morphed bind pose, as a D3D9 engine fed its shader. Fails on
  // sizes that do not fit.
  // Not while a pipelined frame is in flight (an error).
  Result<FrameVerdict> check(std::span<const glm::mat4> palette, const scene::PosedMesh& reference,
                             std::span<const float> morphWeights = {});

  // The pipelined form: starts `next`'s GPU work (nullptr: no more frames)
  // and returns the verdict of the frame the previous call started (nullopt
  // on the first call), judged while the GPU runs `next`. The verdicts are
  // check()'s exactly. Call it once more with nullptr for the last verdict;
  // until then that frame's FrameInput must stay valid. On an error the
  // sequence is over (the frame in flight is waited for).
  Result<std::optional<FrameVerdict>> advance(const FrameInput* next);

  SkinningCheck(SkinningCheck&&) noexcept = default;
  SkinningCheck& operator=(SkinningCheck&&) = delete;  // would drop a frame in flight
  ~SkinningCheck();  // waits for a frame in flight

  const SkinningCheckOptions& options() const { return options_; }
  double diagonal() const { return diagonal_; }  // of the bounds, model units
  double positionTolerance() const { return options_.tolerances.position * diagonal_; }  // model units
  double screenTolerance() const;  // pixels
  // Once per model: the batched triangles are the model's (output_check.hpp).
  const vsskin::Finding& triangles() const { return triangles_; }
  // The outputs the shader writes, per capture record slot (writtenOutputs).
  const std::array<uint8_t, vs11::kCaptureVec4sPerVertex>& written() const { return written_; }
  size_t batchCount() const { return mesh_.batched.batches.size(); }

  // The pictures of the last verdict (empty without pictures): the
  // GPU-skinned render, the CPU-skinned one, and where they differ with the
  // forgiven edge pixels in blue (image::makeMaskedDiffImage).
  const image::Rgba8Image& gpuPicture() const { return gpuPicture_; }
  const image::Rgba8Image& cpuPicture() const { return cpuPicture_; }
  image::Rgba8Image diffPicture() const;

 private:
  SkinningCheck() = default;
  // The frame's inputs into the buffers, its work recorded and submitted.
  Result<void> submitFrame(const FrameInput& frame);
  // Waits for the submitted frame and copies what it wrote out of the mapped
  // memory that the next frame overwrites.
  void collectFrame();
  // The collected frame against its reference (CPU only).
  FrameVerdict judge(const scene::PosedMesh& reference);

  // True while a submission is in flight; false in a moved-from check.
  struct InFlight {
    bool value = false;
    InFlight() = default;
    InFlight(InFlight&& o) noexcept : value(std::exchange(o.value, false)) {}
    InFlight& operator=(InFlight&& o) noexcept {
      value = std::exchange(o.value, false);
      return *this;
    }
  };

  const gpu::Device* device_ = nullptr;  // not owned; outlives the check
  SkinningCheckOptions options_;
  vsskin::PreparedMesh mesh_;           // the GPU side
  // With morph targets: the runtime and its morphed bind pose, which
  // rewrites mesh_'s stream every frame. unique_ptr: MorphedBind points in.
  std::unique_ptr<scene::SkinnedRuntime> morphedRuntime_;
  std::unique_ptr<scene::MorphedBind> morphedBind_;
  // The CPU-skinned side (identity palette): its stream takes each frame's
  // reference positions and normals (normalCount_ of them, or none).
  vsskin::PreparedMesh passMesh_;
  size_t normalCount_ = 0;
  image::TriangleEdges modelEdges_;     // the runtime's triangles' edges, for the edge mask
  size_t vertexCount_ = 0;
  double diagonal_ = 1.0;
  view::OrbitCamera camera_;            // the frame's camera: render's default view of the bounds
  float aspect_ = 1.0f;
  vsskin::SceneConstants lit_;          // its scene constants (camera and light) for the captures
  glm::dmat4 viewProjection_{1.0};
  std::array<uint8_t, vs11::kCaptureVec4sPerVertex> written_{};
  vsskin::Finding triangles_;
  // The GPU side with identity transforms (model-space positions) and through
  // the frame's camera; the CPU-skinned side through the frame's camera.
  std::optional<VsSkinCapture> modelCapture_, litCapture_, passCapture_;
  // Pictures: both sides through the scene renderer of `render` and `view`
  // (GPU path, the same shader), each into its own target.
  std::optional<gpu::OffscreenTarget> gpuTarget_, passTarget_;
  std::optional<SceneRenderer> gpuScene_, passScene_;
  gpu::CommandPool commandPool_;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;  // freed with commandPool_
  gpu::Fence fence_;
  InFlight inFlight_;
  const scene::PosedMesh* inFlightReference_ = nullptr;  // the caller's, for judge()
  // The collected frame: the captures' records and both pictures.
  std::vector<CaptureRecord> modelRecords_, litRecords_, passRecords_;
  image::Rgba8Image gpuPicture_, cpuPicture_;
  image::PixelMask mask_;
  std::vector<uint8_t> vertexOk_;
};

}  // namespace skinview::render
