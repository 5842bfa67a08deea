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

// After a copy into `buffer` (transfer stage): its bytes are visible to host
// reads once the submission's fence has signalled.
void recordHostReadBarrier(VkCommandBuffer cmd, VkBuffer buffer);

// Submits `cmd` to the graphics queue signalling `fence` (reset first) and
// waits up to kSubmitTimeoutNs; a time-out throws VulkanError (VK_TIMEOUT).
void submitAndWait(const Device& device, VkCommandBuffer cmd, VkFence fence);

}  // namespace skinview::gpu
