#pragma once
// Move-only owners for Vulkan handles: every handle the engine creates lives in
// one of these, so destruction order is the reverse of declaration order and
// there is no manual destroy list anywhere.
#include <vulkan/vulkan.h>

#include <utility>

#include "engine/gpu/loader.hpp"

namespace skinview::gpu {

// A handle owned through its parent (a VkDevice or a VkInstance). `Destroy`
// points at the loader's global function pointer (for instance &vkDestroyBuffer),
// read at destruction time, after the loader has filled it.
template <typename Parent, typename T, auto* Destroy>
class OwnedHandle {
 public:
  OwnedHandle() = default;
  OwnedHandle(Parent parent, T handle) : parent_(parent), handle_(handle) {}
  OwnedHandle(const OwnedHandle&) = delete;
  OwnedHandle& operator=(const OwnedHandle&) = delete;
  OwnedHandle(OwnedHandle&& other) noexcept
      : parent_(std::exchange(other.parent_, VK_NULL_HANDLE)), handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  OwnedHandle& operator=(OwnedHandle&& other) noexcept {
    if (this != &other) {
      reset();
      parent_ = std::exchange(other.parent_, VK_NULL_HANDLE);
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  ~OwnedHandle() { reset(); }

  void reset() {
    if (handle_ != VK_NULL_HANDLE) (*Destroy)(parent_, handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }
  T get() const { return handle_; }
  operator T() const { return handle_; }  // NOLINT: pass straight to vkXxx calls
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

 private:
  Parent parent_ = VK_NULL_HANDLE;
  T handle_ = VK_NULL_HANDLE;
};

using Buffer = OwnedHandle<VkDevice, VkBuffer, &vkDestroyBuffer>;
using DeviceMemory = OwnedHandle<VkDevice, VkDeviceMemory, &vkFreeMemory>;
using Image = OwnedHandle<VkDevice, VkImage, &vkDestroyImage>;
using ImageView = OwnedHandle<VkDevice, VkImageView, &vkDestroyImageView>;
using Sampler = OwnedHandle<VkDevice, VkSampler, &vkDestroySampler>;
using RenderPass = OwnedHandle<VkDevice, VkRenderPass, &vkDestroyRenderPass>;
using Framebuffer = OwnedHandle<VkDevice, VkFramebuffer, &vkDestroyFramebuffer>;
using ShaderModule = OwnedHandle<VkDevice, VkShaderModule, &vkDestroyShaderModule>;
using PipelineLayout = OwnedHandle<VkDevice, VkPipelineLayout, &vkDestroyPipelineLayout>;
using PipelineCache = OwnedHandle<VkDevice, VkPipelineCache, &vkDestroyPipelineCache>;
using Pipeline = OwnedHandle<VkDevice, VkPipeline, &vkDestroyPipeline>;
using DescriptorSetLayout = OwnedHandle<VkDevice, VkDescriptorSetLayout, &vkDestroyDescriptorSetLayout>;
using DescriptorPool = OwnedHandle<VkDevice, VkDescriptorPool, &vkDestroyDescriptorPool>;
using CommandPool = OwnedHandle<VkDevice, VkCommandPool, &vkDestroyCommandPool>;
using Fence = OwnedHandle<VkDevice, VkFence, &vkDestroyFence>;
using Semaphore = OwnedHandle<VkDevice, VkSemaphore, &vkDestroySemaphore>;
using Swapchain = OwnedHandle<VkDevice, VkSwapchainKHR, &vkDestroySwapchainKHR>;
using Surface = OwnedHandle<VkInstance, VkSurfaceKHR, &vkDestroySurfaceKHR>;
using DebugMessenger = OwnedHandle<VkInstance, VkDebugUtilsMessengerEXT, &vkDestroyDebugUtilsMessengerEXT>;

// Root handles, destroyed with their own one-argument-plus-allocator calls.
template <typename T, auto* Destroy>
class RootHandle {
 public:
  RootHandle() = default;
  explicit RootHandle(T handle) : handle_(handle) {}
  RootHandle(const RootHandle&) = delete;
  RootHandle& operator=(const RootHandle&) = delete;
  RootHandle(RootHandle&& other) noexcept : handle_(std::exchange(other.handle_, VK_NULL_HANDLE)) {}
  RootHandle& operator=(RootHandle&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, VK_NULL_HANDLE);
    }
    return *this;
  }
  ~RootHandle() { reset(); }
  void reset() {
    if (handle_ != VK_NULL_HANDLE) (*Destroy)(handle_, nullptr);
    handle_ = VK_NULL_HANDLE;
  }
  T get() const { return handle_; }
  operator T() const { return handle_; }  // NOLINT
  explicit operator bool() const { return handle_ != VK_NULL_HANDLE; }

 private:
  T handle_ = VK_NULL_HANDLE;
};

using InstanceHandle = RootHandle<VkInstance, &vkDestroyInstance>;
using DeviceHandle = RootHandle<VkDevice, &vkDestroyDevice>;

}  // namespace skinview::gpu
