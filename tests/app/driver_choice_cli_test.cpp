// Which Vulkan drivers skinview has the loader load (app/gpu_session.cpp,
// loadLavapipeAloneByDefault): lavapipe's alone when no --device is given, the
// command is not `devices` and the user set none of the loader's driver
// variables; every driver otherwise. The tests give the loader a folder of
// manifests of their own (XDG_DATA_DIRS, the other search folders emptied):
// lavapipe's, copied from the system, and one of a library that only marks
// that it was opened (fake_vulkan_driver.cpp).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "tests/app/cli_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::skinviewPath;

namespace fs = std::filesystem;

namespace {

// Lavapipe's manifest as Debian installs it (mesa-vulkan-drivers).
std::optional<fs::path> systemLavapipeManifest() {
  std::error_code ec;
  for (fs::directory_iterator it("/usr/share/vulkan/icd.d", ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.starts_with("lvp_icd") && name.ends_with(".json")) return it->path();
  }
  return std::nullopt;
}

struct DriverFolder {
  std::map<std::string, std::string> env;  // the loader looks at this folder alone
  std::string marker;                      // exists once the marking driver was opened
  std::string out;                         // a folder for outputs
};

// A manifest folder with the marking driver's manifest (named
// `markingManifest`), and lavapipe's when `lavapipe`.
DriverFolder driverFolder(const std::string& name, bool lavapipe,
                          const std::string& markingManifest = "zz_marking_icd.json") {
  DriverFolder d;
  const std::string dir = freshOutputDir(name);
  const fs::path icd = fs::path(dir) / "share/vulkan/icd.d";
  fs::create_directories(icd);
  if (lavapipe) {
    const std::optional<fs::path> system = systemLavapipeManifest();
    EXPECT_TRUE(system) << "no lavapipe manifest in /usr/share/vulkan/icd.d (mesa-vulkan-drivers)";
    if (system) fs::copy_file(*system, icd / system->filename());
  }
  std::ofstream(icd / markingManifest)
      << R"({"file_format_version": "1.0.0", "ICD": {"library_path": ")" << SKINVIEW_FAKE_VULKAN_DRIVER
      << R"(", "api_version": "1.3.0"}})";
  d.marker = dir + "/driver-opened";
  d.out = dir;
  const std::string nowhere = dir + "/nowhere";
  d.env = {{"XDG_DATA_DIRS", dir + "/share"},      {"XDG_DATA_HOME", nowhere},
           {"XDG_CONFIG_DIRS", nowhere},           {"XDG_CONFIG_HOME", nowhere},
           {"SKINVIEW_TEST_DRIVER_MARKER", d.marker}, {"VK_ICD_FILENAMES", ""},
           {"VK_DRIVER_FILES", ""},                {"VK_ADD_DRIVER_FILES", ""},
           {"VK_LOADER_DRIVERS_SELECT", ""},       {"VK_LOADER_DRIVERS_DISABLE", ""},
           // The validation layer is found under XDG_DATA_DIRS too: named
           // here, as the folder no longer holds it.
           {"VK_ADD_LAYER_PATH", "/usr/share/vulkan/explicit_layer.d"}};
  return d;
}

// skinview without --validation (the choice is made only without it: with
// it, the loader reports every driver it leaves out), as a user runs it.
ProcessResult runWithoutValidation(std::vector<std::string> args, const std::map<std::string, std::string>& env) {
  args.insert(args.begin(), skinviewPath());
  std::map<std::string, std::string> plain = env;
  plain["SKINVIEW_VALIDATION"] = "";
  return runProcess(args, plain);
}

// Runs skinview with the folder's environment plus `extra`; whether the
// marking driver was opened.
bool opensTheOtherDriver(const DriverFolder& d, const std::vector<std::string>& args, int expectedExit = 0,
                         std::map<std::string, std::string> extra = {}) {
  fs::remove(d.marker);
  std::map<std::string, std::string> env = d.env;
  for (const auto& [k, v] : extra) env[k] = v;
  const ProcessResult r = runWithoutValidation(args, env);
  EXPECT_EQ(r.exitCode, expectedExit) << args[0] << "\n" << r.err;
  return fs::exists(d.marker);
}

TEST(CliDriverChoice, WithoutADeviceChoiceOnlyLavapipesDriverIsLoaded) {
  const DriverFolder d = driverFolder("driver-choice-default", true);
  // The marking driver is really found where the loader looks: `devices`
  // lists every device, so it loads every driver.
  EXPECT_TRUE(opensTheOtherDriver(d, {"devices"}));
  EXPECT_FALSE(opensTheOtherDriver(d, {"render", "--size", "64x48", "--out", d.out + "/default.png"}));
  EXPECT_TRUE(fs::exists(d.out + "/default.png"));
  // --device chooses among all devices; the user's own driver variables are
  // the loader's; --validation loads every driver.
  EXPECT_TRUE(opensTheOtherDriver(d, {"--device", "llvmpipe", "render", "--size", "64x48", "--out", d.out + "/d.png"}));
  EXPECT_TRUE(opensTheOtherDriver(d, {"render", "--size", "64x48", "--out", d.out + "/select.png"}, 0,
                                  {{"VK_LOADER_DRIVERS_SELECT", "*"}}));
  // Under validation the loader reports the marking driver it cannot use
  // (exit status 3), which shows that it opened it.
  EXPECT_TRUE(opensTheOtherDriver(d, {"--validation", "render", "--size", "64x48", "--out", d.out + "/v.png"}, 3));
}

TEST(CliDriverChoice, WithoutLavapipeEveryDriverIsLoaded) {
  const DriverFolder d = driverFolder("driver-choice-no-lavapipe", false);
  // No lavapipe manifest: no choice is made, the loader opens what there is
  // (here nothing usable, the same message as without skinview's choice).
  EXPECT_TRUE(opensTheOtherDriver(d, {"render", "--size", "64x48", "--out", d.out + "/x.png"}, 1));
  const ProcessResult r = runWithoutValidation({"render", "--size", "64x48", "--out", d.out + "/x.png"}, d.env);
  EXPECT_CONTAINS(r.err, "no Vulkan device");
  EXPECT_EQ(r.err.find("VK_LOADER_DRIVERS_SELECT"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(d.out + "/x.png"));
}

TEST(CliDriverChoice, AnUnusableLavapipeManifestSaysHowToLoadEveryDriver) {
  // A manifest named as lavapipe's whose library is no driver: the choice is
  // made, nothing usable loads, and the message names the way out.
  const DriverFolder d = driverFolder("driver-choice-broken-lavapipe", false, "lvp_icd.broken.json");
  EXPECT_TRUE(opensTheOtherDriver(d, {"render", "--size", "64x48", "--out", d.out + "/x.png"}, 1));
  const ProcessResult r = runWithoutValidation({"render", "--size", "64x48", "--out", d.out + "/x.png"}, d.env);
  EXPECT_CONTAINS(r.err, "no Vulkan device");
  EXPECT_CONTAINS(r.err, "lavapipe's driver alone");
  EXPECT_CONTAINS(r.err, "VK_LOADER_DRIVERS_SELECT='*'");
  EXPECT_FALSE(fs::exists(d.out + "/x.png"));
}

}  // namespace
