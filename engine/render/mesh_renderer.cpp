#include "engine/render/mesh_renderer.hpp"

#include <array>
#include <cstring>
#include <stdexcept>
#include <string>

#include <glm/gtc/matrix_inverse.hpp>

#include "engine/gpu/check.hpp"
#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/pipeline.hpp"
#include "shaders/mesh.frag.spv.h"
#include "shaders/mesh.vert.spv.h"

namespace skinview::render {
namespace {

// The default look's texture: one opaque white texel, so that sampling it
// (were the shader to) multiplies by exactly 1.
constexpr std::array<uint8_t, 4> kWhiteTexel{255, 255, 255, 255};
constexpr gpu::SamplerDesc kWhiteSampler{VK_FILTER_NEAREST, VK_FILTER_NEAREST, std::nullopt,
                                         VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE};

VkFilter toVk(scene::TextureFilter filter) {
  return filter == scene::TextureFilter::Nearest ? VK_FILTER_NEAREST : VK_FILTER_LINEAR;
}

VkSamplerAddressMode toVk(scene::TextureWrap wrap) {
  switch (wrap) {
    case scene::TextureWrap::Repeat: return VK_SAMPLER_ADDRESS_MODE_REPEAT;
    case scene::TextureWrap::ClampToEdge: return VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;
    case scene::TextureWrap::MirroredRepeat: return VK_SAMPLER_ADDRESS_MODE_MIRRORED_REPEAT;
  }
  return VK_SAMPLER_ADDRESS_MODE_REPEAT;
}

shared::MaterialConstants defaultLookConstants() {
  shared::MaterialConstants c{};
  c.baseColorFactor = glm::vec4(1.0f);  // ignored under MATERIAL_USE_FRAME_BASE_COLOR
  c.flags = shared::MATERIAL_USE_FRAME_BASE_COLOR;
  return c;
}

shared::MaterialConstants materialConstants(const scene::Material& material) {
  shared::MaterialConstants c{};
  c.baseColorFactor = material.baseColorFactor;
  c.flags = material.baseColorTexture ? shared::MATERIAL_BASE_COLOR_TEXTURE : 0u;
  return c;
}

// Checks what record() and the descriptor writes rely on; the messages name
// the submesh, material or texture by index.
void validateMesh(const scene::Mesh& mesh) {
  if (mesh.indices.size() < 3) throw std::invalid_argument("MeshRenderer: the mesh has no triangle");
  const scene::MaterialLibrary* library = mesh.materials.get();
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
    const std::optional<uint32_t> texture = library->materials[m].baseColorTexture;
    if (texture && *texture >= library->textures.size()) {
      throw std::invalid_argument("MeshRenderer: material " + std::to_string(m) + " ('" + library->materials[m].name +
                                  "') names texture " + std::to_string(*texture) + " of " +
                                  std::to_string(library->textures.size()));
    }
  }
}

}  // namespace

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

gpu::SamplerDesc samplerDesc(const scene::TextureSampler& sampler) {
  gpu::SamplerDesc d;
  d.magFilter = toVk(sampler.magFilter);
  d.minFilter = toVk(sampler.minFilter);
  if (sampler.mipmapFilter) {
    d.mipmapMode = *sampler.mipmapFilter == scene::TextureFilter::Nearest ? VK_SAMPLER_MIPMAP_MODE_NEAREST
                                                                          : VK_SAMPLER_MIPMAP_MODE_LINEAR;
  }
  d.addressU = toVk(sampler.wrapS);
  d.addressV = toVk(sampler.wrapT);
  return d;
}

