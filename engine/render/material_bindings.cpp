#include "engine/render/material_bindings.hpp"

#include <array>
#include <stdexcept>
#include <string>

#include "engine/gpu/check.hpp"
#include "engine/gpu/descriptors.hpp"
#include "engine/gpu/loader.hpp"

namespace skinview::render {
namespace {

// The texture of a draw without a base colour texture: one opaque white
// texel, so that sampling it (were the shader to) multiplies by exactly 1.
constexpr std::array<uint8_t, 4> kWhiteTexel{255, 255, 255, 255};
// Set 1: binding 0 the base colour texture, binding 1 the emissive one.
constexpr uint32_t kTextureBindings = 2;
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

shared::MaterialConstants materialConstants(const scene::Material& material) {
  shared::MaterialConstants c{};
  c.baseColorFactor = material.baseColorFactor;
  c.flags = material.baseColorTexture ? shared::MATERIAL_BASE_COLOR_TEXTURE : 0u;
  if (material.alphaMode == scene::AlphaMode::Mask) c.flags |= shared::MATERIAL_ALPHA_MASK;
  if (material.alphaMode == scene::AlphaMode::Blend) c.flags |= shared::MATERIAL_ALPHA_BLEND;
  if (material.doubleSided) c.flags |= shared::MATERIAL_DOUBLE_SIDED;
  if (material.unlit) c.flags |= shared::MATERIAL_KHR_UNLIT;
  c.alphaCutoff = material.alphaCutoff;
  if (material.emissiveTexture) c.flags |= shared::MATERIAL_EMISSIVE_TEXTURE;
  // Affine 2x3 rows of a column-major glm::mat3 (t[column][row]).
  const auto rows = [](const glm::mat3& t, glm::vec4& row0, glm::vec4& row1) {
    row0 = glm::vec4(t[0][0], t[1][0], t[2][0], 0.0f);
    row1 = glm::vec4(t[0][1], t[1][1], t[2][1], 0.0f);
  };
  rows(material.baseColorUvTransform, c.uvRow0, c.uvRow1);
  rows(material.emissiveUvTransform, c.emissiveUvRow0, c.emissiveUvRow1);
  c.emissive = glm::vec4(material.emissiveFactor, 0.0f);
  return c;
}

}  // namespace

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

Result<void> checkTexturePixels(const scene::MaterialLibrary& library) {
  for (const scene::Texture& t : library.textures) {
    if (t.rgba.size() != size_t{t.width} * t.height * 4) {
      return makeError("texture '" + t.name + "' holds " + std::to_string(t.rgba.size()) + " bytes, not " +
                       std::to_string(t.width) + " x " + std::to_string(t.height) + " x 4");
    }
  }
  return {};
}

MaterialBindings MaterialBindings::create(const gpu::Device& device, const scene::MaterialLibrary& library,
                                          const shared::MaterialConstants& defaultLook, WorkerPool* pool) {
  MaterialBindings b;
  // Textures: every one of the library, once, then the white one (last).
  std::vector<gpu::TextureSource> sources;
  sources.reserve(library.textures.size() + 1);
  for (const scene::Texture& t : library.textures) {
    sources.push_back({t.name, {t.width, t.height}, t.rgba, t.sampler.mipmapFilter.has_value()});
  }
  sources.push_back({"default white", {1, 1}, kWhiteTexel, false});
  b.textures_ = gpu::uploadTextures(device, sources, pool);
  for (const gpu::TextureImage& t : b.textures_) {
    if (!t.mipFallbackReason.empty()) b.notes_.push_back(t.mipFallbackReason);
  }
  const gpu::TextureImage& white = b.textures_.back();

  const std::array<VkDescriptorSetLayoutBinding, kTextureBindings> textureBindings{{
      {0, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr},
      {1, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, VK_SHADER_STAGE_FRAGMENT_BIT, nullptr}}};
  b.setLayout_ = gpu::createDescriptorSetLayout(device, textureBindings);
  // One set per library material plus the default look's.
  const uint32_t setCount = static_cast<uint32_t>(library.materials.size()) + 1;
  const VkDescriptorPoolSize poolSize{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, setCount * kTextureBindings};
  b.pool_ = gpu::createDescriptorPool(device, {&poolSize, 1}, setCount);

  // Binding `binding` of `set`: texture `texture` of the library, or white.
  const auto bind = [&](VkDescriptorSet set, uint32_t binding, std::optional<uint32_t> texture) {
    if (texture) {
      gpu::writeTextureDescriptor(device, set, binding, b.textures_[*texture],
                                  b.samplerFor(device, samplerDesc(library.textures[*texture].sampler)));
    } else {
      gpu::writeTextureDescriptor(device, set, binding, white, b.samplerFor(device, kWhiteSampler));
    }
  };
  b.sets_.reserve(setCount);
  b.constants_.reserve(setCount);
  for (const scene::Material& m : library.materials) {
    const VkDescriptorSet set = gpu::allocateDescriptorSet(device, b.pool_, b.setLayout_);
    bind(set, 0, m.baseColorTexture);
    bind(set, 1, m.emissiveTexture);
    b.sets_.push_back(set);
    b.constants_.push_back(materialConstants(m));
  }
  const VkDescriptorSet defaultSet = gpu::allocateDescriptorSet(device, b.pool_, b.setLayout_);
  bind(defaultSet, 0, std::nullopt);
  bind(defaultSet, 1, std::nullopt);
  b.sets_.push_back(defaultSet);
  b.constants_.push_back(defaultLook);
  return b;
}

VkSampler MaterialBindings::samplerFor(const gpu::Device& device, const gpu::SamplerDesc& desc) {
  for (const SamplerEntry& e : samplers_) {
    if (e.desc == desc) return e.sampler;
  }
  samplers_.push_back({desc, gpu::createSampler(device, desc)});
  return samplers_.back().sampler;
}

gpu::PipelineLayout MaterialBindings::createPipelineLayout(const gpu::Device& device,
                                                           VkDescriptorSetLayout set0Layout) const {
  const VkDescriptorSetLayout setLayouts[] = {set0Layout, setLayout_};
  const VkPushConstantRange pushRange{VK_SHADER_STAGE_FRAGMENT_BIT, 0, sizeof(shared::MaterialConstants)};
  VkPipelineLayoutCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO;
  info.setLayoutCount = 2;
  info.pSetLayouts = setLayouts;
  info.pushConstantRangeCount = 1;
  info.pPushConstantRanges = &pushRange;
  VkPipelineLayout layout = VK_NULL_HANDLE;
  VK_CHECK(vkCreatePipelineLayout(device, &info, nullptr, &layout));
  return gpu::PipelineLayout(device, layout);
}

VkDescriptorSet MaterialBindings::descriptorSet(std::optional<uint32_t> material) const {
  if (!material) return sets_.back();
  // The last entry is the default look's, not a material's.
  if (*material + size_t{1} >= sets_.size()) throw std::out_of_range("MaterialBindings: no material " + std::to_string(*material));
  return sets_[*material];
}

const shared::MaterialConstants& MaterialBindings::constants(std::optional<uint32_t> material) const {
  if (!material) return constants_.back();
  if (*material + size_t{1} >= constants_.size()) throw std::out_of_range("MaterialBindings: no material " + std::to_string(*material));
  return constants_[*material];
}

}  // namespace skinview::render
