#include "engine/render/mesh_renderer.hpp"

#include <cstring>
#include <optional>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>

#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/pipeline.hpp"
#include "shaders/mesh.frag.spv.h"
#include "shaders/mesh.vert.spv.h"

namespace skinview::render {
namespace {

// A submesh without a material: FrameUniforms.baseColor as albedo, untextured.
shared::MaterialConstants defaultLookConstants() {
  shared::MaterialConstants c{};
  c.baseColorFactor = glm::vec4(1.0f);  // ignored under MATERIAL_USE_FRAME_BASE_COLOR
  c.flags = shared::MATERIAL_USE_FRAME_BASE_COLOR;
  return c;
}

// Checks what record() and the descriptor writes rely on; the messages name
// the submesh, material or texture by index.
void validateMesh(const MeshUpload& mesh) {
  if (mesh.indices.size() < 3) throw std::invalid_argument("MeshRenderer: the mesh has no triangle");
  if (!mesh.writeVertices || mesh.positions == nullptr || mesh.positionStrideBytes < sizeof(glm::vec3)) {
    throw std::invalid_argument("MeshRenderer: the upload has no vertex writer or no host positions");
  }
  const scene::MaterialLibrary* library = mesh.materials;
  for (size_t i = 0; i < mesh.submeshes.size(); ++i) {
    const scene::Submesh& s = mesh.submeshes[i];
    const std::string which = "MeshRenderer: submesh " + std::to_string(i);
    if (uint64_t{s.firstIndex} + s.indexCount > mesh.indices.size()) {
      throw std::invalid_argument(which + " draws indices " + std::to_string(s.firstIndex) + ".." +
                                  std::to_string(uint64_t{s.firstIndex} + s.indexCount) + " of " +
                                  std::to_string(mesh.indices.size()));
    }
    if (!s.material) continue;
    if (library == nullptr) throw std::invalid_argument(which + " names material " + std::to_string(*s.material) +
                                                        " but the mesh has no material library");
    if (*s.material >= library->materials.size()) {
      throw std::invalid_argument(which + " names material " + std::to_string(*s.material) + " of " +
                                  std::to_string(library->materials.size()));
    }
  }
  if (library == nullptr) return;
  for (size_t m = 0; m < library->materials.size(); ++m) {
    const std::optional<uint32_t> texture = scene::missingTexture(library->materials[m], library->textures.size());
    if (texture) {
      throw std::invalid_argument("MeshRenderer: material " + std::to_string(m) + " ('" + library->materials[m].name +
                                  "') names texture " + std::to_string(*texture) + " of " +
                                  std::to_string(library->textures.size()));
    }
  }
}

}  // namespace

shared::FrameUniforms litFrameUniforms(const view::OrbitCamera& camera, float aspect) {
  shared::FrameUniforms u{};
  u.viewProjection = camera.projection(aspect) * camera.view();
  u.model = glm::mat4(1.0f);
  u.normalMatrix = glm::inverseTranspose(u.model);
  u.lightDirection = glm::vec4(glm::normalize(glm::vec3(0.45f, -0.75f, -0.5f)), 0.0f);
  u.lightColor = glm::vec4(1.0f, 0.96f, 0.9f, 0.0f);
  u.ambientSky = glm::vec4(0.36f, 0.40f, 0.48f, 0.0f);
  u.ambientGround = glm::vec4(0.16f, 0.13f, 0.12f, 0.0f);
  u.baseColor = glm::vec4(0.86f, 0.62f, 0.50f, 0.25f);
  u.cameraPosition = glm::vec4(camera.eye(), 1.0f);
  return u;
}

MeshRenderer MeshRenderer::create(const gpu::Device& device, VkRenderPass renderPass, const scene::Mesh& mesh,
                                  VkSampleCountFlagBits samples, bool wireframe, StageTimes* times,
                                  uint32_t framesInFlight) {
  MeshUpload upload;
  upload.vertexCount = mesh.vertices.size();
  upload.writeVertices = [&mesh](std::span<scene::MeshVertex> out) {
    std::copy(mesh.vertices.begin(), mesh.vertices.end(), out.begin());
  };
  upload.positions = mesh.vertices.empty() ? nullptr : &mesh.vertices[0].position.x;
  upload.positionStrideBytes = sizeof(scene::MeshVertex);
  upload.indices = mesh.indices;
  upload.submeshes = mesh.submeshes;
  upload.materials = mesh.materials.get();
  return create(device, renderPass, upload, samples, wireframe, times, framesInFlight);
}

MeshRenderer MeshRenderer::create(const gpu::Device& device, VkRenderPass renderPass, const MeshUpload& mesh,
                                  VkSampleCountFlagBits samples, bool wireframe, StageTimes* times,
                                  uint32_t framesInFlight) {
  validateMesh(mesh);
  StageTimer buffersTime(times, "vertex and index buffers");
  MeshRenderer r;
  r.frames_ = FrameCopies::make(framesInFlight, "MeshRenderer");
  r.vertexCount_ = mesh.vertexCount;
  const VkDeviceSize vertexBytes = mesh.vertexCount * sizeof(scene::MeshVertex);
  const VkDeviceSize indexBytes = mesh.indices.size() * sizeof(uint32_t);
  // Host-visible buffers: on lavapipe that is device memory too, and a static
  // mesh of this size needs no staging copy elsewhere either.
  // Every copy starts as the upload (a frame rewrites positions and normals
  // only), written by the upload itself: mapped memory can be slow to read.
  for (uint32_t f = 0; f < r.frames_.count; ++f) {
    r.vertices_.push_back(
        gpu::createBuffer(device, vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible));
    mesh.writeVertices(
        std::span<scene::MeshVertex>(static_cast<scene::MeshVertex*>(r.vertices_[f].mapped), mesh.vertexCount));
    r.uniforms_.push_back(gpu::createBuffer(device, sizeof(shared::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                            gpu::MemoryUse::HostVisible));
  }
  r.indices_ = gpu::createBuffer(device, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  std::memcpy(r.indices_.mapped, mesh.indices.data(), indexBytes);

  // Set 1 and the push constants of every draw; see MaterialBindings.
  static const scene::MaterialLibrary kNoLibrary;
  const scene::MaterialLibrary& library = mesh.materials != nullptr ? *mesh.materials : kNoLibrary;
  buffersTime.stop();
  StageTimer texturesTime(times, "textures (upload, mips)");
  r.materials_ = MaterialBindings::create(device, library, defaultLookConstants(), mesh.pool);
  texturesTime.stop();

  const VkDescriptorSetLayoutBinding frameBinding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                                                  VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  r.frameSetLayout_ = gpu::createDescriptorSetLayout(device, {&frameBinding, 1});
  const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, r.frames_.count};
  r.pool_ = gpu::createDescriptorPool(device, {&poolSize, 1}, r.frames_.count);
  for (const gpu::BufferResource& uniforms : r.uniforms_) {
    r.frameSets_.push_back(gpu::allocateDescriptorSet(device, r.pool_, r.frameSetLayout_));
    gpu::writeBufferDescriptor(device, r.frameSets_.back(), 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uniforms.buffer,
                               sizeof(shared::FrameUniforms));
  }

  std::vector<uint32_t> flags;
  std::vector<glm::vec3> centers;
  auto draw = [&](uint32_t firstIndex, uint32_t indexCount, std::optional<uint32_t> material) {
    r.draws_.push_back({firstIndex, indexCount, r.materials_.descriptorSet(material), r.materials_.constants(material)});
    flags.push_back(r.draws_.back().constants.flags);
    // Where BLEND draws sort from: the centre of the draw's vertices as given.
    glm::dvec3 sum(0.0);
    const auto* base = reinterpret_cast<const unsigned char*>(mesh.positions);
    for (uint32_t i = firstIndex; i < firstIndex + indexCount; ++i) {
      const auto* p = reinterpret_cast<const float*>(base + size_t{mesh.indices[i]} * mesh.positionStrideBytes);
      sum += glm::dvec3(p[0], p[1], p[2]);
    }
    centers.push_back(glm::vec3(indexCount ? sum / static_cast<double>(indexCount) : sum));
  };
  if (mesh.submeshes.empty()) draw(0, static_cast<uint32_t>(mesh.indices.size()), std::nullopt);
  for (const scene::Submesh& s : mesh.submeshes) {
    if (s.indexCount != 0) draw(s.firstIndex, s.indexCount, s.material);
  }

  r.layout_ = r.materials_.createPipelineLayout(device, r.frameSetLayout_);

  gpu::GraphicsPipelineDesc desc;
  desc.layout = r.layout_;
  desc.renderPass = renderPass;
  desc.vertexSpirv = mesh_vert_spv;
  desc.fragmentSpirv = mesh_frag_spv;
  desc.bindings = {{0, sizeof(scene::MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.attributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::MeshVertex, position)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::MeshVertex, normal)},
      {2, 0, VK_FORMAT_R32G32_SFLOAT, offsetof(scene::MeshVertex, texcoord)},
      {3, 0, VK_FORMAT_R32G32B32A32_SFLOAT, offsetof(scene::MeshVertex, color)},
  };
  desc.samples = samples;
  const StageTimer pipelinesTime(times, "pipelines");
  r.pipelines_ = MaterialPipelines::create(device, desc, std::move(flags), std::move(centers));
  if (wireframe) {
    r.wirePipeline_ =
        gpu::createGraphicsPipeline(device, materialPipelineDesc(gpu::wireframeOverlay(desc), shared::MATERIAL_UNLIT));
  }
  return r;
}

skin::SkinningOutput MeshRenderer::skinningTarget(bool withNormals) {
  auto* first = static_cast<scene::MeshVertex*>(vertices_[frames_.current].mapped);
  skin::SkinningOutput out;
  out.positions = skin::StridedVec3(&first->position.x, vertexCount_, sizeof(scene::MeshVertex));
  if (withNormals) out.normals = skin::StridedVec3(&first->normal.x, vertexCount_, sizeof(scene::MeshVertex));
  return out;
}

void MeshRenderer::setUniforms(const shared::FrameUniforms& uniforms) {
  std::memcpy(uniforms_[frames_.current].mapped, &uniforms, sizeof(uniforms));
  pipelines_.sortFor(glm::vec3(uniforms.cameraPosition));
}

void MeshRenderer::bind(VkCommandBuffer cmd, VkExtent2D extent) const {
  gpu::setViewportYUp(cmd, extent);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &frameSets_[frames_.current], 0,
                          nullptr);
  const VkBuffer vertexBuffer = vertices_[frames_.current].buffer;
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
  vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
}

void MeshRenderer::record(VkCommandBuffer cmd, VkExtent2D extent) const {
  bind(cmd, extent);
  pipelines_.record(cmd, [&](uint32_t i) {
    const Draw& draw = draws_[i];
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 1, 1, &draw.materialSet, 0, nullptr);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(draw.constants), &draw.constants);
    vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, 0, 0);
  });
}

void MeshRenderer::recordWireframe(VkCommandBuffer cmd, VkExtent2D extent, const glm::vec4& color) const {
  if (wirePipeline_.get() == VK_NULL_HANDLE) {
    throw std::logic_error("MeshRenderer::recordWireframe: the renderer was made without a wireframe pipeline");
  }
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, wirePipeline_);
  bind(cmd, extent);
  shared::MaterialConstants unlit{};
  unlit.baseColorFactor = color;
  unlit.flags = shared::MATERIAL_UNLIT;
  vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(unlit), &unlit);
  for (const Draw& draw : draws_) {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 1, 1, &draw.materialSet, 0, nullptr);
    vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, 0, 0);
  }
}

}  // namespace skinview::render
