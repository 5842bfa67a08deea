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

// Where a resource lives. HostVisible and HostRead memory is mapped for its
// whole life and coherent, so CPU writes need no flush and CPU reads no
// invalidate. HostVisible prefers device-local memory (what the CPU writes and
// the device reads); HostRead, for what the device writes and the CPU reads
// back, prefers host-cached memory (on a discrete GPU, device-local
// host-visible memory is write-combined: slow to read). On lavapipe (one
// memory type, device-local, host-visible and cached) all three are the same
// memory.
enum class MemoryUse { DeviceLocal, HostVisible, HostRead };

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
  // createHostReadImage only: the first pixel in mapped memory (owned by
  // `memory`) and the bytes from one row to the next.
  const uint8_t* mapped = nullptr;
  VkDeviceSize rowPitch = 0;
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

// A 2D, single-mip, single-sample image the host reads in place: linear
// tiling in MemoryUse::HostRead memory, mapped, with its row pitch. Empty when
// the device cannot make one for `desc` (the format's linear tiling lacks the
// usage, the size is above its linear limits, or no host-visible memory type
// fits): the caller then copies an optimal image into a buffer instead.
// Pixels are read only in VK_IMAGE_LAYOUT_GENERAL, after a dependency to the
// host stage (HOST_READ) and the submission's fence.
std::optional<ImageResource> createHostReadImage(const Device& device, const ImageDesc& desc);

}  // namespace skinview::gpu
