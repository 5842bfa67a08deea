#pragma once
// GPU skinning through a translated vs_1_1 shader (docs/gpu-skinning.md): the
// shader's GLSL from vs11 (constants in set 0, binding 0, std140 vec4
// c[constantCount]; outputs from location 0, which shaders/fixed_function.frag
// reads), its vertex stream and batched indices in GPU buffers, and one
// constant file per batch, written each frame. VsSkinRenderer draws into a
// colour + depth render pass; engine/render/vs_skin_capture.hpp runs the same
// shader, buffers and batches with the outputs captured instead of drawn.
//
// Descriptors: set 0 binding 0 is a UNIFORM_BUFFER_DYNAMIC over one batch's
// constant region (vertex stage); set 1 binding 0 the material's base colour
// texture, and the fragment push constant shared::MaterialConstants, as
// MeshRenderer does. A batch without a material draws with factor 1 and a
// white texture (the shader's diffuse and ambient constants give the colour).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/render/frame_copies.hpp"
#include "engine/render/material_pipelines.hpp"
#include "engine/render/material_bindings.hpp"
#include "engine/scene/material.hpp"
#include "engine/util/result.hpp"
#include "engine/util/stage_times.hpp"
#include "engine/vsskin/skinning_shader.hpp"
#include "shaders/shared/material_constants.h"

namespace skinview::render {

// The Vulkan format of a vertex stream attribute: Float1..4 -> R32.._SFLOAT,
// Bgra8Unorm (D3DCOLOR) -> B8G8R8A8_UNORM, Rgba8UScaled (UBYTE4) ->
// R8G8B8A8_USCALED. Fails on a value outside the enumeration.
Result<VkFormat> vertexFormat(vsskin::AttributeFormat format);

// VkFormatProperties::bufferFeatures of a format (how a device can use it in a
// buffer); deviceBufferFeatures asks the device, tests substitute their own.
using BufferFeatureQuery = std::function<VkFormatFeatureFlags(VkFormat)>;
BufferFeatureQuery deviceBufferFeatures(const gpu::Device& device);

// The vertex input state of a skinned draw. Binding 0 is the stream (its
// stride, per vertex). An input the program reads but the stream does not
// carry gets binding 1, stride 0, over one (0, 0, 0, 1) float4: what D3D and
// the vs11 interpreter give an input nobody provides.
struct SkinVertexInput {
  std::vector<VkVertexInputBindingDescription> bindings;
  std::vector<VkVertexInputAttributeDescription> attributes;
  bool usesDefaultInput = false;  // binding 1 is present
};

// Checks that `stream` was made for `shader` (each attribute a v register the
// program reads, at the location vs11 binds it to) and that every format can
// be a vertex buffer (VK_FORMAT_FEATURE_VERTEX_BUFFER_BIT in `features`); the
// message names the attribute, register and format.
Result<SkinVertexInput> skinVertexInput(const vsskin::SkinningShader& shader, const vsskin::VertexStream& stream,
                                        const BufferFeatureQuery& features);

// What a skinned draw reads, made once: the vertex stream, the batched
// indices, the default input, and every batch's constant file in its own
// std140 region of one persistently mapped, coherent uniform buffer (regions
// aligned to minUniformBufferOffsetAlignment, bound with a dynamic offset).
// The stream and the constant files are held once per frame in flight
// (`frames`, FrameCopies): copy f is what frame argument f writes and binds.
// Keeps a copy of the shader and of the batch table (not of the vertex data),
// so the arguments of create need not outlive it.
class SkinBatchBuffers {
 public:
  SkinBatchBuffers() = default;  // empty; usable once assigned from create()

  // Fails (naming the batch, index or attribute) when `mesh` was not prepared
  // for `shader`: stream attributes or formats (see skinVertexInput), a batch
  // with more bones than the constant file holds, an index range or index
  // outside the mesh, no triangle at all. `frames` outside
  // 1..kMaxFramesInFlight throws std::invalid_argument.
  static Result<SkinBatchBuffers> create(const gpu::Device& device, const vsskin::SkinningShader& shader,
                                         const vsskin::PreparedMesh& mesh, uint32_t frames = 1);

