// skinview: the command-line entry point. Commands live in *_command.cpp.
#include <cstdlib>
#include <cstring>
#include <exception>
#include <map>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/model_source.hpp"
#include "engine/util/cache_dir.hpp"

namespace {

bool environmentFlag(const char* name) {
  const char* value = std::getenv(name);
  return value != nullptr && (std::strcmp(value, "1") == 0 || std::strcmp(value, "true") == 0 ||
                              std::strcmp(value, "yes") == 0);
}

}  // namespace

int main(int argc, char** argv) {
  using namespace skinview::app;
  CLI::App app{"skinview: skinned mesh animation on Vulkan (lavapipe), with DirectX vs_1_1 shaders", "skinview"};
  app.set_version_flag("--version", "skinview " SKINVIEW_VERSION);
  app.require_subcommand(1);
  app.fallthrough();
  app.footer(
      "Exit status: 0 success; 1 the work failed (a file, the Vulkan device, a render); 2 bad command line;\n"
      "3 the work finished but the Vulkan validation layer reported messages.\n"
      "Environment: SKINVIEW_VALIDATION=1 is --validation; SKINVIEW_CACHE_DIR is the cache folder (default\n"
      "$XDG_CACHE_HOME/skinview or ~/.cache/skinview; empty or off is --no-cache); MESA_SHADER_CACHE_DISABLE=true\n"
      "turns off Mesa's own shader cache; SKINVIEW_PROGRESS=bar|lines|none chooses render's progress report;\n"
      "DISPLAY is the X server view opens its window on; VK_ICD_FILENAMES and VK_LAYER_PATH are the loader's.");

  GlobalOptions global;
  std::string device;
  app.add_option("--device", device, "Vulkan device by index or name substring (default: lavapipe)");
  app.add_flag("--validation", global.validation,
               "Enable the Khronos validation layer; messages make the exit status 3");
  app.add_flag("--no-cache", global.noCache,
               "Neither read nor write the on-disk caches (Vulkan pipeline cache, compiled SPIR-V)");
  addGlobalModelOptions(app);

  std::map<std::string, CommandRunner> runners;
  runners["devices"] = addDevicesCommand(app, global);
  runners["render"] = addRenderCommand(app, global);
  runners["view"] = addViewCommand(app, global);
  runners["compare"] = addCompareCommand(app, global);
  runners["shader"] = addShaderCommand(app, global);
  runners["info"] = addInfoCommand(app);
  runners["pose"] = addPoseCommand(app);
  runners["export-native"] = addExportNativeCommand(app);
  std::string commandList;  // for the message below, from the registrations
  for (const auto& [name, runner] : runners) commandList += (commandList.empty() ? "" : ", ") + name;

  // CLI11 reports an unknown command word only as "a subcommand is required";
  // name it instead.
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word == "--device") {
      ++i;
      continue;
    }
    if (word.empty() || word[0] == '-') continue;
    if (!runners.count(word)) {
      fmt::print(stderr, "skinview: unknown command '{}' (commands: {}; see skinview --help)\n", word, commandList);
      return kExitUsage;
    }
    break;
  }

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return kExitUsage;
  }
  if (!device.empty()) global.device = device;
  if (environmentFlag("SKINVIEW_VALIDATION")) global.validation = true;
  if (global.noCache) skinview::disableCachesForProcess();

  try {
    for (CLI::App* sub : app.get_subcommands()) return runners.at(sub->get_name())();
  } catch (const std::exception& e) {
    fmt::print(stderr, "skinview: {}\n", e.what());
    return kExitFailure;
  }
  return kExitUsage;
}
