#include "engine/render/skinning_check.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/render/offscreen_render.hpp"

namespace skinview::render {
namespace {

const std::vector<glm::mat4> kIdentityPalette{glm::mat4(1.0f)};

}  // namespace

bool FrameVerdict::pass() const {
  if (!positions.pass() || !screen.pass() || !depth.pass()) return false;
  for (const vsskin::Finding& f : outputs) {
    if (!f.pass()) return false;
  }
  return !picture || picture->pass;
}

Result<SkinningCheck> SkinningCheck::create(const gpu::Device& device, const vsskin::SkinningShader& shader,
                                            const scene::SkinnedRuntime& runtime, const scene::Bounds& bounds,
                                            const SkinningCheckOptions& options) {
  if (options.size.width == 0 || options.size.height == 0) return makeError("the check's picture size is empty");
  SkinningCheck c;
  c.options_ = options;
  c.vertexCount_ = runtime.vertexCount();
  c.diagonal_ = std::max(1e-30, static_cast<double>(glm::length(bounds.max - bounds.min)));
  c.modelEdges_ = image::collectTriangleEdges(runtime.indices);
  c.written_ = vsskin::writtenOutputs(shader.program);

  Result<vsskin::PreparedMesh> mesh = vsskin::prepareMesh(shader, runtime);
  if (!mesh) return mesh.failure();
  c.mesh_ = std::move(mesh).value();
  if (runtime.morphed()) {
    c.morphedRuntime_ = std::make_unique<scene::SkinnedRuntime>(runtime);
    c.morphedBind_ = std::make_unique<scene::MorphedBind>(*c.morphedRuntime_);
  }
  c.triangles_ = vsskin::checkTriangles(c.mesh_.batched, runtime.indices);

  // The CPU-skinned side: the bind pose to begin with, replaced every frame.
  Result<scene::PosedMesh> bind = scene::poseShaderReference(runtime, std::nullopt, 0.0f);
  if (!bind) return bind.failure();
  const scene::SkinnedRuntime passRuntime = preskinnedRuntime(runtime, *bind);
  c.normalCount_ = passRuntime.normals.size();
  Result<vsskin::PreparedMesh> passMesh = vsskin::prepareMesh(shader, passRuntime);
  if (!passMesh) return passMesh.failure();
  c.passMesh_ = std::move(passMesh).value();

  // The frame's camera and light, as `skinview render --skinning gpu` frames a
  // still by default (view/defaults.hpp).
  c.aspect_ = static_cast<float>(options.size.width) / static_cast<float>(options.size.height);
  c.camera_ = view::frameBounds(bounds, c.aspect_, view::kDefaultAzimuthDegrees, view::kDefaultElevationDegrees,
                                view::kDefaultFovYDegrees);
  c.lit_ = vsSkinSceneConstants(c.camera_, c.aspect_);
  c.viewProjection_ = glm::dmat4(c.lit_.projection) * glm::dmat4(c.lit_.view);

  // One pipeline for the three (the same shader; the CPU-skinned mesh's
  // stream has the model's layout): llvmpipe compiles the shader once.
  for (auto [capture, prepared] : {std::pair{&c.modelCapture_, &c.mesh_}, std::pair{&c.litCapture_, &c.mesh_},
                                std::pair{&c.passCapture_, &c.passMesh_}}) {
    Result<VsSkinCapture> made =
        VsSkinCapture::create(device, shader, *prepared, c.modelCapture_ ? &*c.modelCapture_ : nullptr);
    if (!made) return made.failure();
    capture->emplace(std::move(made).value());
  }
  if (options.pictures) {
    for (std::optional<gpu::OffscreenTarget>* target : {&c.gpuTarget_, &c.passTarget_}) {
      Result<gpu::OffscreenTarget> made = gpu::createOffscreenTarget(device, options.size);
      if (!made) return made.failure();
      target->emplace(std::move(made).value());
    }
    SceneRendererDesc desc;
    desc.pass = c.gpuTarget_->passInfo();  // the two targets are alike
    desc.skinning = SkinningPath::Gpu;
    desc.shader = shader;
    desc.bounds = bounds;
    desc.pool = options.pool;
    Result<SceneRenderer> g = SceneRenderer::create(device, runtime, desc);
    if (!g) return g.failure();
    c.gpuScene_.emplace(std::move(g).value());
    Result<SceneRenderer> p = SceneRenderer::create(device, passRuntime, desc);
    if (!p) return p.failure();
    c.passScene_.emplace(std::move(p).value());
  }
  c.device_ = &device;
  c.commandPool_ = gpu::createCommandPool(device, VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);
  c.cmd_ = gpu::allocateCommandBuffer(device, c.commandPool_);
  c.fence_ = gpu::createFence(device);
  return c;
}

double SkinningCheck::screenTolerance() const {
  const double w = options_.size.width, h = options_.size.height;
  return options_.tolerances.screen * std::sqrt(w * w + h * h);
}

SkinningCheck::~SkinningCheck() {
  // Nothing the submission uses may be destroyed under it; a destructor
  // cannot report a failed wait, and the device's own teardown waits too.
  if (!inFlight_.value) return;
  const VkFence fence = fence_.get();
  (void)vkWaitForFences(*device_, 1, &fence, VK_TRUE, gpu::kSubmitTimeoutNs);
}

Result<FrameVerdict> SkinningCheck::check(std::span<const glm::mat4> palette, const scene::PosedMesh& reference,
                                          std::span<const float> morphWeights) {
  if (inFlight_.value) return makeError("check() while a pipelined frame is in flight");
  const FrameInput frame{palette, &reference, morphWeights};
  Result<std::optional<FrameVerdict>> started = advance(&frame);
  if (!started) return started.failure();
  Result<std::optional<FrameVerdict>> judged = advance(nullptr);
  if (!judged) return judged.failure();
  return std::move(**judged);
}

Result<std::optional<FrameVerdict>> SkinningCheck::advance(const FrameInput* next) {
  const scene::PosedMesh* previous = nullptr;
  if (inFlight_.value) {
    collectFrame();
    previous = std::exchange(inFlightReference_, nullptr);
  }
  if (next) {
    if (Result<void> submitted = submitFrame(*next); !submitted) return submitted.failure();
  }
  // The CPU's half of the previous frame, while the GPU runs the next.
  if (!previous) return std::optional<FrameVerdict>();
  return std::optional<FrameVerdict>(judge(*previous));
}

Result<void> SkinningCheck::submitFrame(const FrameInput& frame) {
  if (!frame.reference) return makeError("a frame to check without its reference");
  const scene::PosedMesh& reference = *frame.reference;
  if (reference.positions.size() != vertexCount_ ||
      (!reference.normals.empty() && reference.normals.size() != normalCount_)) {
    return makeError("the reference has " + std::to_string(reference.positions.size()) + " positions and " +
                     std::to_string(reference.normals.size()) + " normals for a model of " +
                     std::to_string(vertexCount_) + " vertices");
  }
  // The buffers written below were last read by the previous submission,
  // which has completed (collectFrame).

  // The CPU-skinned side's vertex stream, for its capture and its picture:
  // its positions and normals are the reference's (without normals, the
  // last ones stay).
  if (auto written = vsskin::writeBindVertices(passMesh_.stream, passMesh_.batched, reference.positions,
                                               reference.normals);
      !written) {
    return written.failure();
  }
  const std::span<const uint8_t> stream = passMesh_.stream.bytes;

  // What the pictures read: the palette and camera of each side, the
  // CPU-skinned side's vertices.
  if (gpuTarget_) {
    if (auto prepared = gpuScene_->prepareFrame(frame.palette, camera_, aspect_, frame.morphWeights); !prepared) {
      return prepared.failure();
    }
    if (auto replaced = passScene_->setVertexStream(stream); !replaced) return replaced.failure();
    if (auto prepared = passScene_->prepareFrame(kIdentityPalette, camera_, aspect_); !prepared) {
      return prepared.failure();
    }
  }
  passCapture_->setVertices(stream);
  // The GPU side's bind pose, morphed by the frame's weights.
  if (morphedBind_) {
    if (auto morphed = morphedBind_->apply(frame.morphWeights); !morphed) return morphed.failure();
    if (auto written = vsskin::writeBindVertices(mesh_.stream, mesh_.batched, morphedBind_->positions(),
                                                 morphedBind_->normals());
        !written) {
      return written.failure();
    }
    modelCapture_->setVertices(mesh_.stream.bytes);
    litCapture_->setVertices(mesh_.stream.bytes);
  }

  // The frame's GPU work, one submission: the GPU side's model-space
  // positions (identity view and projection) and its outputs through the
  // frame's camera; the same shader over the CPU-skinned mesh through the same
  // camera (the reference for every other output); both pictures.
  gpu::beginOneTimeCommands(cmd_);
  modelCapture_->record(cmd_, frame.palette, vsskin::SceneConstants{});
  litCapture_->record(cmd_, frame.palette, lit_);
  passCapture_->record(cmd_, kIdentityPalette, lit_);
  if (gpuTarget_) {
    for (auto [scene, target] : {std::pair{&*gpuScene_, &*gpuTarget_}, std::pair{&*passScene_, &*passTarget_}}) {
      recordOffscreenFrame(
          cmd_, *target, [scene](VkCommandBuffer cmd, VkExtent2D size) { scene->record(cmd, size); },
          scene->look().background);
    }
  }
  VK_CHECK(vkEndCommandBuffer(cmd_));
  gpu::submit(*device_, cmd_, fence_);
  inFlight_.value = true;
  inFlightReference_ = frame.reference;
  return {};
}

void SkinningCheck::collectFrame() {
  // A failed wait ends the sequence: the destructor does not wait again.
  inFlight_.value = false;
  gpu::waitForFence(*device_, fence_);
  auto copyOut = [](const VsSkinCapture& capture, std::vector<CaptureRecord>& out) {
    const std::span<const CaptureRecord> records = capture.records();
    out.assign(records.begin(), records.end());
  };
  copyOut(*modelCapture_, modelRecords_);
  copyOut(*litCapture_, litRecords_);
  copyOut(*passCapture_, passRecords_);
  if (gpuTarget_) {
    gpuTarget_->readPixelsInto(gpuPicture_);
    passTarget_->readPixelsInto(cpuPicture_);
  }
}

FrameVerdict SkinningCheck::judge(const scene::PosedMesh& reference) {
  const vsskin::OutputTolerances& tol = options_.tolerances;
  const std::vector<uint32_t>& source = mesh_.batched.sourceVertex;
  FrameVerdict v;
  v.positions = vsskin::checkPositions(modelRecords_, source, reference.positions, positionTolerance());
  // Through the frame's camera: the screen, then every other output.
  const std::vector<glm::dvec3> screen =
      vsskin::projectToScreen(reference.positions, viewProjection_, options_.size.width, options_.size.height);
  vertexOk_.assign(vertexCount_, 1);
  vsskin::ScreenFindings s = vsskin::checkScreen(litRecords_, source, screen, options_.size.width,
                                                 options_.size.height, screenTolerance(), tol.depth, vertexOk_);
  v.screen = std::move(s.screen);
  v.depth = std::move(s.depth);
  v.outputs = vsskin::checkOutputs(litRecords_, source, passRecords_, passMesh_.batched.sourceVertex, vertexCount_,
                                   written_, tol);

  if (gpuTarget_) {
    // Only edges whose vertices agree on the screen are forgiven.
    image::triangleEdgeMaskInto(mask_, options_.size.width, options_.size.height, screen, vertexOk_, modelEdges_,
                                options_.edgeRadius);
    v.picture = image::compareImagesOffMask(gpuPicture_, cpuPicture_, mask_.bits, options_.pictureThresholds);
  }
  return v;
}

image::Rgba8Image SkinningCheck::diffPicture() const {
  return image::makeMaskedDiffImage(gpuPicture_, cpuPicture_, mask_.bits, options_.pictureThresholds);
}

}  // namespace skinview::render
