#include "engine/gpu/instance.hpp"

#include <dlfcn.h>

#include <algorithm>
#include <cstdio>
#include <cstring>

#include "engine/gpu/check.hpp"
#include "engine/gpu/device_select.hpp"
#include "engine/gpu/loader.hpp"

namespace skinview::gpu {
namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onDebugMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                              VkDebugUtilsMessageTypeFlagsEXT /*types*/,
                                              const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  auto* state = static_cast<Instance::MessengerState*>(user);
  ValidationMessage message{severity, data->pMessageIdName ? data->pMessageIdName : "",
                            data->pMessage ? data->pMessage : ""};
  state->count.fetch_add(1);
  if (state->sink) {
    state->sink(message);
  } else {
    printValidationMessage(message);
  }
  return VK_FALSE;  // the spec requires applications to return VK_FALSE
}

VkDebugUtilsMessengerCreateInfoEXT messengerCreateInfo(Instance::MessengerState* state) {
  VkDebugUtilsMessengerCreateInfoEXT info{};
  info.sType = VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT;
  // Warnings and errors only: info and verbose messages are chatter, not faults.
  info.messageSeverity =
      VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
  info.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT |
                     VK_DEBUG_UTILS_MESSAGE_TYPE_PERFORMANCE_BIT_EXT;
  info.pfnUserCallback = onDebugMessage;
  info.pUserData = state;
  return info;
}

// The loader's instance-level lists. These fail before any driver is chosen
// only when the loader cannot read a driver or layer manifest (a file that is
// not JSON gives VK_ERROR_OUT_OF_HOST_MEMORY from Debian's 1.3.239 loader), so
// the message points at the variables that name the manifests.
template <typename Props, typename Fn>
Result<std::vector<Props>> enumerate(const char* call, Fn&& fn) {
  const auto failed = [call](VkResult r) {
    return makeError(std::string("Vulkan could not start: ") + call + " returned " + vkResultName(r) +
                     "; a Vulkan driver or layer manifest may be broken (check VK_ICD_FILENAMES, VK_DRIVER_FILES "
                     "and VK_LAYER_PATH, or reinstall mesa-vulkan-drivers)");
  };
  uint32_t count = 0;
  if (VkResult r = fn(&count, nullptr); r != VK_SUCCESS && r != VK_INCOMPLETE) return failed(r);
  std::vector<Props> items(count);
  if (VkResult r = fn(&count, items.data()); r != VK_SUCCESS && r != VK_INCOMPLETE) return failed(r);
  items.resize(count);
  return items;
}

}  // namespace

