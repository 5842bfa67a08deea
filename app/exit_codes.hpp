#pragma once
// The exit status of every skinview command (also listed in --help).
namespace skinview::app {
enum ExitCode : int {
  kExitOk = 0,
  kExitFailure = 1,     // the work failed: a file, the Vulkan device, a render
  kExitUsage = 2,       // the command line is wrong
  kExitValidation = 3,  // the work finished but the Vulkan validation layer reported messages
};
}  // namespace skinview::app