MeshRenderer MeshRenderer::create(const gpu::Device& device, VkRenderPass renderPass, const scene::Mesh& mesh) {
  validateMesh(mesh);
  MeshRenderer r;
  const VkDeviceSize vertexBytes = mesh.vertices.size() * sizeof(scene::MeshVertex);
  const VkDeviceSize indexBytes = mesh.indices.size() * sizeof(uint32_t);
  // Host-visible buffers: on lavapipe that is device memory too, and a static
  // mesh of this size needs no staging copy elsewhere either.
  r.vertices_ = gpu::createBuffer(device, vertexBytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  std::memcpy(r.vertices_.mapped, mesh.vertices.data(), vertexBytes);
  r.indices_ = gpu::createBuffer(device, indexBytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, gpu::MemoryUse::HostVisible);
  std::memcpy(r.indices_.mapped, mesh.indices.data(), indexBytes);
  r.uniforms_ = gpu::createBuffer(device, sizeof(shared::FrameUniforms), VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT,
                                  gpu::MemoryUse::HostVisible);

  // Textures: every one of the library, once, then the white one (last).
  static const scene::MaterialLibrary kNoLibrary;
  const scene::MaterialLibrary& library = mesh.materials ? *mesh.materials : kNoLibrary;
  std::vector<gpu::TextureSource> sources;
  sources.reserve(library.textures.size() + 1);
  for (const scene::Texture& t : library.textures) {
    sources.push_back({t.name, {t.width, t.height}, t.rgba, t.sampler.mipmapFilter.has_value()});
  }
  sources.push_back({"default white", {1, 1}, kWhiteTexel, false});
  r.textures_ = gpu::uploadTextures(device, sources);
  for (const gpu::TextureImage& t : r.textures_) {
    if (!t.mipFallbackReason.empty()) r.notes_.push_back(t.mipFallbackReason);
  }
  const gpu::TextureImage& white = r.textures_.back();

  // One VkSampler per distinct state; few enough for a linear search.
  auto samplerFor = [&](const gpu::SamplerDesc& desc) -> VkSampler {
    for (const SamplerEntry& e : r.samplers_) {
      if (e.desc == desc) return e.sampler;
    }
    r.samplers_.push_back({desc, gpu::createSampler(device, desc)});
    return r.samplers_.back().sampler;
  };

  const VkDescriptorSetLayoutBinding frameBinding{0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1,
                                                  VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  r.frameSetLayout_ = gpu::createDescriptorSetLayout(device, {&frameBinding, 1});
  const VkDescriptorSetLayoutBinding textureBinding{0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1,
                                                    VK_SHADER_STAGE_FRAGMENT_BIT, nullptr};
  r.materialSetLayout_ = gpu::createDescriptorSetLayout(device, {&textureBinding, 1});

  // Set 0 once; set 1 per library material plus the default look's.
  const uint32_t materialSets = static_cast<uint32_t>(library.materials.size()) + 1;
  const VkDescriptorPoolSize poolSizes[] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1},
                                            {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, materialSets}};
  r.pool_ = gpu::createDescriptorPool(device, poolSizes, 1 + materialSets);
  r.frameSet_ = gpu::allocateDescriptorSet(device, r.pool_, r.frameSetLayout_);
  gpu::writeBufferDescriptor(device, r.frameSet_, 0, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, r.uniforms_.buffer,
                             sizeof(shared::FrameUniforms));

  const VkDescriptorSet defaultSet = gpu::allocateDescriptorSet(device, r.pool_, r.materialSetLayout_);
  gpu::writeTextureDescriptor(device, defaultSet, 0, white, samplerFor(kWhiteSampler));
  std::vector<VkDescriptorSet> librarySets;
  librarySets.reserve(library.materials.size());
  for (const scene::Material& m : library.materials) {
    const VkDescriptorSet set = gpu::allocateDescriptorSet(device, r.pool_, r.materialSetLayout_);
    if (m.baseColorTexture) {
      const uint32_t t = *m.baseColorTexture;
      gpu::writeTextureDescriptor(device, set, 0, r.textures_[t], samplerFor(samplerDesc(library.textures[t].sampler)));
    } else {
      gpu::writeTextureDescriptor(device, set, 0, white, samplerFor(kWhiteSampler));
    }
    librarySets.push_back(set);
  }

  if (mesh.submeshes.empty()) {
    r.draws_.push_back({0, static_cast<uint32_t>(mesh.indices.size()), defaultSet, defaultLookConstants()});
  }
  for (const scene::Submesh& s : mesh.submeshes) {
    if (s.indexCount == 0) continue;
    if (s.material) {
      r.draws_.push_back({s.firstIndex, s.indexCount, librarySets[*s.material],
                          materialConstants(library.materials[*s.material])});
    } else {
      r.draws_.push_back({s.firstIndex, s.indexCount, defaultSet, defaultLookConstants()});
    }
  }

  const VkDescriptorSetLayout setLayouts[] = {r.frameSetLayout_, r.materialSetLayout_};
  const VkPushConstantRange pushRange{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(shared::MaterialConstants)};
  VkPipelineLayoutCreateInfo layoutInfo{};
  layoutInfo.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  layoutInfo.setLayoutCount = 2;
  layoutInfo.pSetLayouts = setLayouts;
  layoutInfo.pushConstantRangeCount = 1;
  layoutInfo.pPushConstantRanges = &pushRange;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &layoutInfo, nullptr, &layout));
  r.layout_ = gpu::PipelineLayout(device, layout);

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
  r.pipeline_ = gpu::createGraphicsPipeline(device, desc);
  return r;
}

void MeshRenderer::setUniforms(const shared::FrameUniforms& uniforms) {
  std::memcpy(uniforms_.mapped, &uniforms, sizeof(uniforms));
}

void MeshRenderer::record(VkCommandBuffer cmd, VkExtent2D extent) const {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_);
  gpu::setViewportYUp(cmd, extent);
  vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 0, 1, &frameSet_, 0, nullptr);
  const VkBuffer vertexBuffer = vertices_.buffer;
  const VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vertexBuffer, &offset);
  vkCmdBindIndexBuffer(cmd, indices_.buffer, 0, VK_INDEX_TYPE_UINT32);
  for (const Draw& draw : draws_) {
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout_, 1, 1, &draw.materialSet, 0, nullptr);
    vkCmdPushConstants(cmd, layout_, VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(draw.constants), &draw.constants);
    vkCmdDrawIndexed(cmd, draw.indexCount, 1, draw.firstIndex, 0, 0);
  }
}

}  // namespace skinview::render