  // Writes every batch's constant file of copy `frame` with
  // vsskin::fillBatchConstants; no allocation. `palette` is the runtime
  // palette the mesh was batched from (throws std::invalid_argument when it
  // lacks an entry a batch names). The caller makes sure no submitted work
  // reading that copy is still executing.
  void writeConstants(std::span<const glm::mat4> palette, const vsskin::SceneConstants& scene, uint32_t frame = 0);

  // Replaces copy `frame` of the vertex stream's bytes (same layout and size
  // as at create; throws std::invalid_argument otherwise): a morphed bind
  // pose, or meshes skinned elsewhere and drawn through the shader with an
  // identity palette (the CPU side of `skinview compare`). The same contract
  // as writeConstants.
  void writeVertices(std::span<const uint8_t> bytes, uint32_t frame = 0);
  // The size writeVertices takes.
  size_t vertexStreamBytes() const { return static_cast<size_t>(streamBytes_); }

  // Binds copy `frame` of the stream (binding 0), the default input (1, if
  // used) and the index buffer.
  void bindGeometry(VkCommandBuffer cmd, uint32_t frame = 0) const;

  const SkinVertexInput& vertexInput() const { return input_; }
  VkBuffer constantBuffer() const { return constants_.buffer; }
  VkDeviceSize constantRange() const { return constantRange_; }  // bytes of one constant file
  // The dynamic offset of `batch`'s constant file in copy `frame`.
  uint32_t constantOffset(size_t batch, uint32_t frame = 0) const {
    return static_cast<uint32_t>(frame * frameConstantBytes_ + batch * regionStride_);
  }
  const std::vector<vsskin::SkinBatch>& batches() const { return table_.batched.batches; }
  const vsskin::SkinningShader& shader() const { return shader_; }
  uint32_t vertexCount() const { return vertexCount_; }

 private:
  vsskin::SkinningShader shader_;
  vsskin::PreparedMesh table_;  // batched.batches only
  SkinVertexInput input_;
  uint32_t vertexCount_ = 0;
  uint32_t paletteEntriesNeeded_ = 0;  // 1 + the largest palette entry any batch names
  VkDeviceSize constantRange_ = 0;
  VkDeviceSize regionStride_ = 0;
  VkDeviceSize frameConstantBytes_ = 0;  // one copy of every batch's region
  VkDeviceSize streamBytes_ = 0;         // one copy of the stream
  VkDeviceSize frameStreamBytes_ = 0;    // from one copy to the next (aligned)
  uint32_t frames_ = 1;
  gpu::BufferResource vertices_;      // frames_ copies of the stream
  gpu::BufferResource defaultInput_;  // 16 bytes, (0, 0, 0, 1); made only when used
  gpu::BufferResource indices_;
  gpu::BufferResource constants_;     // frames_ copies of batches().size() regions of regionStride_ bytes
};

// Draws a prepared skinned mesh with its vs_1_1 shader, one vkCmdDrawIndexed
// per batch, each with its constant region and its material. Culling and
// front face are MeshRenderer's (gpu::GraphicsPipelineDesc defaults: back
// faces culled, counter-clockwise in y-up clip space); the y flip is the
// viewport's (gpu::setViewportYUp), the shader is emitted without flipY.
class VsSkinRenderer {
 public:
  // Emits the shader (vs11 GLSL, then SPIR-V), uploads the stream, indices and
  // every texture of `materials` (one submission, waited for) and builds the
  // pipeline for `renderPass` (made by gpu::createColorDepthRenderPass or
  // gpu::OffscreenTarget). Fails with a readable reason for what the caller
  // can fix: a mesh not prepared for the shader, an unsupported vertex format,
  // a batch naming a material `materials` lacks, a texture of the wrong size,
  // a translation error. Throws gpu::VulkanError on a failed Vulkan call.
  // Batches without a material are drawn with `defaultAlbedo` as their factor.
  // `samples` is the pass's sample count; `wireframe` also builds the
  // polygon-mode-LINE pipeline of recordWireframe (device feature
  // fillModeNonSolid). `pool` (not owned; null: the caller) makes the
  // textures' mip chains. `framesInFlight` (1 or 2, FrameCopies): the copies
  // of the stream and the constants, one per frame that may be on the device.
  static Result<VsSkinRenderer> create(const gpu::Device& device, VkRenderPass renderPass,
                                       const vsskin::SkinningShader& shader, const vsskin::PreparedMesh& mesh,
                                       const scene::MaterialLibrary& materials,
                                       const glm::vec4& defaultAlbedo = glm::vec4(1.0f),
                                       VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT, bool wireframe = false,
                                       bool linearLight = false, StageTimes* times = nullptr,
                                       WorkerPool* pool = nullptr, uint32_t framesInFlight = 1);

