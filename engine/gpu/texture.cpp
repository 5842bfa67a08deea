#include "engine/gpu/texture.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include "engine/gpu/check.hpp"
#include "engine/gpu/commands.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/memory.hpp"
#include "engine/image/mip_chain.hpp"

namespace skinview::gpu {
namespace {

std::string describe(const TextureSource& source) { return "texture '" + std::string(source.name) + "'"; }

void validate(const TextureSource& source, const VkPhysicalDeviceLimits& limits) {
  const VkExtent2D e = source.extent;
  if (e.width < 1 || e.height < 1 || e.width > limits.maxImageDimension2D || e.height > limits.maxImageDimension2D) {
    throw std::invalid_argument(describe(source) + ": size " + std::to_string(e.width) + "x" +
                                std::to_string(e.height) + " is outside 1x1.." +
                                std::to_string(limits.maxImageDimension2D) + "x" +
                                std::to_string(limits.maxImageDimension2D));
  }
  const size_t expected = size_t{e.width} * e.height * 4;
  if (source.rgba.size() != expected) {
    throw std::invalid_argument(describe(source) + ": " + std::to_string(source.rgba.size()) + " bytes of RGBA for " +
                                std::to_string(e.width) + "x" + std::to_string(e.height) + " texels (expected " +
                                std::to_string(expected) + ")");
  }
}

// A 2D, optimally tiled kTextureFormat image with `levels` mip levels in its
// own device-local memory, and a view of all levels.
TextureImage createTextureImage(const Device& device, VkExtent2D extent, uint32_t levels) {
  TextureImage t;
  t.extent = extent;
  t.mipLevels = levels;
  VkImageCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = kTextureFormat;
  info.extent = {extent.width, extent.height, 1};
  info.mipLevels = levels;
  info.arrayLayers = 1;
  info.samples = VK_SAMPLE_COUNT_1_BIT;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  // Transfer source too: what was uploaded can be read back (the tests
  // compare uploads level by level).
  info.usage = VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_SAMPLED_BIT;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImage(device, &info, nullptr, &image));
  t.image = Image(device, image);

  VkMemoryRequirements requirements{};
  vkGetImageMemoryRequirements(device, image, &requirements);
  const std::optional<uint32_t> type = findMemoryType(device.memoryProperties(), requirements.memoryTypeBits,
                                                      VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (!type) {
    throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "no device-local Vulkan memory type fits a texture (type bits " +
                                                         std::to_string(requirements.memoryTypeBits) + ")");
  }
  VkMemoryAllocateInfo alloc{};
  alloc.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  alloc.allocationSize = requirements.size;
  alloc.memoryTypeIndex = *type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateMemory(device, &alloc, nullptr, &memory));
  t.memory = DeviceMemory(device, memory);
  VK_CHECK(vkBindImageMemory(device, image, memory, 0));

  VkImageViewCreateInfo viewInfo{};
  viewInfo.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
  viewInfo.image = image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = kTextureFormat;
  viewInfo.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, levels, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(device, &viewInfo, nullptr, &view));
  t.view = ImageView(device, view);
  return t;
}

// Records the copies of every level of `t` from `levels` (offsets from
// `offset` in `staging`) and the transitions that leave them in
// SHADER_READ_ONLY_OPTIMAL for the fragment stage.
void recordUpload(VkCommandBuffer cmd, VkBuffer staging, VkDeviceSize offset, const TextureImage& t,
                  std::span<const image::MipLevel> levels) {
  recordImageTransition(cmd, t.image,
                        {VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT,
                         0, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT, 0, t.mipLevels});
  std::vector<VkBufferImageCopy> copies(t.mipLevels);
  for (uint32_t level = 0; level < t.mipLevels; ++level) {
    VkBufferImageCopy& copy = copies[level];
    copy = VkBufferImageCopy{};
    copy.bufferOffset = offset + levels[level].offset;
    copy.bufferRowLength = 0;  // tightly packed rows
    copy.bufferImageHeight = 0;
    copy.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, level, 0, 1};
    copy.imageExtent = {levels[level].width, levels[level].height, 1};
  }
  vkCmdCopyBufferToImage(cmd, staging, t.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                         static_cast<uint32_t>(copies.size()), copies.data());
  recordImageTransition(cmd, t.image,
                        {VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                         VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_WRITE_BIT,
                         VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_ACCESS_SHADER_READ_BIT, 0, t.mipLevels});
}

}  // namespace

uint32_t fullMipLevelCount(VkExtent2D extent) {
  return static_cast<uint32_t>(image::mipLevels(extent.width, extent.height).size());
}

std::optional<std::string> mipChainUnsupportedReason(VkFormatFeatureFlags features) {
  if ((features & VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT) != 0) return std::nullopt;
  return std::string("no mipmaps: the device cannot filter VK_FORMAT_R8G8B8A8_SRGB linearly (optimal tiling lacks "
                     "SAMPLED_IMAGE_FILTER_LINEAR)");
}

