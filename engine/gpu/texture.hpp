#pragma once
// Sampled textures: 8-bit RGBA images uploaded through a staging buffer into
// device-local VK_FORMAT_R8G8B8A8_SRGB images (so that shaders read linear
// values), optionally with a full mip chain (made on the CPU as a linear blit
// would make it: engine/image/mip_chain.hpp), and the
// samplers that read them. Host-side data only comes in as spans; this layer
// knows nothing of scene materials (render/mesh_renderer.cpp translates them).
#include <vulkan/vulkan.h>

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/util/worker_pool.hpp"

namespace skinview::gpu {

// Texel data is sRGB-encoded (as glTF images are); the SRGB format decodes it
// when sampling (and the mip levels are averaged in linear light).
inline constexpr VkFormat kTextureFormat = VK_FORMAT_R8G8B8A8_SRGB;


// One image to upload. The spans must stay valid for the uploadTextures call only.
struct TextureSource {
  std::string_view name;          // for messages ("texture 'albedo.png' ...")
  VkExtent2D extent{};            // texels; each side 1..maxImageDimension2D
  std::span<const uint8_t> rgba;  // exactly width * height * 4 bytes, rows top to bottom, R G B A
  bool mipmapped = false;         // generate the full mip chain (see mipChainUnsupportedReason)
};

struct TextureImage {
  DeviceMemory memory;  // declared first: destroyed after the image
  Image image;
  ImageView view;  // all mip levels, colour aspect
  VkExtent2D extent{};
  uint32_t mipLevels = 1;
  // Why a requested mip chain was not made (the image then has one level and
  // samples as unmipmapped); empty when it was made or was not requested.
  std::string mipFallbackReason;
};

// floor(log2(max(width, height))) + 1: the levels down to 1x1.
uint32_t fullMipLevelCount(VkExtent2D extent);

// Why a mip chain cannot be sampled from an image whose optimal-tiling format
// features are `features` (no linear filtering, named); nullopt when it can.
std::optional<std::string> mipChainUnsupportedReason(VkFormatFeatureFlags features);

// Staging memory one upload holds at once, unless a single texture needs more:
// a model's textures go up in batches of about this size, each waited for,
// so that many large textures are not all in staging memory beside their
// images (eight 2048x2048 ones took 171 MiB of it).
inline constexpr VkDeviceSize kTextureStagingBudget = VkDeviceSize{64} << 20;

// Uploads every source and waits for it, in batches of at most
// `stagingBudget` staging bytes (one source per batch at least); the mip
// chains are made on `pool`'s threads, a texture per part, when given (null:
// on the caller). Each image ends in SHADER_READ_ONLY_OPTIMAL, readable from
// the fragment stage. The result has one TextureImage per source, in order,
// the same however the sources are batched or threaded. Throws
// std::invalid_argument naming the texture when its size or byte count is
// wrong, VulkanError when a Vulkan call fails.
std::vector<TextureImage> uploadTextures(const Device& device, std::span<const TextureSource> sources,
                                         WorkerPool* pool = nullptr, VkDeviceSize stagingBudget = kTextureStagingBudget);

// Sampler state, in Vulkan terms. Level of detail is clamped to
// [0, VK_LOD_CLAMP_NONE] for a mipmapped sampler; for one without mipmaps to
// [0, 0.25] with NEAREST mip mode, which selects the minification filter yet
// reads level 0 only (the specification's emulation of GL_NEAREST/GL_LINEAR
// minification).
struct SamplerDesc {
  VkFilter magFilter = VK_FILTER_LINEAR;
  VkFilter minFilter = VK_FILTER_LINEAR;
  std::optional<VkSamplerMipmapMode> mipmapMode;  // nullopt: no mipmapping
  VkSamplerAddressMode addressU = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  VkSamplerAddressMode addressV = VK_SAMPLER_ADDRESS_MODE_REPEAT;
  bool operator==(const SamplerDesc&) const = default;
};

// No anisotropy, no compare; border colour unused (no CLAMP_TO_BORDER here).
Sampler createSampler(const Device& device, const SamplerDesc& desc);

// Points `binding` of `set` (a COMBINED_IMAGE_SAMPLER binding) at all levels of
// `texture` read through `sampler`, in SHADER_READ_ONLY_OPTIMAL.
void writeTextureDescriptor(const Device& device, VkDescriptorSet set, uint32_t binding, const TextureImage& texture,
                            VkSampler sampler);

}  // namespace skinview::gpu
