#pragma once
// The logical device with one graphics queue, and GpuContext: instance plus
// device, the usual starting point of a command.
#include <vulkan/vulkan.h>

#include <optional>
#include <string>
#include <vector>

#include "engine/gpu/device_select.hpp"
#include "engine/gpu/handles.hpp"
#include "engine/gpu/instance.hpp"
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

 private:
  friend Result<Device> createDevice(const Instance& instance, const DeviceOptions& options);
  PhysicalDeviceInfo info_;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  DeviceHandle device_;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  FeatureRequirements enabled_;
};

// Chooses a physical device (see chooseDevice) and creates the logical device.
// Fails with a readable reason: no device, an unknown --device, a missing
// feature or extension (named).
Result<Device> createDevice(const Instance& instance, const DeviceOptions& options);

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
