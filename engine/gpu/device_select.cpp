#include "engine/gpu/device_select.hpp"

#include <algorithm>
#include <cctype>

#include "engine/gpu/check.hpp"
#include "engine/gpu/loader.hpp"
#include "engine/gpu/instance.hpp"

namespace skinview::gpu {
namespace {

std::string lowercase(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool usable(const PhysicalDeviceInfo& d) { return d.hasGraphicsQueue && d.apiVersion >= kRequiredApiVersion; }

int preferenceRank(const PhysicalDeviceInfo& d) {
  if (d.driverId == VK_DRIVER_ID_MESA_LLVMPIPE) return 0;
  switch (d.type) {
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return 1;
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return 2;
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return 3;
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return 4;  // never skipped: lavapipe is a CPU device
    default: return 5;
  }
}

std::string listDevices(std::span<const PhysicalDeviceInfo> devices) {
  std::string list;
  for (const auto& d : devices) {
    list += "\n  " + std::to_string(d.index) + ": " + d.name + " (" + deviceTypeName(d.type) + ", " + d.driverName + ")";
  }
  return list;
}

}  // namespace

const char* deviceTypeName(VkPhysicalDeviceType type) {
  switch (type) {
    case VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU: return "integrated GPU";
    case VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU: return "discrete GPU";
    case VK_PHYSICAL_DEVICE_TYPE_VIRTUAL_GPU: return "virtual GPU";
    case VK_PHYSICAL_DEVICE_TYPE_CPU: return "CPU";
    default: return "other";
  }
}

std::string apiVersionString(uint32_t v) {
  return std::to_string(VK_API_VERSION_MAJOR(v)) + "." + std::to_string(VK_API_VERSION_MINOR(v)) + "." +
         std::to_string(VK_API_VERSION_PATCH(v));
}

std::string driverDescription(const PhysicalDeviceInfo& d) {
  if (!d.driverInfo.empty()) return d.driverInfo;
  return "driver version " + std::to_string(d.driverVersion);
}

std::vector<PhysicalDeviceInfo> describePhysicalDevices(VkInstance instance) {
  uint32_t count = 0;
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, nullptr), VK_INCOMPLETE);
  std::vector<VkPhysicalDevice> handles(count);
  VK_CHECK(vkEnumeratePhysicalDevices(instance, &count, handles.data()), VK_INCOMPLETE);
  handles.resize(count);

  std::vector<PhysicalDeviceInfo> devices;
  for (uint32_t i = 0; i < handles.size(); ++i) {
    PhysicalDeviceInfo info;
    info.index = i;
    info.handle = handles[i];

    VkPhysicalDeviceDriverProperties driver{};
    driver.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_DRIVER_PROPERTIES;
    VkPhysicalDeviceProperties2 props{};
    props.sType = VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_PROPERTIES_2;
    VkPhysicalDeviceProperties basic{};
    vkGetPhysicalDeviceProperties(handles[i], &basic);
    // VkPhysicalDeviceDriverProperties is core in 1.2; older devices leave it zeroed.
    if (basic.apiVersion >= VK_API_VERSION_1_2) {
      props.pNext = &driver;
      vkGetPhysicalDeviceProperties2(handles[i], &props);
      basic = props.properties;
    }
    info.name = basic.deviceName;
    info.type = basic.deviceType;
    info.apiVersion = basic.apiVersion;
    info.driverVersion = basic.driverVersion;
    info.driverId = driver.driverID;
    info.driverName = driver.driverName;
    info.driverInfo = driver.driverInfo;

    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(handles[i], &families, nullptr);
    std::vector<VkQueueFamilyProperties> familyProps(families);
    vkGetPhysicalDeviceQueueFamilyProperties(handles[i], &families, familyProps.data());
    info.hasGraphicsQueue = std::any_of(familyProps.begin(), familyProps.end(), [](const VkQueueFamilyProperties& f) {
      return (f.queueFlags & VK_QUEUE_GRAPHICS_BIT) != 0;
    });
    devices.push_back(std::move(info));
  }
  return devices;
}

Result<uint32_t> chooseDevice(std::span<const PhysicalDeviceInfo> devices, const std::optional<std::string>& request) {
  if (devices.empty()) {
    return makeError("no Vulkan device found: install mesa-vulkan-drivers (lavapipe, a software Vulkan device)",
                     ErrorKind::NoDevice);
  }
  if (request && !request->empty()) {
    const std::string& r = *request;
    const PhysicalDeviceInfo* picked = nullptr;
    if (std::all_of(r.begin(), r.end(), [](unsigned char c) { return std::isdigit(c) != 0; })) {
      unsigned long index = r.size() > 9 ? devices.size() : std::stoul(r);
      if (index < devices.size()) picked = &devices[index];
      if (!picked) {
        return makeError("no Vulkan device has the index " + r + "; devices are:" + listDevices(devices),
                         ErrorKind::InvalidArgument);
      }
    } else {
      const std::string needle = lowercase(r);
      for (const auto& d : devices) {
        if (lowercase(d.name).find(needle) != std::string::npos) {
          picked = &d;
          break;
        }
      }
      if (!picked) {
        return makeError("no Vulkan device name contains '" + r + "'; devices are:" + listDevices(devices),
                         ErrorKind::InvalidArgument);
      }
    }
    if (!picked->hasGraphicsQueue) {
      return makeError("the requested device " + picked->name + " has no graphics queue", ErrorKind::InvalidArgument);
    }
    if (picked->apiVersion < kRequiredApiVersion) {
      return makeError("the requested device " + picked->name + " offers Vulkan " +
                           apiVersionString(picked->apiVersion) + "; skinview needs 1.2 or later",
                       ErrorKind::InvalidArgument);
    }
    return picked->index;
  }

  const PhysicalDeviceInfo* best = nullptr;
  for (const auto& d : devices) {
    if (!usable(d)) continue;
    if (!best || preferenceRank(d) < preferenceRank(*best)) best = &d;
  }
  if (!best) {
    return makeError("no usable Vulkan device (graphics queue and Vulkan 1.2 needed); devices are:" +
                     listDevices(devices) + "\ninstall mesa-vulkan-drivers for lavapipe",
                     ErrorKind::NoDevice);
  }
  return best->index;
}

std::vector<std::string> missingFeatures(const VkPhysicalDeviceFeatures& available,
                                         const FeatureRequirements& required) {
  std::vector<std::string> missing;
  auto need = [&](bool wanted, VkBool32 have, const char* name) {
    if (wanted && have != VK_TRUE) missing.emplace_back(name);
  };
  need(required.fillModeNonSolid, available.fillModeNonSolid, "fillModeNonSolid");
  need(required.vertexPipelineStoresAndAtomics, available.vertexPipelineStoresAndAtomics,
       "vertexPipelineStoresAndAtomics");
  need(required.independentBlend, available.independentBlend, "independentBlend");
  need(required.samplerAnisotropy, available.samplerAnisotropy, "samplerAnisotropy");
  return missing;
}

}  // namespace skinview::gpu
