#include "engine/render/vs_skin_renderer.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <cstring>
#include <stdexcept>

#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/pipeline.hpp"
#include "engine/vsskin/spirv_cache.hpp"
#include "shaders/fixed_function.frag.spv.h"
#include "vs11/spirv_backend.hpp"

namespace skinview::render {
namespace {

constexpr uint32_t kStreamBinding = 0;
constexpr uint32_t kDefaultInputBinding = 1;
constexpr std::array<float, 4> kDefaultInput{0.0f, 0.0f, 0.0f, 1.0f};

const char* attributeFormatName(vsskin::AttributeFormat f) {
  switch (f) {
    case vsskin::AttributeFormat::Float1: return "FLOAT1";
    case vsskin::AttributeFormat::Float2: return "FLOAT2";
    case vsskin::AttributeFormat::Float3: return "FLOAT3";
    case vsskin::AttributeFormat::Float4: return "FLOAT4";
    case vsskin::AttributeFormat::Bgra8Unorm: return "D3DCOLOR";
    case vsskin::AttributeFormat::Rgba8UScaled: return "UBYTE4";
  }
  return "unknown";
}

const char* vkFormatName(VkFormat f) {
  switch (f) {
    case VK_FORMAT_R32_SFLOAT: return "VK_FORMAT_R32_SFLOAT";
    case VK_FORMAT_R32G32_SFLOAT: return "VK_FORMAT_R32G32_SFLOAT";
    case VK_FORMAT_R32G32B32_SFLOAT: return "VK_FORMAT_R32G32B32_SFLOAT";
    case VK_FORMAT_R32G32B32A32_SFLOAT: return "VK_FORMAT_R32G32B32A32_SFLOAT";
    case VK_FORMAT_B8G8R8A8_UNORM: return "VK_FORMAT_B8G8R8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_USCALED: return "VK_FORMAT_R8G8B8A8_USCALED";
    default: return "VkFormat(?)";
  }
}

VkDeviceSize roundUp(VkDeviceSize value, VkDeviceSize alignment) {
  return alignment <= 1 ? value : (value + alignment - 1) / alignment * alignment;
}

// A batch without a material: `albedo` multiplies like a material's factor,
// untextured (the caller's default look, e.g. the arm's skin colour).
shared::MaterialConstants defaultLook(const glm::vec4& albedo) {
  shared::MaterialConstants c{};
  c.baseColorFactor = albedo;
  c.flags = 0u;
  return c;
}

}  // namespace

Result<VkFormat> vertexFormat(vsskin::AttributeFormat format) {
  switch (format) {
    case vsskin::AttributeFormat::Float1: return VK_FORMAT_R32_SFLOAT;
    case vsskin::AttributeFormat::Float2: return VK_FORMAT_R32G32_SFLOAT;
    case vsskin::AttributeFormat::Float3: return VK_FORMAT_R32G32B32_SFLOAT;
    case vsskin::AttributeFormat::Float4: return VK_FORMAT_R32G32B32A32_SFLOAT;
    case vsskin::AttributeFormat::Bgra8Unorm: return VK_FORMAT_B8G8R8A8_UNORM;
    case vsskin::AttributeFormat::Rgba8UScaled: return VK_FORMAT_R8G8B8A8_USCALED;
  }
  return makeError("vertex stream attribute format " + std::to_string(static_cast<int>(format)) + " is not one vsskin defines");
}

BufferFeatureQuery deviceBufferFeatures(const gpu::Device& device) {
  const VkPhysicalDevice physical = device.physical();
  return [physical](VkFormat format) {
    VkFormatProperties properties{};
    vkGetPhysicalDeviceFormatProperties(physical, format, &properties);
    return properties.bufferFeatures;
  };
}

Result<SkinVertexInput> skinVertexInput(const vsskin::SkinningShader& shader, const vsskin::VertexStream& stream,
                                        const BufferFeatureQuery& features) {
  const std::string where = shader.path.filename().string() + ": ";
  SkinVertexInput input;
  input.bindings.push_back({kStreamBinding, stream.stride, VK_VERTEX_INPUT_RATE_VERTEX});
  std::array<bool, vs11::kInputRegisters> provided{};
  for (const vsskin::StreamAttribute& a : stream.attributes) {
    const std::string what = std::string("the vertex stream's ") + a.what + " (v" + std::to_string(a.reg) + ")";
    if (a.reg >= vs11::kInputRegisters) return makeError(where + what + " is not a vs_1_1 input register");
    const vs11::InputBinding& b = shader.bindings[a.reg];
    if (!b.used) return makeError(where + what + " is an input the shader does not read");
    if (b.location != a.location) {
      return makeError(where + what + " is at location " + std::to_string(a.location) + ", the shader reads v" +
                       std::to_string(a.reg) + " at " + (b.location ? std::to_string(*b.location) : "none"));
    }
    Result<VkFormat> format = vertexFormat(a.format);
    if (!format) return makeError(where + what + ": " + format.error());
    if ((features(*format) & VK_FORMAT_FEATURE_VERTEX_BUFFER_BIT) == 0) {
      return makeError(where + what + " is " + attributeFormatName(a.format) + " (" + vkFormatName(*format) +
                       "), which this device cannot read from a vertex buffer");
    }
    input.attributes.push_back({a.location, kStreamBinding, *format, a.offset});
    provided[a.reg] = true;
  }
  for (uint32_t reg = 0; reg < vs11::kInputRegisters; ++reg) {
    const vs11::InputBinding& b = shader.bindings[reg];
    if (!b.used || !b.location || provided[reg]) continue;
    input.attributes.push_back({*b.location, kDefaultInputBinding, VK_FORMAT_R32G32B32A32_SFLOAT, 0});
    input.usesDefaultInput = true;
  }
  if (input.usesDefaultInput) input.bindings.push_back({kDefaultInputBinding, 0, VK_VERTEX_INPUT_RATE_VERTEX});
  return input;
}

Result<SkinBatchBuffers> SkinBatchBuffers::create(const gpu::Device& device, const vsskin::SkinningShader& shader,
                                                  const vsskin::PreparedMesh& mesh, uint32_t frames) {
  const std::string where = shader.path.filename().string() + ": ";
  const FrameCopies copies = FrameCopies::make(frames, "SkinBatchBuffers");
  const vsskin::BatchedMesh& batched = mesh.batched;
  const vsskin::VertexStream& stream = mesh.stream;
  if (stream.vertexCount != batched.vertexCount() || stream.bytes.size() != size_t{stream.vertexCount} * stream.stride) {
    return makeError(where + "the vertex stream holds " + std::to_string(stream.bytes.size()) + " bytes for " +
                     std::to_string(stream.vertexCount) + " vertices of " + std::to_string(stream.stride) +
                     " bytes; the batched mesh has " + std::to_string(batched.vertexCount()) + " vertices");
  }
  SkinBatchBuffers b;
  Result<SkinVertexInput> input = skinVertexInput(shader, stream, deviceBufferFeatures(device));
  if (!input) return input.failure();
  b.input_ = std::move(input).value();

  // The batch table, checked: index ranges inside the list, indices naming
  // vertices, bones fitting the constant file (fillBatchConstants writes them
  // without checking).
  uint32_t drawnIndices = 0;
  for (size_t i = 0; i < batched.batches.size(); ++i) {
    const vsskin::SkinBatch& batch = batched.batches[i];
    const std::string which = where + "batch " + std::to_string(i);
    if (uint64_t{batch.firstIndex} + batch.indexCount > batched.indices.size()) {
      return makeError(which + " draws indices " + std::to_string(batch.firstIndex) + ".." +
                       std::to_string(uint64_t{batch.firstIndex} + batch.indexCount) + " of " +
                       std::to_string(batched.indices.size()));
    }
    const uint64_t lastRegister = uint64_t{shader.interface.paletteFirst} +
                                  uint64_t{batch.paletteEntries.size()} * shader.interface.registersPerBone;
    if (batch.paletteEntries.size() > shader.bonesPerBatch() || lastRegister > shader.constantCount) {
      return makeError(which + " has " + std::to_string(batch.paletteEntries.size()) + " bones; the shader's " +
                       std::to_string(shader.constantCount) + "-register constant file holds " +
                       std::to_string(shader.bonesPerBatch()) + " (was the mesh prepared for another shader?)");
    }
    for (uint32_t entry : batch.paletteEntries) b.paletteEntriesNeeded_ = std::max(b.paletteEntriesNeeded_, entry + 1);
    drawnIndices += batch.indexCount;
  }
  if (drawnIndices < 3) return makeError(where + "the prepared mesh has no triangle to draw");
  for (size_t i = 0; i < batched.indices.size(); ++i) {
    if (batched.indices[i] >= stream.vertexCount) {
      return makeError(where + "index " + std::to_string(i) + " names vertex " + std::to_string(batched.indices[i]) +
                       " of " + std::to_string(stream.vertexCount));
    }
  }
  b.shader_ = shader;
  b.table_.batched.batches = batched.batches;
  b.vertexCount_ = stream.vertexCount;

  // Host-visible buffers, as MeshRenderer's: on lavapipe that is device
  // memory too, and a mesh of this size needs no staging copy elsewhere either.
  // Each copy of the stream starts where a 256-byte boundary does: any
  // attribute's alignment holds in every copy.
  b.frames_ = copies.count;
  b.streamBytes_ = stream.bytes.size();
  b.frameStreamBytes_ = roundUp(b.streamBytes_, 256);
  b.vertices_ = gpu::createBuffer(device, b.frameStreamBytes_ * (b.frames_ - 1) + b.streamBytes_,
                                  VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  for (uint32_t f = 0; f < b.frames_; ++f) {
    std::memcpy(static_cast<std::byte*>(b.vertices_.mapped) + f * b.frameStreamBytes_, stream.bytes.data(),
                stream.bytes.size());
  }
  if (b.input_.usesDefaultInput) {
    b.defaultInput_ = gpu::createBuffer(device, sizeof(kDefaultInput), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
    std::memcpy(b.defaultInput_.mapped, kDefaultInput.data(), sizeof(kDefaultInput));
  }
  const VkDeviceSize indexBytes = batched.indices.size() * sizeof(uint32_t);
  b.indices_ = gpu::createBuffer(device, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  std::memcpy(b.indices_.mapped, batched.indices.data(), indexBytes);

  // std140 vec4 c[N]: 16 bytes a register, no padding.
  b.constantRange_ = VkDeviceSize{shader.constantCount} * sizeof(glm::vec4);
  if (b.constantRange_ > device.limits().maxUniformBufferRange) {
    return makeError(where + "the " + std::to_string(shader.constantCount) + "-register constant file exceeds the device's " +
                     std::to_string(device.limits().maxUniformBufferRange) + "-byte uniform buffer range");
  }
  b.regionStride_ = roundUp(b.constantRange_, device.limits().minUniformBufferOffsetAlignment);
  b.frameConstantBytes_ = b.regionStride_ * batched.batches.size();
  const VkDeviceSize constantBytes = b.frameConstantBytes_ * b.frames_;
  b.constants_ = gpu::createBuffer(device, constantBytes, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  // Registers the interface does not name read 0, as the interpreter's do.
  std::memset(b.constants_.mapped, 0, constantBytes);
  return b;
}

namespace {

void checkFrame(uint32_t frame, uint32_t frames) {
  if (frame >= frames) {
    throw std::invalid_argument("SkinBatchBuffers: frame copy " + std::to_string(frame) + " of " +
                                std::to_string(frames));
  }
}

}  // namespace

void SkinBatchBuffers::writeVertices(std::span<const uint8_t> bytes, uint32_t frame) {
  checkFrame(frame, frames_);
  if (bytes.size() != streamBytes_) {
    throw std::invalid_argument("vertex stream of " + std::to_string(bytes.size()) + " bytes for a buffer of " +
                                std::to_string(streamBytes_));
  }
  std::memcpy(static_cast<std::byte*>(vertices_.mapped) + frame * frameStreamBytes_, bytes.data(), bytes.size());
}

void SkinBatchBuffers::writeConstants(std::span<const glm::mat4> palette, const vsskin::SceneConstants& scene,
                                      uint32_t frame) {
  checkFrame(frame, frames_);
  if (palette.size() < paletteEntriesNeeded_) {
    throw std::invalid_argument("SkinBatchBuffers: the palette has " + std::to_string(palette.size()) +
                                " entries; the batches name " + std::to_string(paletteEntriesNeeded_));
  }
  auto* base = static_cast<std::byte*>(constants_.mapped) + frame * frameConstantBytes_;
  for (size_t batch = 0; batch < batches().size(); ++batch) {
    // The mapping is at least 16-byte aligned (minMemoryMapAlignment >= 64) and
    // so is every region: glm::vec4 may be written in place.
    auto* registers = reinterpret_cast<glm::vec4*>(base + batch * regionStride_);
    vsskin::fillBatchConstants(shader_, table_, batch, palette, scene, std::span(registers, shader_.constantCount));
  }
}

void SkinBatchBuffers::bindGeometry(VkCommandBuffer cmd, uint32_t frame) const {
  checkFrame(frame, frames_);
  const VkBuffer buffers[2] = {vertices_.buffer, defaultInput_.buffer};
  const VkDeviceSize offsets[2] = {frame * frameStreamBytes_, 0};
  vkCmdBindVertexBuffers(cmd, 0, input_.usesDefaultInput ? 2 : 1, buffers, offsets);
  vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
}

namespace {

// The centre of a batch's vertices, read from the stream's position attribute
// (the bind pose the batch was built with).
glm::vec3 batchCenter(const vsskin::PreparedMesh& mesh, const vsskin::SkinBatch& batch) {
  const vsskin::VertexStream& stream = mesh.stream;
  auto position = std::find_if(stream.attributes.begin(), stream.attributes.end(),
                               [](const vsskin::StreamAttribute& a) { return a.role == vsskin::AttributeRole::Position; });
  if (position == stream.attributes.end() || batch.indexCount == 0) return glm::vec3(0.0f);
  glm::dvec3 sum(0.0);
  for (uint32_t i = batch.firstIndex; i < batch.firstIndex + batch.indexCount; ++i) {
    float p[3];
    std::memcpy(p, stream.bytes.data() + size_t{mesh.batched.indices[i]} * stream.stride + position->offset, sizeof(p));
    sum += glm::dvec3(p[0], p[1], p[2]);
  }
  return glm::vec3(sum / static_cast<double>(batch.indexCount));
}

}  // namespace

Result<VsSkinRenderer> VsSkinRenderer::create(const gpu::Device& device, VkRenderPass renderPass,
                                              const vsskin::SkinningShader& shader, const vsskin::PreparedMesh& mesh,
                                              const scene::MaterialLibrary& materials, const glm::vec4& defaultAlbedo,
                                              VkSampleCountFlagBits samples, bool wireframe, bool linearLight,
                                              StageTimes* times, WorkerPool* pool, uint32_t framesInFlight) {
  const std::string where = shader.path.filename().string() + ": ";
  for (size_t i = 0; i < mesh.batched.batches.size(); ++i) {
    const std::optional<uint32_t> m = mesh.batched.batches[i].material;
    if (m && *m >= materials.materials.size()) {
      return makeError(where + "batch " + std::to_string(i) + " names material " + std::to_string(*m) + " of " +
                       std::to_string(materials.materials.size()));
    }
  }
  for (size_t m = 0; m < materials.materials.size(); ++m) {
    const std::optional<uint32_t> t = scene::missingTexture(materials.materials[m], materials.textures.size());
    if (t) {
      return makeError("material " + std::to_string(m) + " ('" + materials.materials[m].name + "') names texture " +
                       std::to_string(*t) + " of " + std::to_string(materials.textures.size()));
    }
  }

  // The vertex stage: constants at (0, 0), outputs from location 0 (what
  // fixed_function.frag reads), no flipY (the viewport flips).
  vs11::GlslOptions glsl;
  glsl.inputs = shader.bindings;
  glsl.constantSet = 0;
  glsl.constantBinding = 0;
  glsl.firstOutputLocation = 0;
  glsl.flipY = false;
  StageTimer translateTime(times, "shader to GLSL and SPIR-V");
  const vs11::GlslResult emitted = vs11::emitGlsl(shader.program, glsl);
  if (!emitted.error.empty()) return makeError(where + "GLSL emission failed: " + emitted.error);
  const vs11::SpirvResult spirv =
      vsskin::compileGlslToSpirvCached(emitted.source, vs11::ShaderStage::Vertex, shader.path.filename().string());
  if (!spirv.ok()) return makeError(where + "SPIR-V compilation failed: " + spirv.error);

  translateTime.stop();

  VsSkinRenderer r;
  r.frames_ = FrameCopies::make(framesInFlight, "VsSkinRenderer");
  r.glsl_ = emitted.source;
  StageTimer buffersTime(times, "vertex and index buffers");
  Result<SkinBatchBuffers> buffers = SkinBatchBuffers::create(device, shader, mesh, framesInFlight);
  if (!buffers) return buffers.failure();
  r.buffers_ = std::move(buffers).value();

  // Set 1 and the push constants of every draw; see MaterialBindings. The
  // byte counts are checked here so that a bad texture is a Result, not the
  // std::invalid_argument gpu::uploadTextures would throw.
  if (Result<void> pixels = checkTexturePixels(materials); !pixels) return pixels.failure();
  buffersTime.stop();
  StageTimer texturesTime(times, "textures (upload, mips)");
  r.materials_ = MaterialBindings::create(device, materials, defaultLook(defaultAlbedo), pool);
  texturesTime.stop();

  const VkDescriptorSetLayoutBinding constantBinding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1,
                                                     VK_SHADER_STAGE_VERTEX_BIT, nullptr};
  r.constantSetLayout_ = gpu::createDescriptorSetLayout(device, {&constantBinding, 1});
  const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC, 1};
  r.pool_ = gpu::createDescriptorPool(device, {&poolSize, 1}, 1);
  r.constantSet_ = gpu::allocateDescriptorSet(device, r.pool_, r.constantSetLayout_);
  gpu::writeBufferDescriptor(device, r.constantSet_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER_DYNAMIC,
                             r.buffers_.constantBuffer(), r.buffers_.constantRange());

  const std::vector<vsskin::SkinBatch>& batches = r.buffers_.batches();
  std::vector<uint32_t> flags;
  std::vector<glm::vec3> centers;
  for (size_t i = 0; i < batches.size(); ++i) {
    const vsskin::SkinBatch& batch = batches[i];
    if (batch.indexCount == 0) continue;
    r.draws_.push_back({batch.firstIndex, batch.indexCount, r.buffers_.constantOffset(i),
                        r.materials_.descriptorSet(batch.material), r.materials_.constants(batch.material)});
    if (linearLight) r.draws_.back().material.flags |= shared::MATERIAL_LINEAR_LIGHT;
    flags.push_back(r.draws_.back().material.flags);
    centers.push_back(batchCenter(mesh, batch));
  }

  r.layout_ = r.materials_.createPipelineLayout(device, r.constantSetLayout_);

  gpu::GraphicsPipelineDesc desc;  // MeshRenderer's cull mode, front face and depth test
  desc.layout = r.layout_;
  desc.renderPass = renderPass;
  desc.vertexSpirv = spirv.words;
  desc.fragmentSpirv = fixed_function_frag_spv;
  desc.bindings = r.buffers_.vertexInput().bindings;
  desc.attributes = r.buffers_.vertexInput().attributes;
  desc.samples = samples;
  const StageTimer pipelinesTime(times, "pipelines");
  r.pipelines_ = MaterialPipelines::create(device, desc, std::move(flags), std::move(centers));
  if (wireframe) {
    r.wirePipeline_ =
        gpu::createGraphicsPipeline(device, materialPipelineDesc(gpu::wireframeOverlay(desc), shared::MATERIAL_UNLIT));
  }
  return r;
}

void VsSkinRenderer::record(VkCommandBuffer cmd, VkExtent2D extent) const {
  gpu::setViewportYUp(cmd, extent);
  buffers_.bindGeometry(cmd, frames_.current);
  const uint32_t frameOffset = buffers_.constantOffset(0, frames_.current);
  pipelines_.record(cmd, [&](uint32_t i) {
    const Draw& draw = draws_[i];
    const uint32_t offset = frameOffset + draw.constantOffset;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &constantSet_, 1, &offset);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 1, 1, &draw.materialSet, 0, nullptr);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(draw.material), &draw.material);
    vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, 0, 0);
  });
}

void VsSkinRenderer::recordWireframe(VkCommandBuffer cmd, VkExtent2D extent, const glm::vec4& color) const {
  if (wirePipeline_.get() == VK_NULL_HANDLE) {
    throw std::logic_error("VsSkinRenderer::recordWireframe: the renderer was made without a wireframe pipeline");
  }
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, wirePipeline_);
  gpu::setViewportYUp(cmd, extent);
  buffers_.bindGeometry(cmd, frames_.current);
  const uint32_t frameOffset = buffers_.constantOffset(0, frames_.current);
  shared::MaterialConstants unlit{};
  unlit.baseColorFactor = color;
  unlit.flags = shared::MATERIAL_UNLIT;
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(unlit), &unlit);
  for (const Draw& draw : draws_) {
    const uint32_t offset = frameOffset + draw.constantOffset;
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &constantSet_, 1, &offset);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 1, 1, &draw.materialSet, 0, nullptr);
    vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, 0, 0);
  }
}

}  // namespace skinview::render
