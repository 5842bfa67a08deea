#include "engine/render/scene_renderer.hpp"

#include <algorithm>

#include "engine/render/material_bindings.hpp"
#include "engine/render/vs_skin_scene.hpp"
#include "engine/scene/weight_heat_map.hpp"
#include "engine/skin/skinning.hpp"

namespace skinview::render {
namespace {

// Dark, half covering: edges show without hiding the shading of a dense mesh.
const glm::vec4 kWireColor{0.05f, 0.05f, 0.08f, 0.35f};

bool streamHasTexcoord(const vsskin::VertexStream& stream) {
  return std::any_of(stream.attributes.begin(), stream.attributes.end(),
                     [](const vsskin::StreamAttribute& a) { return a.role == vsskin::AttributeRole::Texcoord; });
}

}  // namespace

gpu::FeatureRequirements sceneFeatures(const SceneLook& look) {
  gpu::FeatureRequirements features;
  features.fillModeNonSolid = look.wireframe;
  return features;
}

Result<SceneRenderer> SceneRenderer::create(const gpu::Device& device, const scene::SkinnedRuntime& runtime,
                                            const SceneRendererDesc& desc) {
  return create(device, std::make_shared<const scene::SkinnedRuntime>(runtime), desc);
}

Result<SceneRenderer> SceneRenderer::create(const gpu::Device& device, std::shared_ptr<const scene::SkinnedRuntime> shared,
                                            const SceneRendererDesc& desc) {
  const scene::SkinnedRuntime& runtime = *shared;
  if (desc.look.wireframe && !device.enabledFeatures().fillModeNonSolid) {
    return makeError("the wireframe overlay needs the device feature fillModeNonSolid, which was not enabled (or " +
                         device.info().name + " lacks it)",
                     ErrorKind::Unsupported);
  }
  if (desc.framesInFlight < 1 || desc.framesInFlight > kMaxFramesInFlight) {
    return makeError("SceneRenderer: " + std::to_string(desc.framesInFlight) + " frames in flight (1 to " +
                         std::to_string(kMaxFramesInFlight) + ")",
                     ErrorKind::InvalidArgument);
  }
  SceneRenderer r;
  r.look_ = desc.look;
  r.path_ = desc.skinning;
  r.framesInFlight_ = desc.framesInFlight;
  const bool switchable = desc.overlaysSwitchable;
  r.wireframeBuilt_ = desc.look.wireframe || (switchable && device.enabledFeatures().fillModeNonSolid);
  r.gridBuilt_ = desc.look.grid || switchable;
  r.skeletonBuilt_ = desc.look.skeleton || switchable;
  if (desc.look.weightsBone) {
    if (*desc.look.weightsBone >= runtime.skeleton.boneCount()) {
      return makeError("bone " + std::to_string(*desc.look.weightsBone) + " does not exist (the skeleton has " +
                       std::to_string(runtime.skeleton.boneCount()) + ")");
    }
    r.runtime_ = std::make_shared<const scene::SkinnedRuntime>(scene::weightHeatMapRuntime(runtime, *desc.look.weightsBone));
  } else {
    r.runtime_ = std::move(shared);
  }
  const scene::SkinnedRuntime& model = *r.runtime_;
  r.sampler_ = std::make_unique<scene::PoseSampler>(model);
  r.morphed_ = std::make_unique<scene::MorphedBind>(model);

  if (desc.skinning == SkinningPath::Gpu) {
    if (!desc.shader) return makeError("GPU skinning needs a vs_1_1 shader");
    const vsskin::SkinningShader& shader = *desc.shader;
    Result<vsskin::PreparedMesh> prepared = vsskin::prepareMesh(shader, model);
    if (!prepared) return prepared.failure();
    if (desc.look.weightsBone && !streamHasTexcoord(prepared->stream)) {
      return makeError(shader.path.filename().string() +
                       " reads no texture coordinate, which the weights heat map rides in (use a shader with a "
                       "texcoord input passed to oT0, or skin on the CPU)");
    }
    Result<VsSkinRenderer> skin = VsSkinRenderer::create(device, desc.pass.renderPass, shader, *prepared,
                                                         *model.materials, defaultAlbedo(), desc.pass.samples,
                                                         r.wireframeBuilt_, desc.look.vsLinearLight, desc.times,
                                                         desc.pool, desc.framesInFlight);
    if (!skin) return skin.failure();
    r.skin_.emplace(std::move(skin).value());
    if (model.morphed()) r.morphStream_ = std::move(prepared).value();
    r.description_ = "GPU by " + shader.path.string() + " (" + std::to_string(shader.interface.influences) +
                     " influences, " + std::to_string(r.skin_->batchCount()) +
                     (r.skin_->batchCount() == 1 ? " batch" : " batches") + " of at most " +
                     std::to_string(shader.bonesPerBatch()) + " bones in " + std::to_string(shader.constantCount) +
                     " constants)";
  } else {
    // The bind pose as the initial vertices; prepareFrame overwrites
    // positions and normals.
    // Written straight into the vertex buffer: no host copy of a large mesh.
    MeshUpload upload;
    upload.vertexCount = model.vertexCount();
    upload.writeVertices = [&model](std::span<scene::MeshVertex> out) {
      scene::writeMeshVertices(model, model.positions, model.normals, out);
    };
    upload.positions = model.positions.empty() ? nullptr : &model.positions[0].x;
    upload.indices = model.indices;
    upload.submeshes = model.submeshes;
    upload.materials = model.materials.get();
    upload.pool = desc.pool;
    if (Result<void> pixels = checkTexturePixels(*model.materials); !pixels) return pixels.failure();
    r.mesh_.emplace(MeshRenderer::create(device, desc.pass.renderPass, upload, desc.pass.samples, r.wireframeBuilt_,
                                         desc.times, desc.framesInFlight));
    r.description_ = "CPU by skinFast";
    // The pool only where skinFastParallel would split the mesh.
    if (desc.pool != nullptr && skin::skinsInParts(model.vertexCount(), *desc.pool)) {
      r.skinningPool_ = desc.pool;
      r.description_ += " on " + std::to_string(desc.pool->size()) + " threads";
    }
  }

  uint32_t overlayVertices = 0;
  if (r.gridBuilt_) {
    r.grid_ = view::groundGrid(desc.bounds);
    overlayVertices += static_cast<uint32_t>(r.grid_.lines.size());
  }
  if (r.skeletonBuilt_) {
    r.skeleton_ = view::skeletonLayout(model, desc.look.weightsBone, 0.015f * std::max(desc.bounds.radius(), 1e-4f));
    r.skeletonLines_.resize(r.skeleton_.vertexCount());
    overlayVertices += r.skeleton_.vertexCount();
  }
  if (overlayVertices > 0) {
    r.overlay_.emplace(OverlayRenderer::create(device, desc.pass, overlayVertices, desc.framesInFlight));
  }
  return r;
}

Result<void> SceneRenderer::prepareFrame(std::optional<size_t> animation, float seconds, const view::OrbitCamera& camera,
                                         float aspect) {
  if (auto sampled = sampler_->sample(animation, seconds); !sampled) return sampled;
  return preparePosed(sampler_->palette(), sampler_->modelPose(), sampler_->morphWeights(), camera, aspect);
}

Result<void> SceneRenderer::prepareFrame(std::span<const glm::mat4> palette, const view::OrbitCamera& camera,
                                         float aspect, std::span<const float> morphWeights) {
  if (palette.size() != runtime_->paletteSize()) {
    return makeError("a palette of " + std::to_string(palette.size()) + " matrices for a model with " +
                         std::to_string(runtime_->paletteSize()) + " palette entries",
                     ErrorKind::InvalidArgument);
  }
  return preparePosed(palette, {}, morphWeights, camera, aspect);
}

Result<void> SceneRenderer::setVertexStream(std::span<const uint8_t> bytes) {
  if (!skin_) return makeError("a vertex stream for a renderer that skins on the CPU", ErrorKind::InvalidArgument);
  if (framesInFlight_ > 1) {
    return makeError("a vertex stream for a renderer with " + std::to_string(framesInFlight_) + " frames in flight",
                     ErrorKind::InvalidArgument);
  }
  if (bytes.size() != skin_->vertexStreamBytes()) {
    return makeError("a vertex stream of " + std::to_string(bytes.size()) + " bytes for batches of " +
                         std::to_string(skin_->vertexStreamBytes()),
                     ErrorKind::InvalidArgument);
  }
  skin_->setVertices(bytes);
  return {};
}

Result<void> SceneRenderer::preparePosed(std::span<const glm::mat4> palette, std::span<const glm::mat4> modelPose,
                                         std::span<const float> morphWeights, const view::OrbitCamera& view,
                                         float aspect) {
  // The grid reaches past the model: keep it between the planes.
  view::OrbitCamera camera = view;
  if (look_.grid) view::includeInDepthRange(camera, grid_.extent);
  // Morph first, then skin (glTF 2.0, 3.7.2.2); the morphed stream of the
  // GPU path is made on the host first.
  if (auto morphed = morphed_->apply(morphWeights); !morphed) return morphed;
  if (morphStream_) {
    if (auto written = vsskin::writeBindVertices(morphStream_->stream, morphStream_->batched, morphed_->positions(),
                                                 morphed_->normals());
        !written) {
      return written;
    }
  }
  // The device's buffers from here on, in this frame's copies (FrameCopies;
  // a frame that fails above leaves them as they were).
  if (mesh_) mesh_->beginFrame();
  if (skin_) skin_->beginFrame();
  if (overlay_) overlay_->beginFrame();
  if (path_ == SkinningPath::Gpu) {
    if (morphStream_) skin_->setVertices(morphStream_->stream.bytes);
    skin_->setFrame(palette, vsSkinSceneConstants(camera, aspect));
  } else {
    // Straight into the mapped vertex buffer: no intermediate copy.
    const skin::SkinningInput input = morphed_->skinningInput();
    const bool scaled = skin::paletteHasScale(palette);
    const skin::SkinningOutput target = mesh_->skinningTarget(!input.normals.empty());
    if (auto skinned = skinningPool_ ? skin::skinFastParallel(input, palette, scaled, target, *skinningPool_)
                                     : skin::skinFast(input, palette, scaled, target);
        !skinned) {
      return skinned;
    }
    mesh_->setUniforms(litFrameUniforms(camera, aspect));
  }
  if (overlay_) {
    const bool skeleton = look_.skeleton && !modelPose.empty();
    if (skeleton) view::skeletonLines(skeleton_, modelPose, runtime_->skeleton.lengths, skeletonLines_);
    const std::span<const view::OverlayVertex> none;
    overlay_->setLines(look_.grid ? std::span<const view::OverlayVertex>(grid_.lines) : none,
                       skeleton ? std::span<const view::OverlayVertex>(skeletonLines_) : none);
    overlay_->setViewProjection(camera.projection(aspect) * camera.view());
  }
  return {};
}

void SceneRenderer::record(VkCommandBuffer cmd, VkExtent2D extent) const {
  if (mesh_) {
    mesh_->record(cmd, extent);
    if (look_.wireframe) mesh_->recordWireframe(cmd, extent, kWireColor);
  } else {
    skin_->record(cmd, extent);
    if (look_.wireframe) skin_->recordWireframe(cmd, extent, kWireColor);
  }
  if (overlay_) {
    overlay_->recordDepthTested(cmd, extent);
    overlay_->recordOnTop(cmd, extent);
  }
}

Result<void> SceneRenderer::setOverlays(bool skeleton, bool wireframe, bool grid) {
  if (skeleton && !skeletonBuilt_) return makeError("the renderer was built without the skeleton overlay");
  if (grid && !gridBuilt_) return makeError("the renderer was built without the grid");
  if (wireframe && !wireframeBuilt_) {
    return makeError("no wireframe: the device lacks the feature fillModeNonSolid, or the renderer was built without it");
  }
  look_.skeleton = skeleton;
  look_.wireframe = wireframe;
  look_.grid = grid;
  return {};
}

size_t SceneRenderer::batchCount() const { return skin_ ? skin_->batchCount() : mesh_->drawCount(); }

std::vector<std::string> SceneRenderer::notes() const { return skin_ ? skin_->notes() : mesh_->notes(); }

}  // namespace skinview::render
