#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "engine/gpu/device_select.hpp"
#include "engine/gpu/instance.hpp"

namespace skinview::app {

CommandRunner addDevicesCommand(CLI::App& app, const GlobalOptions& global) {
  CLI::App* cmd = app.add_subcommand("devices", "List the Vulkan devices and mark the one skinview would use");
  (void)cmd;
  return [&global]() -> int {
    gpu::InstanceOptions options;
    options.validation = global.validation;
    Result<gpu::Instance> instance = gpu::createInstance(options);
    if (!instance) {
      fmt::print(stderr, "skinview: {}\n", instance.error());
      return kExitFailure;
    }
    std::vector<gpu::PhysicalDeviceInfo> devices = gpu::describePhysicalDevices(instance->get());
    Result<uint32_t> chosen = gpu::chooseDevice(devices, global.device);
    if (devices.empty()) {
      fmt::print(stderr, "skinview: {}\n", chosen.error());
      return finish(*instance, kExitFailure);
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
      fmt::print(stderr, "skinview: {}\n", chosen.error());
      return finish(*instance, kExitFailure);
    }
    fmt::print("* = the device skinview uses{}\n",
               global.device ? " (--device " + *global.device + ")" : " (lavapipe preferred; --device to choose)");
    return finish(*instance, kExitOk);
  };
}

}  // namespace skinview::app
