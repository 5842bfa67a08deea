#include "engine/gpu/memory.hpp"

#include "engine/gpu/check.hpp"
#include "engine/gpu/loader.hpp"

namespace skinview::gpu {
namespace {

DeviceMemory allocate(const Device& device, const VkMemoryRequirements& requirements, MemoryUse use) {
  const VkMemoryPropertyFlags required = use == MemoryUse::HostVisible
                                             ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                             : VkMemoryPropertyFlags{0};
  std::optional<uint32_t> type = findMemoryType(device.memoryProperties(), requirements.memoryTypeBits, required,
                                                VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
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
  if (use == MemoryUse::HostVisible) {
    VK_CHECK(vkMapMemory(device, result.memory, 0, VK_WHOLE_SIZE, 0, &result.mapped));
  }
  return result;
}

ImageResource createImage(const Device& device, const ImageDesc& desc) {
  ImageResource result;
  result.format = desc.format;
  result.extent = desc.extent;
  VkImageCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO;
  info.imageType = VK_IMAGE_TYPE_2D;
  info.format = desc.format;
  info.extent = {desc.extent.width, desc.extent.height, 1};
  info.mipLevels = 1;
  info.arrayLayers = 1;
  info.samples = desc.samples;
  info.tiling = VK_IMAGE_TILING_OPTIMAL;
  info.usage = desc.usage;
  info.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  info.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImage image = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImage(device, &info, nullptr, &image));
  result.image = Image(device, image);

  VkMemoryRequirements requirements{};
  vkGetImageMemoryRequirements(device, image, &requirements);
  result.memory = allocate(device, requirements, MemoryUse::DeviceLocal);
  VK_CHECK(vkBindImageMemory(device, image, result.memory, 0));

  VkImageViewCreateInfo viewInfo{};
  viewInfo.sType = VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO;
  viewInfo.image = image;
  viewInfo.viewType = VK_IMAGE_VIEW_TYPE_2D;
  viewInfo.format = desc.format;
  viewInfo.subresourceRange = {desc.aspect, 0, 1, 0, 1};
  VkImageView view = VK_NULL_HANDLE;
  VK_CHECK(vkCreateImageView(device, &viewInfo, nullptr, &view));
  result.view = ImageView(device, view);
  return result;
}

}  // namespace skinview::gpu
