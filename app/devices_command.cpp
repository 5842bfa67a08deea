#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "engine/gpu/device_select.hpp"
#include "engine/gpu/instance.hpp"

namespace skinview::app {

CommandRunner addDevicesCommand(CLI::App& app, const GlobalOptions& global) {
  CLI::App* cmd = app.add_subcommand("devices", "List the Vulkan devices and mark the one skinview would use");
  (void)cmd;
  return [&global]() -> Outcome {
    gpu::InstanceOptions options;
    options.validation = global.validation;
    Result<gpu::Instance> instance = gpu::createInstance(options);
    if (!instance) {
      return Outcome::failure(instance.error());
    }
    std::vector<gpu::PhysicalDeviceInfo> devices = gpu::describePhysicalDevices(instance->get());
    Result<uint32_t> chosen = gpu::chooseDevice(devices, global.device);
    if (devices.empty()) {
      return finish(*instance, Outcome::failure(deviceError(global, chosen.failure()).message));
    }
    fmt::print("   {:<3} {:<36} {:<15} {:<10} {:<28} {}\n", "#", "device", "type", "driver", "driver version",
               "Vulkan");
    for (const gpu::PhysicalDeviceInfo& d : devices) {
      const bool mark = chosen && *chosen == d.index;
      fmt::print(" {} {:<3} {:<36} {:<15} {:<10} {:<28} {}\n", mark ? '*' : ' ', d.index, d.name,
                 gpu::deviceTypeName(d.type), d.driverName, gpu::driverDescription(d),
                 gpu::apiVersionString(d.apiVersion));
    }
    if (!chosen) {
      return finish(*instance, Outcome::failure(deviceError(global, chosen.failure()).message));
    }
    fmt::print("* = the device skinview uses{}\n",
               global.device ? " (--device " + *global.device + ")" : " (lavapipe preferred; --device to choose)");
    return finish(*instance, kExitOk);
  };
}

}  // namespace skinview::app
