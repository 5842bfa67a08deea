#include "engine/gpu/loader.hpp"

#include <dlfcn.h>

#include <cstdlib>
#include <string>

#define SKINVIEW_VK_DEFINE(name) PFN_##name name = nullptr;
SKINVIEW_VK_DEFINE(vkGetInstanceProcAddr)
SKINVIEW_VK_GLOBAL_FUNCTIONS(SKINVIEW_VK_DEFINE)
SKINVIEW_VK_INSTANCE_FUNCTIONS(SKINVIEW_VK_DEFINE)
SKINVIEW_VK_DEVICE_FUNCTIONS(SKINVIEW_VK_DEFINE)
#undef SKINVIEW_VK_DEFINE

namespace skinview::gpu {
namespace {

// dlsym returns void*; converting it to a function pointer is what POSIX
// requires to work, but ISO C++ calls it conditionally supported.
template <typename Fn>
Fn toFunction(void* symbol) {
  Fn fn;
  static_assert(sizeof(fn) == sizeof(symbol));
  __builtin_memcpy(&fn, &symbol, sizeof(fn));
  return fn;
}

}  // namespace

Result<void> loadVulkanLoader() {
  if (vkGetInstanceProcAddr != nullptr) return {};
  const char* override = std::getenv("SKINVIEW_VULKAN_LOADER");
  const std::string library = (override != nullptr && *override != '\0') ? override : "libvulkan.so.1";
  void* handle = dlopen(library.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr) {
    const char* reason = dlerror();
    return makeError("no Vulkan loader: cannot open " + library + " (" + (reason ? reason : "unknown error") +
                     "); install the Debian package libvulkan1");
  }
  vkGetInstanceProcAddr = toFunction<PFN_vkGetInstanceProcAddr>(dlsym(handle, "vkGetInstanceProcAddr"));
  if (vkGetInstanceProcAddr == nullptr) {
    return makeError("no Vulkan loader: " + library + " does not export vkGetInstanceProcAddr");
  }
#define SKINVIEW_VK_LOAD(name) name = reinterpret_cast<PFN_##name>(vkGetInstanceProcAddr(nullptr, #name));
  SKINVIEW_VK_GLOBAL_FUNCTIONS(SKINVIEW_VK_LOAD)
#undef SKINVIEW_VK_LOAD
  if (vkCreateInstance == nullptr || vkEnumerateInstanceLayerProperties == nullptr) {
    return makeError("the Vulkan loader " + library + " lacks vkCreateInstance");
  }
  return {};
}

void loadInstanceFunctions(VkInstance instance) {
#define SKINVIEW_VK_LOAD(name) name = reinterpret_cast<PFN_##name>(vkGetInstanceProcAddr(instance, #name));
  SKINVIEW_VK_INSTANCE_FUNCTIONS(SKINVIEW_VK_LOAD)
#undef SKINVIEW_VK_LOAD
}

void loadDeviceFunctions(VkDevice device) {
#define SKINVIEW_VK_LOAD(name) name = reinterpret_cast<PFN_##name>(vkGetDeviceProcAddr(device, #name));
  SKINVIEW_VK_DEVICE_FUNCTIONS(SKINVIEW_VK_LOAD)
#undef SKINVIEW_VK_LOAD
}

}  // namespace skinview::gpu
