// skinview: the command-line entry point. Commands live in *_command.cpp.
#include <exception>
#include <map>
#include <string>

#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include "app/commands.hpp"
#include "app/exit_codes.hpp"
#include "app/messages.hpp"
#include "app/model_source.hpp"
#include "engine/util/cache_dir.hpp"

namespace {

// "shader run" for the `run` subcommand of `shader`: the words of a command
// as a user types them, for message prefixes.
std::string commandWords(const CLI::App& command) {
  const CLI::App* parent = command.get_parent();
  if (parent == nullptr) return "";
  const std::string above = commandWords(*parent);
  return above.empty() ? command.get_name() : above + " " + command.get_name();
}

// The innermost subcommand the command line chose (`run` of `shader run`),
// or `app` itself when none was.
CLI::App* chosenCommand(CLI::App& app) {
  CLI::App* deepest = &app;
  while (!deepest->get_subcommands().empty()) deepest = deepest->get_subcommands().front();
  return deepest;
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
      "DISPLAY is the X server view opens its window on; VK_ICD_FILENAMES, VK_LOADER_DRIVERS_SELECT and\n"
      "VK_LAYER_PATH are the loader's (with none of its driver variables, no --device and no --validation,\n"
      "skinview has it load lavapipe's driver alone).");

  GlobalOptions global;
  std::string device;
  app.add_option("--device", device, "Vulkan device by index or name substring (default: lavapipe)");
  app.add_flag("--validation", global.validation,
               "Enable the Khronos validation layer; messages make the exit status 3")
      ->envname("SKINVIEW_VALIDATION");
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
  runners["diff"] = addDiffCommand(app);
  std::string commandList;  // for the message below, from the registrations
  for (const auto& [name, runner] : runners) commandList += (commandList.empty() ? "" : ", ") + name;

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // CLI11 reports an unknown command word only as "a subcommand is
    // required": name it instead.
    const std::vector<std::string> rest = app.remaining();
    if (app.get_subcommands().empty() && !rest.empty() && !rest[0].empty() && rest[0][0] != '-') {
      return conclude(
          Outcome::usage(fmt::format("unknown command '{}' (commands: {}; see skinview --help)", rest[0], commandList)));
    }
    const std::string words = commandWords(*chosenCommand(app));
    setMessageCommand(words);
    return conclude(Outcome::usage(fmt::format("{} (see skinview{}{} --help)", e.what(), words.empty() ? "" : " ", words)));
  }
  if (!device.empty()) global.device = device;
  if (global.noCache) skinview::disableCachesForProcess();
  const std::string command = app.get_subcommands().front()->get_name();
  loadLavapipeAloneByDefault(global, command == "devices");

  setMessageCommand(commandWords(*chosenCommand(app)));
  try {
    return conclude(runners.at(command)());
  } catch (const std::exception& e) {
    // Only the unexpected gets here: a Vulkan call that failed where no user
    // input could be the cause (gpu::VulkanError, engine/gpu/check.hpp), or
    // memory exhaustion.
    return conclude(Outcome::failure(e.what()));
  }
}
