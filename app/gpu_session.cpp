#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"

namespace skinview::app {

std::optional<gpu::GpuContext> openGpu(const GlobalOptions& global, const gpu::FeatureRequirements& features) {
  gpu::GpuContextOptions options;
  options.instance.validation = global.validation;
  options.device.request = global.device;
  options.device.features = features;
  Result<gpu::GpuContext> context = gpu::createGpuContext(options);
  if (!context) {
    fmt::print(stderr, "skinview: {}\n", context.error());
    return std::nullopt;
  }
  return std::move(context).value();
}

int finish(const gpu::Instance& instance, int code) {
  const uint64_t messages = instance.validationMessageCount();
  if (messages > 0) {
    fmt::print(stderr, "skinview: the Vulkan validation layer reported {} message(s) (see above)\n", messages);
    if (code == kExitOk) return kExitValidation;
  }
  return code;
}

}  // namespace skinview::app
