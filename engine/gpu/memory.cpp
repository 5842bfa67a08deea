#include "engine/gpu/memory.hpp"

#include "engine/gpu/check.hpp"
#include "engine/gpu/loader.hpp"

namespace skinview::gpu {
namespace {

// The memory type `use` takes among `typeBits`, or none.
std::optional<uint32_t> memoryTypeFor(const Device& device, uint32_t typeBits, MemoryUse use) {
  const VkMemoryPropertyFlags required = use == MemoryUse::DeviceLocal
                                             ? VkMemoryPropertyFlags{0}
                                             : VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  const VkMemoryPropertyFlags preferred =
      use == MemoryUse::HostRead ? VK_MEMORY_PROPERTY_HOST_CACHED_BIT : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  return findMemoryType(device.memoryProperties(), typeBits, required, preferred);
}

DeviceMemory allocate(const Device& device, const VkMemoryRequirements& requirements, MemoryUse use) {
  std::optional<uint32_t> type = memoryTypeFor(device, requirements.memoryTypeBits, use);
  if (!type) {
    throw VulkanError(VK_ERROR_OUT_OF_DEVICE_MEMORY, "no Vulkan memory type fits the resource (type bits " +
                                                         std::to_string(requirements.memoryTypeBits) + ")");
  }
  VkMemoryAllocateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO;
  info.allocationSize = requirements.size;
  info.memoryTypeIndex = *type;
  VkDeviceMemory memory = VK_NULL_HANDLE;
  VK_CHECK(vkAllocateMemory(device, &info, nullptr, &memory));
  return DeviceMemory(device, memory);
}

}  // namespace

std::optional<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                                       VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred) {
  std::optional<uint32_t> fallback;
  for (uint32_t i = 0; i < memory.memoryTypeCount; ++i) {
    if ((typeBits & (1u << i)) == 0) continue;
    const VkMemoryPropertyFlags flags = memory.memoryTypes[i].propertyFlags;
    if ((flags & required) != required) continue;
    if ((flags & preferred) == preferred) return i;
    if (!fallback) fallback = i;
  }
  return fallback;
}

BufferResource createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use) {
  BufferResource result;
  result.size = size;
  VkBufferCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO;
  info.size = size;
  info.usage = usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  VkBuffer buffer = VK_NULL_HANDLE;
  VK_CHECK(vkCreateBuffer(device, &info, nullptr, &buffer));
  result.buffer = Buffer(device, buffer);

  VkMemoryRequirements requirements{};
  vkGetBufferMemoryRequirements(device, buffer, &requirements);
  result.memory = allocate(device, requirements, use);
  VK_CHECK(vkBindBufferMemory(device, buffer, result.memory, 0));
  if (use != MemoryUse::DeviceLocal) {
    VK_CHECK(vkMapMemory(device, result.memory, 0, VK_WHOLE_SIZE, 0, &result.mapped));
  }
  return result;
}

namespace {

VkImageCreateInfo imageInfo(const ImageDesc& desc, VkImageTiling tiling) {
  VkImageCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.extent.width, desc.extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = desc.samples;
  info.tiling = tiling;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  return info;
}

// The image of `desc` with no memory yet, and what memory it needs.
ImageResource unboundImage(const Device& device, const ImageDesc& desc, VkImageTiling tiling,
                           VkMemoryRequirements& requirements) {
  ImageResource result;
  result.format = desc.format;
  result.extent = desc.extent;
  const VkImageCreateInfo info = imageInfo(desc, tiling);
  VkImage image = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImage(device, &info, nullptr, &image));
  result.image = Image(device, image);
  vkGetImageMemoryRequirements(device, image, &requirements);
  return result;
}

ImageView createView(const Device& device, VkImage image, const ImageDesc& desc) {
  VkImageViewCreateInfo viewInfo{};
  viewInfo.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
  viewInfo.image = image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = desc.format;
  viewInfo.subresourceRange = {desc.aspect, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(device, &viewInfo, nullptr, &view));
  return ImageView(device, view);
}

}  // namespace

ImageResource createImage(const Device& device, const ImageDesc& desc) {
  VkMemoryRequirements requirements{};
  ImageResource result = unboundImage(device, desc, VK_IMAGE_TILING_OPTIMAL, requirements);
  result.memory = allocate(device, requirements, MemoryUse::DeviceLocal);
  VK_CHECK(vkBindImageMemory(device, result.image, result.memory, 0));
  result.view = createView(device, result.image, desc);
  return result;
}

std::optional<ImageResource> createHostReadImage(const Device& device, const ImageDesc& desc) {
  if (desc.samples != VK_SAMPLE_COUNT_1_BIT) return std::nullopt;
  VkImageFormatProperties limits{};
  if (vkGetPhysicalDeviceImageFormatProperties(device.physical(), desc.format, VK_IMAGE_TYPE_2D,
                                               VK_IMAGE_TILING_LINEAR, desc.usage, 0, &limits) != VK_SUCCESS ||
      limits.maxExtent.width < desc.extent.width || limits.maxExtent.height < desc.extent.height ||
      (limits.sampleCounts & VK_SAMPLE_COUNT_1_BIT) == 0) {
    return std::nullopt;
  }
  VkMemoryRequirements requirements{};
  ImageResource result = unboundImage(device, desc, VK_IMAGE_TILING_LINEAR, requirements);
  if (!memoryTypeFor(device, requirements.memoryTypeBits, MemoryUse::HostRead)) return std::nullopt;
  result.memory = allocate(device, requirements, MemoryUse::HostRead);
  const VkImage image = result.image;
  VK_CHECK(vkBindImageMemory(device, image, result.memory, 0));
  void* mapped = nullptr;
  VK_CHECK(vkMapMemory(device, result.memory, 0, VK_WHOLE_SIZE, 0, &mapped));
  const VkImageSubresource subresource{desc.aspect, 0, 0};
  VkSubresourceLayout layout{};
  vkGetImageSubresourceLayout(device, image, &subresource, &layout);
  result.mapped = static_cast<const uint8_t*>(mapped) + layout.offset;
  result.rowPitch = layout.rowPitch;
  result.view = createView(device, image, desc);
  return result;
}

}  // namespace skinview::gpu
