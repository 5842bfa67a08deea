#include <memory>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/json_report.hpp"
#include "engine/gpu/device_select.hpp"
#include "engine/gpu/instance.hpp"

namespace skinview::app {

CommandRunner addDevicesCommand(CLI::App& app, const GlobalOptions& global) {
  CLI::App* cmd = app.add_subcommand("devices", "List the Vulkan devices and mark the one skinview would use");
  auto json = std::make_shared<bool>(false);
  cmd->add_flag("--json", *json, "Print the list as JSON on standard output (docs/json.md) instead of text");
  return [&global, json]() -> Outcome {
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
    if (*json) {
      nlohmann::json report = jsonReport("devices");
      nlohmann::json list = nlohmann::json::array();
      for (const gpu::PhysicalDeviceInfo& d : devices) {
        list.push_back({{"index", d.index}, {"name", d.name}, {"type", gpu::deviceTypeName(d.type)},
                        {"driver", d.driverName}, {"driverVersion", gpu::driverDescription(d)},
                        {"vulkan", gpu::apiVersionString(d.apiVersion)}, {"chosen", chosen && *chosen == d.index}});
      }
      report["devices"] = list;
      report["chosen"] = chosen ? nlohmann::json(*chosen) : nlohmann::json(nullptr);
      report["chosenBy"] = global.device ? "--device " + *global.device : std::string("lavapipe preferred");
      printJson(report);
      if (!chosen) return finish(*instance, Outcome::failure(deviceError(global, chosen.failure()).message));
      return finish(*instance, kExitOk);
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
