#pragma once
// The logical device with one graphics queue, and GpuContext: instance plus
// device, the usual starting point of a command.
#include <vulkan/vulkan.h>

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/device_select.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/instance.hpp"
#include "engine/gpu/pipeline_cache.hpp"
#include "engine/util/result.hpp"

namespace skinview::gpu {

struct DeviceOptions {
  std::optional<std::string> request;   // --device NAME|INDEX; empty: prefer lavapipe
  FeatureRequirements features;
  std::vector<std::string> extensions;  // e.g. VK_KHR_swapchain for the window
};

class Device {
 public:
  VkDevice get() const { return device_.get(); }
  operator VkDevice() const { return device_.get(); }  // NOLINT
  VkPhysicalDevice physical() const { return info_.handle; }
  const PhysicalDeviceInfo& info() const { return info_; }
  const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
  const VkPhysicalDeviceMemoryProperties& memoryProperties() const { return memory_; }
  VkQueue graphicsQueue() const { return queue_; }
  uint32_t graphicsQueueFamily() const { return queueFamily_; }
  // The features enabled at creation (exactly those required, see createDevice).
  const FeatureRequirements& enabledFeatures() const { return enabled_; }
  // The device's pipeline cache, created empty with the device and shared by
  // every pipeline made from it (Vulkan synchronises access to it internally).
  // loadPipelineCacheFile merges a file into it; savePipelineCacheFile writes it.
  VkPipelineCache pipelineCache() const { return pipelineCache_.get(); }
  // What a pipeline cache file must match to be loaded (see pipeline_cache.hpp).
  PipelineCacheIdentity pipelineCacheIdentity() const { return gpu::pipelineCacheIdentity(properties_); }

 private:
  friend Result<Device> createDevice(const Instance& instance, const DeviceOptions& options);
  PhysicalDeviceInfo info_;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  DeviceHandle device_;
  PipelineCache pipelineCache_;  // after device_: destroyed before it
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  FeatureRequirements enabled_;
};

// Chooses a physical device (see chooseDevice) and creates the logical device.
// Fails with a readable reason: no device, an unknown --device, a missing
// feature or extension (named).
Result<Device> createDevice(const Instance& instance, const DeviceOptions& options);

// The file of this device's pipeline cache in `cacheFolder`
// (cacheFolder / pipelineCacheFileName(device.pipelineCacheIdentity())).
std::filesystem::path pipelineCacheFilePath(const Device& device, const std::filesystem::path& cacheFolder);

// Merges the pipeline cache file at `path` into device.pipelineCache(): the
// validated contents seed a second cache, merged with vkMergePipelineCaches.
// A missing file is success (nothing to load). An unreadable, oversized,
// truncated or foreign file (another device or driver build) is an error saying
// why, and the device cache is left as it was: callers note it and go on.
Result<void> loadPipelineCacheFile(Device& device, const std::filesystem::path& path);

// Writes device.pipelineCache() to `path` atomically (see writePipelineCacheFile),
// creating the folder. Errors name the file.
Result<void> savePipelineCacheFile(const Device& device, const std::filesystem::path& path);

struct GpuContextOptions {
  InstanceOptions instance;
  DeviceOptions device;
};

// Members in creation order: the device is destroyed before the instance.
struct GpuContext {
  Instance instance;
  Device device;
};

Result<GpuContext> createGpuContext(const GpuContextOptions& options);

}  // namespace skinview::gpu
