#include "engine/gpu/device.hpp"

#include <algorithm>
#include <cstring>

#include "engine/gpu/check.hpp"
#include "engine/gpu/loader.hpp"

namespace skinview::gpu {

Result<Device> createDevice(const Instance& instance, const DeviceOptions& options) {
  std::vector<PhysicalDeviceInfo> devices = describePhysicalDevices(instance.get());
  Result<uint32_t> chosen = chooseDevice(devices, options.request);
  if (!chosen) return chosen.failure();

  Device device;
  device.info_ = devices[*chosen];
  VkPhysicalDevice physical = device.info_.handle;
  vkGetPhysicalDeviceProperties(physical, &device.properties_);
  vkGetPhysicalDeviceMemoryProperties(physical, &device.memory_);

  VkPhysicalDeviceFeatures available{};
  vkGetPhysicalDeviceFeatures(physical, &available);
  std::vector<std::string> missing = missingFeatures(available, options.features);
  if (!missing.empty()) {
    std::string names;
    for (const auto& m : missing) names += (names.empty() ? "" : ", ") + m;
    return makeError("the Vulkan device " + device.info_.name + " lacks required feature(s): " + names);
  }

  uint32_t extensionCount = 0;
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical, nullptr, &extensionCount, nullptr), VK_INCOMPLETE);
  std::vector<VkExtensionProperties> extensions(extensionCount);
  VK_CHECK(vkEnumerateDeviceExtensionProperties(physical, nullptr, &extensionCount, extensions.data()), VK_INCOMPLETE);
  std::vector<const char*> enabledExtensions;
  for (const std::string& wanted : options.extensions) {
    bool found = std::any_of(extensions.begin(), extensions.begin() + extensionCount, [&](const VkExtensionProperties& e) {
      return wanted == e.extensionName;
    });
    if (!found) return makeError("the Vulkan device " + device.info_.name + " lacks the extension " + wanted);
    enabledExtensions.push_back(wanted.c_str());
  }

  uint32_t familyCount = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &familyCount, nullptr);
  std::vector<VkQueueFamilyProperties> families(familyCount);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &familyCount, families.data());
  for (uint32_t i = 0; i < familyCount; ++i) {
    if (families[i].queueFlags & VK_QUEUE_GRAPHICS_BIT) {
      device.queueFamily_ = i;
      break;
    }
  }

  // Enable exactly what was required, so validation reports any use beyond it.
  VkPhysicalDeviceFeatures enabled{};
  enabled.fillModeNonSolid = options.features.fillModeNonSolid ? VK_TRUE : VK_FALSE;
  enabled.vertexPipelineStoresAndAtomics = options.features.vertexPipelineStoresAndAtomics ? VK_TRUE : VK_FALSE;
  enabled.independentBlend = options.features.independentBlend ? VK_TRUE : VK_FALSE;
  enabled.samplerAnisotropy = options.features.samplerAnisotropy ? VK_TRUE : VK_FALSE;

  const float priority = 1.0f;
  VkDeviceQueueCreateInfo queueInfo{};
  queueInfo.sType = VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO;
  queueInfo.queueFamilyIndex = device.queueFamily_;
  queueInfo.queueCount = 1;
  queueInfo.pQueuePriorities = &priority;

  VkDeviceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO;
  info.queueCreateInfoCount = 1;
  info.pQueueCreateInfos = &queueInfo;
  info.enabledExtensionCount = static_cast<uint32_t>(enabledExtensions.size());
  info.ppEnabledExtensionNames = enabledExtensions.data();
  info.pEnabledFeatures = &enabled;

  VkDevice handle = VK_NULL_HANDLE;
  VK_CHECK(vkCreateDevice(physical, &info, nullptr, &handle));
  device.enabled_ = options.features;
  device.device_ = DeviceHandle(handle);
  loadDeviceFunctions(handle);
  vkGetDeviceQueue(handle, device.queueFamily_, 0, &device.queue_);
  device.pipelineCache_ = createPipelineCache(handle);
  return device;
}

std::filesystem::path pipelineCacheFilePath(const Device& device, const std::filesystem::path& cacheFolder) {
  return cacheFolder / pipelineCacheFileName(device.pipelineCacheIdentity());
}

Result<void> loadPipelineCacheFile(Device& device, const std::filesystem::path& path) {
  Result<std::vector<std::byte>> data = readPipelineCacheFile(path, device.pipelineCacheIdentity());
  if (!data) return data.failure();
  if (data->empty()) return {};
  PipelineCache loaded = createPipelineCache(device, *data);
  const VkPipelineCache source = loaded.get();
  VK_CHECK(vkMergePipelineCaches(device, device.pipelineCache(), 1, &source));
  return {};
}

Result<void> savePipelineCacheFile(const Device& device, const std::filesystem::path& path) {
  return writePipelineCacheFile(path, pipelineCacheData(device, device.pipelineCache()),
                                device.pipelineCacheIdentity());
}

Result<GpuContext> createGpuContext(const GpuContextOptions& options) {
  Result<Instance> instance = createInstance(options.instance);
  if (!instance) return instance.failure();
  Result<Device> device = createDevice(*instance, options.device);
  if (!device) return device.failure();
  return GpuContext{std::move(instance).value(), std::move(device).value()};
}

}  // namespace skinview::gpu