  // Moves to the next frame's copies (FrameCopies, as
  // MeshRenderer::beginFrame): setFrame, setVertices and record use them
  // until the next call.
  void beginFrame() { frames_.advance(); }

  // Writes the current copy of the constants (see
  // SkinBatchBuffers::writeConstants; the caller makes sure no submitted
  // frame reads that copy). Also orders the BLEND batches back to front from
  // the camera of `scene.view` (by the centre of each batch's bind-pose
  // vertices).
  void setFrame(std::span<const glm::mat4> palette, const vsskin::SceneConstants& scene) {
    buffers_.writeConstants(palette, scene, frames_.current);
    pipelines_.sortFor(glm::vec3(glm::inverse(scene.view)[3]));
  }
  // Writes the current copy of the stream (SkinBatchBuffers::writeVertices).
  void setVertices(std::span<const uint8_t> bytes) { buffers_.writeVertices(bytes, frames_.current); }
  size_t vertexStreamBytes() const { return buffers_.vertexStreamBytes(); }

  // Records the draws with the current copies; call inside the render pass
  // the renderer was made for.
  void record(VkCommandBuffer cmd, VkExtent2D extent) const;

  // The same draws as triangle edges in `color` (unlit, blended by its alpha), depth-tested against
  // and biased toward the camera over what record() drew: the vs_1_1 shader
  // skins them again, so the lines follow the GPU-skinned surface. Requires
  // create(..., wireframe = true).
  void recordWireframe(VkCommandBuffer cmd, VkExtent2D extent, const glm::vec4& color) const;

  size_t batchCount() const { return buffers_.batches().size(); }
  // The emitted vertex shader, for messages and debugging.
  const std::string& vertexGlsl() const { return glsl_; }
  // Things done differently from what the materials asked (a mip chain the
  // device cannot blit), one line each. Empty normally.
  const std::vector<std::string>& notes() const { return materials_.notes(); }

 private:
  struct Draw {
    uint32_t firstIndex = 0;
    uint32_t indexCount = 0;
    uint32_t constantOffset = 0;
    VkDescriptorSet materialSet = VK_NULL_HANDLE;  // set 1; owned by materials_
    shared::MaterialConstants material{};
  };

  VsSkinRenderer() = default;
  // Members in creation order: destroyed in reverse, the pipeline first.
  std::string glsl_;
  SkinBatchBuffers buffers_;
  MaterialBindings materials_;  // textures, samplers and set 1 of every draw
  gpu::DescriptorSetLayout constantSetLayout_;
  gpu::DescriptorPool pool_;                      // set 0 only
  VkDescriptorSet constantSet_ = VK_NULL_HANDLE;  // set 0; freed with pool_
  gpu::PipelineLayout layout_;
  MaterialPipelines pipelines_;  // by each batch's MATERIAL_* flags, and the draws' order (setFrame)
  gpu::Pipeline wirePipeline_;  // only with create(..., wireframe = true)
  std::vector<Draw> draws_;     // constantOffset: in copy 0
  FrameCopies frames_;
};

}  // namespace skinview::render
