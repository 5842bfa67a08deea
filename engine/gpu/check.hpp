#pragma once
// The one checked-call macro for Vulkan.
//
//   VK_CHECK(vkQueueSubmit(queue, 1, &submit, fence));
//   VkResult r = VK_CHECK(vkAcquireNextImageKHR(...), VK_SUBOPTIMAL_KHR, VK_ERROR_OUT_OF_DATE_KHR);
//
// VK_SUCCESS is always accepted; any further accepted codes are written at the
// call site, so a reader sees there what the call may legitimately return. Any
// other result throws VulkanError naming the call text, the VkResult name, the
// file and the line. The accepted result is returned.
#include <vulkan/vulkan.h>

#include <initializer_list>
#include <stdexcept>
#include <string>

namespace skinview::gpu {

// The enumerant's name ("VK_ERROR_DEVICE_LOST"), or "VkResult(<n>)" when unknown.
const char* vkResultName(VkResult result);

class VulkanError : public std::runtime_error {
 public:
  VulkanError(VkResult result, const std::string& message) : std::runtime_error(message), result_(result) {}
  VkResult result() const { return result_; }

 private:
  VkResult result_;
};

VkResult checkVkResult(VkResult result, std::initializer_list<VkResult> accepted, const char* call, const char* file,
                       int line);

}  // namespace skinview::gpu

#define VK_CHECK(call, ...) \
  ::skinview::gpu::checkVkResult((call), {VK_SUCCESS __VA_OPT__(, ) __VA_ARGS__}, #call, __FILE__, __LINE__)
