#pragma once
// Buffers and images with their own memory. Skinview allocates a handful of
// resources per scene, so each gets a dedicated VkDeviceMemory; no sub-allocator
// is needed at that count (lavapipe's limit is 4096 allocations).
#include <vulkan/vulkan.h>

#include <optional>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"

namespace skinview::gpu {

// The first memory type allowed by `typeBits` that has all of `required`,
// preferring one that also has `preferred`.
std::optional<uint32_t> findMemoryType(const VkPhysicalDeviceMemoryProperties& memory, uint32_t typeBits,
                                       VkMemoryPropertyFlags required, VkMemoryPropertyFlags preferred = 0);

// Where a resource lives. HostVisible memory is mapped for its whole life and
// coherent, so CPU writes need no flush; on lavapipe (one memory type, both
// device-local and host-visible) the two are the same memory.
enum class MemoryUse { DeviceLocal, HostVisible };

struct BufferResource {
  DeviceMemory memory;  // declared first: destroyed after the buffer
  Buffer buffer;
  VkDeviceSize size = 0;
  void* mapped = nullptr;  // non-null for MemoryUse::HostVisible; owned by `memory`
};

// Throws VulkanError when the allocation fails.
BufferResource createBuffer(const Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use);

struct ImageResource {
  DeviceMemory memory;
  Image image;
  ImageView view;
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkExtent2D extent{};
};

struct ImageDesc {
  VkExtent2D extent{};
  VkFormat format = VK_FORMAT_UNDEFINED;
  VkImageUsageFlags usage = 0;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
  VkSampleCountFlagBits samples = VK_SAMPLE_COUNT_1_BIT;
};

// A 2D, single-mip, optimally tiled image in device-local memory, with a view.
ImageResource createImage(const Device& device, const ImageDesc& desc);

}  // namespace skinview::gpu
