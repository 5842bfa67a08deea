#pragma once
// The Vulkan instance, with the Khronos validation layer and a debug messenger
// when asked for.
#include <vulkan/vulkan.h>

#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "engine/gpu/handles.hpp"
#include "engine/util/result.hpp"

namespace skinview::gpu {

inline constexpr const char* kValidationLayerName = "VK_LAYER_KHRONOS_validation";
inline constexpr uint32_t kRequiredApiVersion = VK_API_VERSION_1_2;

struct ValidationMessage {
  VkDebugUtilsMessageSeverityFlagBitsEXT severity;
  std::string idName;  // "VUID-vkCmdDraw-None-02699", or empty
  std::string text;
};

// Called on the thread that made the offending Vulkan call, during that call.
using ValidationSink = std::function<void(const ValidationMessage&)>;

struct InstanceOptions {
  bool validation = false;                   // enable VK_LAYER_KHRONOS_validation + messenger
  // With validation: also the layer's synchronization validation (hazards
  // between commands), when the layer offers VK_EXT_validation_features.
  bool synchronizationValidation = true;
  std::vector<std::string> extensions;       // e.g. the window system's surface extensions
  ValidationSink onValidationMessage;        // default: print to stderr
};

class Instance {
 public:
  VkInstance get() const { return instance_.get(); }
  bool validationEnabled() const { return messenger_ ? true : false; }
  uint32_t apiVersion() const { return apiVersion_; }
  // Warnings and errors reported by the validation layer so far.
  uint64_t validationMessageCount() const { return state_->count.load(); }

  struct MessengerState {
    ValidationSink sink;
    std::atomic<uint64_t> count{0};
  };

 private:
  friend Result<Instance> createInstance(const InstanceOptions& options);
  // Declaration order is destruction order in reverse: the messenger goes
  // before the instance, and the state outlives both.
  std::unique_ptr<MessengerState> state_;
  InstanceHandle instance_;
  DebugMessenger messenger_;
  uint32_t apiVersion_ = 0;
};

// Loads the Vulkan loader and creates the instance. Fails with a readable
// reason: no loader, a loader older than Vulkan 1.2, the validation layer
// requested but not installed, a missing instance extension.
Result<Instance> createInstance(const InstanceOptions& options);

// Prints a validation message as one stderr line.
void printValidationMessage(const ValidationMessage& message);

}  // namespace skinview::gpu
