#include "engine/render/mesh_renderer.hpp"

#include <cstring>
#include <stdexcept>

#include <glm/gtc/matrix_inverse.hpp>

#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/pipeline.hpp"
#include "shaders/mesh.frag.spv.h"
#include "shaders/mesh.vert.spv.h"

namespace skinview::render {

shared::FrameUniforms litFrameUniforms(const OrbitCamera& camera, float aspect) {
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

MeshRenderer MeshRenderer::create(const gpu::Device& device, VkRenderPass renderPass, const scene::Mesh& mesh) {
  if (mesh.indices.size() < 3) throw std::invalid_argument("MeshRenderer: the mesh has no triangle");
  MeshRenderer r;
  const VkDeviceSize vertexBytes = mesh.vertices.size() * sizeof(scene::MeshVertex);
  const VkDeviceSize indexBytes = mesh.indices.size() * sizeof(uint32_t);
  // Host-visible buffers: on lavapipe that is device memory too, and a static
  // mesh of this size needs no staging copy elsewhere either.
  r.vertices_ = gpu::createBuffer(device, vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  std::memcpy(r.vertices_.mapped, mesh.vertices.data(), vertexBytes);
  r.indices_ = gpu::createBuffer(device, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  std::memcpy(r.indices_.mapped, mesh.indices.data(), indexBytes);
  r.indexCount_ = static_cast<uint32_t>(mesh.indices.size());
  r.uniforms_ = gpu::createBuffer(device, sizeof(shared::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  gpu::MemoryUse::HostVisible);

  const VkDescriptorSetLayoutBinding binding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                                             VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  r.setLayout_ = gpu::createDescriptorSetLayout(device, {&binding, 1});
  const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1};
  r.pool_ = gpu::createDescriptorPool(device, {&poolSize, 1}, 1);
  r.set_ = gpu::allocateDescriptorSet(device, r.pool_, r.setLayout_);
  gpu::writeBufferDescriptor(device, r.set_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, r.uniforms_.buffer,
                             sizeof(shared::FrameUniforms));
  r.layout_ = gpu::createPipelineLayout(device, r.setLayout_);

  gpu::GraphicsPipelineDesc desc;
  desc.layout = r.layout_;
  desc.renderPass = renderPass;
  desc.vertexSpirv = mesh_vert_spv;
  desc.fragmentSpirv = mesh_frag_spv;
  desc.bindings = {{0, sizeof(scene::MeshVertex), VK_VERTEX_INPUT_RATE_VERTEX}};
  desc.attributes = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::MeshVertex, position)},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, offsetof(scene::MeshVertex, normal)},
  };
  r.pipeline_ = gpu::createGraphicsPipeline(device, desc);
  return r;
}

void MeshRenderer::setUniforms(const shared::FrameUniforms& uniforms) {
  std::memcpy(uniforms_.mapped, &uniforms, sizeof(uniforms));
}

void MeshRenderer::record(VkCommandBuffer cmd, VkExtent2D extent) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  gpu::setViewportYUp(cmd, extent);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &set_, 0, nullptr);
  const VkBuffer vertexBuffer = vertices_.buffer;
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
  vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
  vkCmdDrawIndexed(cmd, indexCount_, 1, 0, 0, 0);
}

}  // namespace skinview::render
