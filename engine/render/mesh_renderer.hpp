#pragma once
// MeshRenderer: draws one static lit mesh (shaders/mesh.vert, mesh.frag) into
// any colour + depth render pass made by gpu::createColorDepthRenderPass. It
// records into a command buffer it does not own, so the offscreen renderer and
// the window share it; presentation stays outside.
//
// Materials (docs/rendering.md): each Submesh is one indexed draw. Descriptor
// set 0 holds FrameUniforms (binding 0, uniform buffer, vertex + fragment);
// set 1, one per material plus one for the default look, holds the base colour
// texture (binding 0, combined image sampler, fragment); the per-draw
// shared::MaterialConstants are a fragment-stage push constant. A mesh without
// submeshes, and a submesh without a material, draw in the default look:
// FrameUniforms.baseColor as albedo over a 1x1 white texture.
#include <vulkan/vulkan.h>

#include <functional>

#include <span>
#include <string>
#include <vector>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/render/frame_copies.hpp"
#include "engine/render/material_bindings.hpp"  // also declares samplerDesc
#include "engine/render/material_pipelines.hpp"
#include "engine/scene/mesh.hpp"
#include "engine/skin/skinning.hpp"
#include "engine/view/camera.hpp"
#include "engine/util/stage_times.hpp"
#include "shaders/shared/frame_uniforms.h"
#include "shaders/shared/material_constants.h"

namespace skinview::render {

// The default look: a warm key light from the upper left front, sky/ground
// ambient, a skin-like albedo.
shared::FrameUniforms litFrameUniforms(const view::OrbitCamera& camera, float aspect);

// What MeshRenderer::create uploads, by reference: a scene::Mesh's parts
// (the create that takes a Mesh makes one), or a skinned runtime's bind pose
// whose vertices `writeVertices` puts straight into the mapped vertex buffer,
// so that a large mesh is never first copied on the host.
struct MeshUpload {
  size_t vertexCount = 0;
  std::function<void(std::span<scene::MeshVertex>)> writeVertices;  // fills vertexCount vertices
  // The same vertices' positions on the host (x, y, z floats, each
  // `positionStrideBytes` after the one before), where the BLEND draws'
  // centres are read: mapped device memory can be slow to read back.
  const float* positions = nullptr;
  size_t positionStrideBytes = sizeof(glm::vec3);
  std::span<const uint32_t> indices;
  std::span<const scene::Submesh> submeshes;
  const scene::MaterialLibrary* materials = nullptr;  // may be null when no submesh names one
  WorkerPool* pool = nullptr;  // where the textures' mip chains are made (not owned); null: the caller
  // Contract, not checked again here: every index < vertexCount (the
  // model's validation, scene::buildSkinnedRuntime, checks it once).
};

class MeshRenderer {
 public:
  // Uploads `mesh` (at least one triangle) with every texture of its material
  // library (once each, in one submission that this call waits for) and builds
  // the pipeline for `renderPass`. Throws std::invalid_argument when a
  // submesh's range leaves the index list, or names a material or texture
  // that the library does not have (or there is no library), or a texture's
  // size or byte count is wrong; gpu::VulkanError on a failed Vulkan call.
  // `samples` is the pass's rasterization sample count (gpu::PassInfo).
  // With `wireframe`, a second pipeline (polygon mode LINE, which needs the
  // device feature fillModeNonSolid) is built for recordWireframe.
  // `times`, when given, gets the stages "vertex and index buffers",
  // "textures (upload, mips)" and "pipelines". `framesInFlight` (1 or 2,
  // FrameCopies; std::invalid_argument otherwise): the copies of the vertex
  // buffer and the uniform block, one per frame that may be on the device.
  static MeshRenderer create(const gpu::Device& device, VkRenderPass renderPass, const scene::Mesh& mesh,
                             VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT, bool wireframe = false,
                             StageTimes* times = nullptr, uint32_t framesInFlight = 1);
  // The same from a MeshUpload (the checks and errors as above).
  static MeshRenderer create(const gpu::Device& device, VkRenderPass renderPass, const MeshUpload& mesh,
                             VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT, bool wireframe = false,
                             StageTimes* times = nullptr, uint32_t framesInFlight = 1);

  // Moves to the next frame's copies (FrameCopies): skinningTarget,
  // setUniforms and record use them until the next call. Nothing to do with
  // one frame in flight.
  void beginFrame() { frames_.advance(); }

  // The positions and normals of the current copy of the vertex buffer
  // (mapped, coherent) as a skinning output: the CPU skinner writes a
  // frame's vertices there with no copy in between; texture coordinates and
  // colours stay as create uploaded them. Normals are empty when
  // `withNormals` is false. The caller makes sure no submitted frame that
  // reads this copy is still executing (FrameCopies).
  skin::SkinningOutput skinningTarget(bool withNormals);

  // Writes the current copy of the uniform block, under the same contract.
  void setUniforms(const shared::FrameUniforms& uniforms);

  // Records the draws (one per submesh) with the current copies: opaque and
  // MASK ones first, then BLEND ones from the farthest to the nearest the
  // camera of the last setUniforms (by the centre of each submesh's vertices
  // as create got them); call inside the render pass the renderer was made
  // for.
  void record(VkCommandBuffer cmd, VkExtent2D extent) const;

  // Records the triangle edges in `color` (unlit, display space, blended by its alpha), depth-tested
  // against and biased toward the camera over the surface record() drew.
  // Requires create(..., wireframe = true).
  void recordWireframe(VkCommandBuffer cmd, VkExtent2D extent, const glm::vec4& color) const;

  // Things the renderer did differently from what the mesh asked, one line
  // each, for the caller to show (for instance a texture that wanted mipmaps
  // on a device that cannot blit them). Empty normally.
  const std::vector<std::string>& notes() const { return materials_.notes(); }

  // The number of draws record() makes (1 for a mesh without submeshes).
  size_t drawCount() const { return draws_.size(); }

 private:
  struct Draw {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    VkDescriptorSet materialSet = VK_NULL_HANDLE;  // set 1; owned by materials_
    shared::MaterialConstants constants{};
  };

  MeshRenderer() = default;
  // Sets the viewport and binds set 0 and the geometry (no pipeline).
  void bind(VkCommandBuffer cmd, VkExtent2D extent) const;
  // Members in creation order: destroyed in reverse, the pipeline first.
  // vertices_, uniforms_ and frameSets_ hold one copy per frame in flight.
  std::vector<gpu::BufferResource> vertices_;
  gpu::BufferResource indices_;
  std::vector<gpu::BufferResource> uniforms_;
  MaterialBindings materials_;  // textures, samplers and set 1 of every draw
  gpu::DescriptorSetLayout frameSetLayout_;
  gpu::DescriptorPool pool_;                  // set 0 only
  std::vector<VkDescriptorSet> frameSets_;    // set 0, over uniforms_[i]; freed with pool_
  gpu::PipelineLayout layout_;
  MaterialPipelines pipelines_;  // by each draw's MATERIAL_* flags, and the draws' order (setUniforms)
  gpu::Pipeline wirePipeline_;  // only with create(..., wireframe = true)
  std::vector<Draw> draws_;
  size_t vertexCount_ = 0;
  FrameCopies frames_;
};

}  // namespace skinview::render