std::vector<TextureImage> uploadTextures(const Device& device, std::span<const TextureSource> sources,
                                         WorkerPool* pool, VkDeviceSize stagingBudget) {
  std::vector<TextureImage> result;
  if (sources.empty()) return result;
  for (const TextureSource& source : sources) validate(source, device.limits());

  VkFormatProperties properties{};
  vkGetPhysicalDeviceFormatProperties(device.physical(), kTextureFormat, &properties);
  const std::optional<std::string> noMips = mipChainUnsupportedReason(properties.optimalTilingFeatures);

  // The levels of every source, made on the CPU (image/mip_chain.hpp says
  // why); every size is a multiple of 4 bytes, so each offset in a staging
  // buffer satisfies vkCmdCopyBufferToImage's alignment.
  std::vector<std::vector<image::MipLevel>> levels;
  for (const TextureSource& source : sources) {
    levels.push_back(image::mipLevels(source.extent.width, source.extent.height, source.mipmapped && !noMips));
  }
  const auto bytesOf = [&](size_t i) { return VkDeviceSize{image::mipChainBytes(levels[i])}; };

  CommandPool commandPool =
      createCommandPool(device, VK_COMMAND_POOL_CREATE_TRANSIENT_BIT | VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT);
  const VkCommandBuffer cmd = allocateCommandBuffer(device, commandPool);  // freed with the pool
  const Fence fence = createFence(device);
  result.reserve(sources.size());
  for (size_t first = 0; first < sources.size();) {
    // A batch: the sources from `first` while their levels fit the budget,
    // and at least one. Its staging buffer goes once its upload has finished.
    size_t end = first + 1;
    VkDeviceSize batchBytes = bytesOf(first);
    while (end < sources.size() && batchBytes + bytesOf(end) <= stagingBudget) batchBytes += bytesOf(end++);
    const BufferResource staging =
        createBuffer(device, batchBytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::HostVisible);
    std::vector<VkDeviceSize> offsets(end - first, 0);
    for (size_t k = 1; k < offsets.size(); ++k) offsets[k] = offsets[k - 1] + bytesOf(first + k - 1);
    // Levels 1.. are made in ordinary memory (staging memory may be slow to
    // read back), allocated here so that the parts below only compute.
    std::vector<std::vector<uint8_t>> chains(end - first);
    for (size_t k = 0; k < chains.size(); ++k) {
      chains[k].resize(static_cast<size_t>(bytesOf(first + k)) - sources[first + k].rgba.size());
    }
    // One texture per part, on the pool's threads when given. Host-coherent
    // staging memory: no flush needed before the submission.
    const auto fill = [&](size_t k) {
      const TextureSource& source = sources[first + k];
      auto* to = static_cast<uint8_t*>(staging.mapped) + offsets[k];
      std::memcpy(to, source.rgba.data(), source.rgba.size());
      if (!chains[k].empty()) {
        image::buildSrgbMipChain(source.rgba, chains[k], levels[first + k]);
        std::memcpy(to + source.rgba.size(), chains[k].data(), chains[k].size());
      }
    };
    runParts(pool, end - first, fill);
    beginOneTimeCommands(cmd);
    for (size_t i = first; i < end; ++i) {
      TextureImage t = createTextureImage(device, sources[i].extent, static_cast<uint32_t>(levels[i].size()));
      if (sources[i].mipmapped && noMips) t.mipFallbackReason = describe(sources[i]) + ": " + *noMips;
      recordUpload(cmd, staging.buffer, offsets[i - first], t, levels[i]);
      result.push_back(std::move(t));
    }
    VK_CHECK(vkEndCommandBuffer(cmd));
    submitAndWait(device, cmd, fence);
    first = end;
  }
  return result;
}

Sampler createSampler(const Device& device, const SamplerDesc& desc) {
  VkSamplerCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO;
  info.magFilter = desc.magFilter;
  info.minFilter = desc.minFilter;
  info.mipmapMode = desc.mipmapMode.value_or(VK_SAMPLER_MIPMAP_MODE_NEAREST);
  info.addressModeU = desc.addressU;
  info.addressModeV = desc.addressV;
  info.addressModeW = VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE;  // 2D images: unused
  info.mipLodBias = 0.0f;
  info.anisotropyEnable = VK_FALSE;
  info.compareEnable = VK_FALSE;
  info.minLod = 0.0f;
  info.maxLod = desc.mipmapMode ? VK_LOD_CLAMP_NONE : 0.25f;
  info.borderColor = VK_BORDER_COLOR_FLOAT_TRANSPARENT_BLACK;
  info.unnormalizedCoordinates = VK_FALSE;
  VkSampler sampler = VK_NULL_HANDLE;
  VK_CHECK(vkCreateSampler(device, &info, nullptr, &sampler));
  return Sampler(device, sampler);
}

void writeTextureDescriptor(const Device& device, VkDescriptorSet set, uint32_t binding, const TextureImage& texture,
                            VkSampler sampler) {
  VkDescriptorImageInfo imageInfo{sampler, texture.view, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
  VkWriteDescriptorSet write{};
  write.sType = VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET;
  write.dstSet = set;
  write.dstBinding = binding;
  write.descriptorCount = 1;
  write.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
  write.pImageInfo = &imageInfo;
  vkUpdateDescriptorSets(device, 1, &write, 0, nullptr);
}

}  // namespace skinview::gpu