void printValidationMessage(const ValidationMessage& message) {
  const char* level = (message.severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  std::fprintf(stderr, "vulkan validation %s: %s\n", level, message.text.c_str());
}

Result<Instance> createInstance(const InstanceOptions& options) {
  if (auto loaded = loadVulkanLoader(); !loaded) return loaded.failure();

  uint32_t loaderVersion = VK_API_VERSION_1_0;
  if (vkEnumerateInstanceVersion != nullptr) VK_CHECK(vkEnumerateInstanceVersion(&loaderVersion));
  if (loaderVersion < kRequiredApiVersion) {
    return makeError("the Vulkan loader offers version " + apiVersionString(loaderVersion) +
                     "; skinview needs 1.2 or later (install a current libvulkan1)");
  }

  std::vector<const char*> layers;
  std::vector<const char*> extensions;
  for (const std::string& e : options.extensions) extensions.push_back(e.c_str());

  if (options.validation) {
    auto available = enumerate<VkLayerProperties>(
        "vkEnumerateInstanceLayerProperties",
        [](uint32_t* n, VkLayerProperties* p) { return vkEnumerateInstanceLayerProperties(n, p); });
    if (!available) return available.failure();
    bool found = std::any_of(available->begin(), available->end(),
                             [](const VkLayerProperties& l) { return std::strcmp(l.layerName, kValidationLayerName) == 0; });
    if (!found) {
      return makeError(std::string("validation was requested but the layer ") + kValidationLayerName +
                       " is not installed: install the Debian package vulkan-validationlayers");
    }
    layers.push_back(kValidationLayerName);
    extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
  }
  // Synchronization validation (hazards between commands: a missing barrier,
  // a read racing a write) comes from the layer's VK_EXT_validation_features.
  bool synchronizationValidation = false;
  if (options.validation && options.synchronizationValidation) {
    auto layerExtensions = enumerate<VkExtensionProperties>(
        "vkEnumerateInstanceExtensionProperties", [](uint32_t* n, VkExtensionProperties* p) {
          return vkEnumerateInstanceExtensionProperties(kValidationLayerName, n, p);
        });
    if (!layerExtensions) return layerExtensions.failure();
    synchronizationValidation = std::any_of(layerExtensions->begin(), layerExtensions->end(), [](const auto& e) {
      return std::strcmp(e.extensionName, VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME) == 0;
    });
    if (synchronizationValidation) extensions.push_back(VK_EXT_VALIDATION_FEATURES_EXTENSION_NAME);
  }

  auto listed = enumerate<VkExtensionProperties>(
      "vkEnumerateInstanceExtensionProperties",
      [](uint32_t* n, VkExtensionProperties* p) { return vkEnumerateInstanceExtensionProperties(nullptr, n, p); });
  if (!listed) return listed.failure();
  std::vector<VkExtensionProperties> availableExtensions = std::move(listed).value();
  if (options.validation) {  // and those the validation layer provides
    auto fromLayer = enumerate<VkExtensionProperties>(
        "vkEnumerateInstanceExtensionProperties", [](uint32_t* n, VkExtensionProperties* p) {
          return vkEnumerateInstanceExtensionProperties(kValidationLayerName, n, p);
        });
    if (!fromLayer) return fromLayer.failure();
    availableExtensions.insert(availableExtensions.end(), fromLayer->begin(), fromLayer->end());
  }
  for (const char* wanted : extensions) {
    bool found = std::any_of(availableExtensions.begin(), availableExtensions.end(),
                             [&](const VkExtensionProperties& e) { return std::strcmp(e.extensionName, wanted) == 0; });
    // Layer-provided extensions (debug utils) are listed by the loader too.
    if (!found) return makeError(std::string("the Vulkan instance extension ") + wanted + " is not available");
  }

  Instance result;
  result.state_ = std::make_unique<Instance::MessengerState>();
  result.state_->sink = options.onValidationMessage;
  result.apiVersion_ = std::min(loaderVersion, VK_API_VERSION_1_3);

  VkApplicationInfo app{};
  app.sType = VK_STRUCTURE_TYPE_APPLICATION_INFO;
  app.pApplicationName = "skinview";
  app.applicationVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.pEngineName = "skinview";
  app.engineVersion = VK_MAKE_API_VERSION(0, 0, 1, 0);
  app.apiVersion = result.apiVersion_;

  // Chained so that vkCreateInstance and vkDestroyInstance are checked too.
  VkDebugUtilsMessengerCreateInfoEXT messengerInfo = messengerCreateInfo(result.state_.get());

  const VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
  VkValidationFeaturesEXT features{};
  features.sType = VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT;
  features.enabledValidationFeatureCount = 1;
  features.pEnabledValidationFeatures = enables;
  // The messenger info stays last in the chain: it is reused, without a
  // chain, for vkCreateDebugUtilsMessengerEXT.
  features.pNext = &messengerInfo;

  VkInstanceCreateInfo info{};
  info.sType = VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO;
  info.pNext = !options.validation ? nullptr
               : synchronizationValidation ? static_cast<const void*>(&features)
                                           : static_cast<const void*>(&messengerInfo);
  info.pApplicationInfo = &app;
  info.enabledLayerCount = static_cast<uint32_t>(layers.size());
  info.ppEnabledLayerNames = layers.data();
  info.enabledExtensionCount = static_cast<uint32_t>(extensions.size());
  info.ppEnabledExtensionNames = extensions.data();

  VkInstance instance = VK_NULL_HANDLE;
  VkResult created = vkCreateInstance(&info, nullptr, &instance);
  if (created == VK_ERROR_INCOMPATIBLE_DRIVER) {
    return makeError("no Vulkan device: the loader found no driver (install mesa-vulkan-drivers for lavapipe)",
                     ErrorKind::NoDevice);
  }
  if (created != VK_SUCCESS) {
    return makeError(std::string("vkCreateInstance failed: ") + vkResultName(created));
  }
  result.instance_ = InstanceHandle(instance);
  loadInstanceFunctions(instance);
#ifdef SKINVIEW_SANITIZE_BUILD
  // The loader unloads the driver and layer libraries with the instance, after
  // which LeakSanitizer cannot name them and their process-lifetime
  // allocations cannot be suppressed (tests/sanitizers/lsan.supp). Pin them.
  for (const char* library : {"libVkLayer_khronos_validation.so", "libvulkan_lvp.so"}) {
    dlopen(library, RTLD_NOW | RTLD_NOLOAD | RTLD_NODELETE);
  }
#endif

  if (options.validation) {
    VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
    VK_CHECK(vkCreateDebugUtilsMessengerEXT(instance, &messengerInfo, nullptr, &messenger));
    result.messenger_ = DebugMessenger(instance, messenger);
  }
  return result;
}

}  // namespace skinview::gpu
