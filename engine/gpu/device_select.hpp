#pragma once
// Describing the physical devices and choosing one. The choice is a pure
// function of the descriptions, so it is unit-tested without a GPU.
#include <vulkan/vulkan.h>

#include <optional>
#include <span>
#include <string>
#include <vector>

#include "engine/util/result.hpp"

namespace skinview::gpu {

struct PhysicalDeviceInfo {
  uint32_t index = 0;                // position in vkEnumeratePhysicalDevices
  VkPhysicalDevice handle = VK_NULL_HANDLE;
  std::string name;                  // "llvmpipe (LLVM 15.0.6, 256 bits)"
  VkPhysicalDeviceType type = VK_PHYSICAL_DEVICE_TYPE_OTHER;
  VkDriverId driverId = static_cast<VkDriverId>(0);
  std::string driverName;            // "llvmpipe"
  std::string driverInfo;            // "Mesa 22.3.6 (LLVM 15.0.6)"
  uint32_t apiVersion = 0;
  uint32_t driverVersion = 0;
  bool hasGraphicsQueue = false;
};

const char* deviceTypeName(VkPhysicalDeviceType type);
std::string apiVersionString(uint32_t version);
// "Mesa 22.3.6 (LLVM 15.0.6)" when the driver reports it, else the packed number.
std::string driverDescription(const PhysicalDeviceInfo& device);

// Reads the properties of every physical device of `instance`.
std::vector<PhysicalDeviceInfo> describePhysicalDevices(VkInstance instance);

// Picks a device. Without a request: lavapipe (driver id MESA_LLVMPIPE) first,
// so that output is deterministic across machines, then discrete, integrated,
// virtual and other CPU devices; devices without a graphics queue or below
// Vulkan 1.2 are never picked. A request is a decimal index into `devices`, or
// a case-insensitive substring of the device name. Errors list the devices.
Result<uint32_t> chooseDevice(std::span<const PhysicalDeviceInfo> devices, const std::optional<std::string>& request);

// Features the engine may require of a device, by the name a user sees.
struct FeatureRequirements {
  bool fillModeNonSolid = false;                 // wireframe
  bool vertexPipelineStoresAndAtomics = false;   // vertex capture into storage buffers
  bool independentBlend = false;
  bool samplerAnisotropy = false;
};

// The names of the required features `available` lacks, empty when it has them all.
std::vector<std::string> missingFeatures(const VkPhysicalDeviceFeatures& available,
                                         const FeatureRequirements& required);

}  // namespace skinview::gpu
