#pragma once
// The Vulkan entry points, loaded at run time from the system loader
// (libvulkan.so.1) instead of linked, so that a machine without the loader gets
// a readable message instead of a dynamic-linker failure. Built with
// VK_NO_PROTOTYPES: every vkXxx name used in the engine is one of the global
// function pointers declared below (the volk pattern, written out by hand).
#include <vulkan/vulkan.h>

#include "engine/util/result.hpp"

// Entry points obtained with vkGetInstanceProcAddr(NULL, ...).
#define SKINVIEW_VK_GLOBAL_FUNCTIONS(X)  \
  X(vkCreateInstance)                    \
  X(vkEnumerateInstanceExtensionProperties) \
  X(vkEnumerateInstanceLayerProperties)  \
  X(vkEnumerateInstanceVersion)

// Entry points obtained with vkGetInstanceProcAddr(instance, ...). Extension
// functions are null when their extension is not enabled.
#define SKINVIEW_VK_INSTANCE_FUNCTIONS(X)            \
  X(vkDestroyInstance)                               \
  X(vkEnumeratePhysicalDevices)                      \
  X(vkGetPhysicalDeviceProperties)                   \
  X(vkGetPhysicalDeviceProperties2)                  \
  X(vkGetPhysicalDeviceFeatures)                     \
  X(vkGetPhysicalDeviceFeatures2)                    \
  X(vkGetPhysicalDeviceQueueFamilyProperties)        \
  X(vkGetPhysicalDeviceMemoryProperties)             \
  X(vkGetPhysicalDeviceFormatProperties)             \
  X(vkGetPhysicalDeviceImageFormatProperties)        \
  X(vkEnumerateDeviceExtensionProperties)            \
  X(vkCreateDevice)                                  \
  X(vkGetDeviceProcAddr)                             \
  X(vkCreateDebugUtilsMessengerEXT)                  \
  X(vkDestroyDebugUtilsMessengerEXT)                 \
  X(vkDestroySurfaceKHR)                             \
  X(vkGetPhysicalDeviceSurfaceSupportKHR)            \
  X(vkGetPhysicalDeviceSurfaceCapabilitiesKHR)       \
  X(vkGetPhysicalDeviceSurfaceFormatsKHR)            \
  X(vkGetPhysicalDeviceSurfacePresentModesKHR)

// Entry points obtained with vkGetDeviceProcAddr(device, ...).
#define SKINVIEW_VK_DEVICE_FUNCTIONS(X) \
  X(vkDestroyDevice)                    \
  X(vkGetDeviceQueue)                   \
  X(vkDeviceWaitIdle)                   \
  X(vkQueueSubmit)                      \
  X(vkQueueWaitIdle)                    \
  X(vkCreateCommandPool)                \
  X(vkDestroyCommandPool)               \
  X(vkResetCommandPool)                 \
  X(vkAllocateCommandBuffers)           \
  X(vkFreeCommandBuffers)               \
  X(vkBeginCommandBuffer)               \
  X(vkEndCommandBuffer)                 \
  X(vkCmdBeginRenderPass)               \
  X(vkCmdEndRenderPass)                 \
  X(vkCmdBindPipeline)                  \
  X(vkCmdBindVertexBuffers)             \
  X(vkCmdBindIndexBuffer)               \
  X(vkCmdBindDescriptorSets)            \
  X(vkCmdPushConstants)                 \
  X(vkCmdSetViewport)                   \
  X(vkCmdSetScissor)                    \
  X(vkCmdDraw)                          \
  X(vkCmdDrawIndexed)                   \
  X(vkCmdPipelineBarrier)               \
  X(vkCmdCopyBuffer)                    \
  X(vkCmdCopyImageToBuffer)             \
  X(vkCmdCopyBufferToImage)             \
  X(vkCmdBlitImage)                     \
  X(vkCreateSampler)                    \
  X(vkDestroySampler)                   \
  X(vkCreateBuffer)                     \
  X(vkDestroyBuffer)                    \
  X(vkGetBufferMemoryRequirements)      \
  X(vkBindBufferMemory)                 \
  X(vkCreateImage)                      \
  X(vkDestroyImage)                     \
  X(vkGetImageMemoryRequirements)       \
  X(vkGetImageSubresourceLayout)        \
  X(vkBindImageMemory)                  \
  X(vkCreateImageView)                  \
  X(vkDestroyImageView)                 \
  X(vkAllocateMemory)                   \
  X(vkFreeMemory)                       \
  X(vkMapMemory)                        \
  X(vkUnmapMemory)                      \
  X(vkFlushMappedMemoryRanges)          \
  X(vkInvalidateMappedMemoryRanges)     \
  X(vkCreateRenderPass)                 \
  X(vkDestroyRenderPass)                \
  X(vkCreateFramebuffer)                \
  X(vkDestroyFramebuffer)               \
  X(vkCreateShaderModule)               \
  X(vkDestroyShaderModule)              \
  X(vkCreatePipelineLayout)             \
  X(vkDestroyPipelineLayout)            \
  X(vkCreatePipelineCache)              \
  X(vkDestroyPipelineCache)             \
  X(vkGetPipelineCacheData)             \
  X(vkMergePipelineCaches)              \
  X(vkCreateGraphicsPipelines)          \
  X(vkDestroyPipeline)                  \
  X(vkCreateDescriptorSetLayout)        \
  X(vkDestroyDescriptorSetLayout)       \
  X(vkCreateDescriptorPool)             \
  X(vkDestroyDescriptorPool)            \
  X(vkAllocateDescriptorSets)           \
  X(vkUpdateDescriptorSets)             \
  X(vkCreateFence)                      \
  X(vkDestroyFence)                     \
  X(vkWaitForFences)                    \
  X(vkResetFences)                      \
  X(vkCreateSemaphore)                  \
  X(vkDestroySemaphore)                 \
  X(vkCreateSwapchainKHR)               \
  X(vkDestroySwapchainKHR)              \
  X(vkGetSwapchainImagesKHR)            \
  X(vkAcquireNextImageKHR)              \
  X(vkQueuePresentKHR)

#define SKINVIEW_VK_DECLARE(name) extern PFN_##name name;
SKINVIEW_VK_DECLARE(vkGetInstanceProcAddr)
SKINVIEW_VK_GLOBAL_FUNCTIONS(SKINVIEW_VK_DECLARE)
SKINVIEW_VK_INSTANCE_FUNCTIONS(SKINVIEW_VK_DECLARE)
SKINVIEW_VK_DEVICE_FUNCTIONS(SKINVIEW_VK_DECLARE)
#undef SKINVIEW_VK_DECLARE

namespace skinview::gpu {

// Opens the loader and fills the global entry points. The library is
// libvulkan.so.1, or the file named by $SKINVIEW_VULKAN_LOADER (used by tests
// to simulate a machine without one). Idempotent; the library stays open for
// the life of the process.
Result<void> loadVulkanLoader();

// Fills the instance-level entry points for `instance` (one instance at a time).
void loadInstanceFunctions(VkInstance instance);

// Fills the device-level entry points for `device` (one device at a time).
void loadDeviceFunctions(VkDevice device);

}  // namespace skinview::gpu
