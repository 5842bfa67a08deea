#pragma once
// Command pools, command buffers, fences and the submit-and-wait of headless
// work: the set-up every one-shot GPU job repeats.
#include <vulkan/vulkan.h>

#include <cstdint>

#include "engine/gpu/device.hpp"
#include "engine/gpu/handles.hpp"

namespace skinview::gpu {

// A frame that has not finished after this long is reported, never waited on forever.
inline constexpr uint64_t kSubmitTimeoutNs = 120ull * 1000 * 1000 * 1000;

// A pool on the device's graphics queue family.
CommandPool createCommandPool(const Device& device, VkCommandPoolCreateFlags flags = 0);

// One primary command buffer; freed with its pool.
VkCommandBuffer allocateCommandBuffer(const Device& device, VkCommandPool pool);

Fence createFence(const Device& device);
Semaphore createSemaphore(const Device& device);

// Begins recording `cmd` for one submission (ONE_TIME_SUBMIT). `cmd` may be
// one recorded before, from a pool made with
// VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT, once its last submission
// has finished: beginning resets it.
void beginOneTimeCommands(VkCommandBuffer cmd);

// A layout transition of colour mip levels [firstLevel, firstLevel +
// levelCount) of `image` (one array layer), with its execution and memory
// dependency.
struct ImageTransition {
  VkImageLayout from = VK_IMAGE_LAYOUT_UNDEFINED;
  VkImageLayout to = VK_IMAGE_LAYOUT_UNDEFINED;
  VkPipelineStageFlags srcStage = VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT;
  VkAccessFlags srcAccess = 0;
  VkPipelineStageFlags dstStage = VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT;
  VkAccessFlags dstAccess = 0;
  uint32_t firstLevel = 0;
  uint32_t levelCount = 1;
};
void recordImageTransition(VkCommandBuffer cmd, VkImage image, const ImageTransition& t);

// After a copy into `buffer` (transfer stage): its bytes are visible to host
// reads once the submission's fence has signalled.
void recordHostReadBarrier(VkCommandBuffer cmd, VkBuffer buffer);

// Submits `cmd` to the graphics queue signalling `fence` (reset first), and
// returns at once.
void submit(const Device& device, VkCommandBuffer cmd, VkFence fence);
// Waits up to kSubmitTimeoutNs for `fence`; a time-out throws VulkanError
// (VK_TIMEOUT).
void waitForFence(const Device& device, VkFence fence);
// submit, then waitForFence.
void submitAndWait(const Device& device, VkCommandBuffer cmd, VkFence fence);

}  // namespace skinview::gpu
