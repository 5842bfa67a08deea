#include <gtest/gtest.h>

#include <filesystem>
#include <cstring>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "engine/image/png_io.hpp"
#include "tests/app/cli_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::runSkinview;
using skinview::testing::skinviewPath;

namespace {

// Every run has validation on: a message would turn exit 0 into exit 3.
}  // namespace

TEST(Cli, HelpDocumentsEveryCommandAndTheExitStatus) {
  ProcessResult r = runProcess({skinviewPath(), "--help"});
  EXPECT_EQ(r.exitCode, 0);
  for (const char* word : {"devices", "render", "--device", "--validation", "Exit status"}) EXPECT_CONTAINS(r.out, word);
  ProcessResult render = runProcess({skinviewPath(), "render", "--help"});
  EXPECT_EQ(render.exitCode, 0);
  for (const char* word : {"--size", "--out", "--background"}) EXPECT_CONTAINS(render.out, word);
}

TEST(Cli, DevicesListsLlvmpipeAndMarksIt) {
  ProcessResult r = runSkinview({"devices"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, "llvmpipe");
  EXPECT_CONTAINS(r.out, "CPU");
  EXPECT_CONTAINS(r.out, "Mesa");
  EXPECT_CONTAINS(r.out, " * ");
  EXPECT_EQ(r.err, "");
}

TEST(Cli, RenderWritesAPngOfTheRequestedSizeWithRendererMetadata) {
  const std::string dir = freshOutputDir("render-size");
  const std::string out = dir + "/nested/folder/x.png";  // missing folders are created
  ProcessResult r = runSkinview({"render", "--size", "320x240", "--out", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, out);
  auto png = skinview::image::readPng(out);
  ASSERT_TRUE(png) << png.error();
  EXPECT_EQ(png->image.width, 320u);
  EXPECT_EQ(png->image.height, 240u);
  auto renderer = skinview::image::findText(png->text, "Renderer");
  ASSERT_TRUE(renderer.has_value());
  EXPECT_CONTAINS(*renderer, "llvmpipe");
  ASSERT_TRUE(skinview::image::findText(png->text, "Driver").has_value());
  // Not a uniform picture: the arm is there.
  const auto& px = png->image.pixels;
  size_t differing = 0;
  for (size_t i = 0; i < png->image.pixelCount(); ++i) differing += std::memcmp(&px[i * 4], &px[0], 4) != 0;
  EXPECT_GT(differing, png->image.pixelCount() / 20);
}

TEST(Cli, DeviceByNameAndIndex) {
  const std::string dir = freshOutputDir("device-choice");
  EXPECT_EQ(runSkinview({"--device", "llvmpipe", "render", "--size", "8x8", "--out", dir + "/a.png"}).exitCode, 0);
  EXPECT_EQ(runSkinview({"render", "--device", "0", "--size", "8x8", "--out", dir + "/b.png"}).exitCode, 0);
  ProcessResult bad = runSkinview({"--device", "7", "devices"});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_CONTAINS(bad.err, "--device 7");
  EXPECT_CONTAINS(bad.err, "llvmpipe");
  ProcessResult badName = runSkinview({"--device", "nosuchgpu", "render", "--out", dir + "/c.png"});
  EXPECT_EQ(badName.exitCode, 1);
  EXPECT_CONTAINS(badName.err, "--device nosuchgpu: no Vulkan device name contains 'nosuchgpu'");
}

struct BadInvocation {
  std::string name;  // the test's name
  std::vector<std::string> args;
  int exitCode;
  std::string message;
};

// Test output names the case, not the bytes of the struct.
void PrintTo(const BadInvocation& c, std::ostream* os) { *os << c.name; }

class CliBadInput : public ::testing::TestWithParam<BadInvocation> {};

TEST_P(CliBadInput, ClearMessageAndNonZeroExit) {
  const BadInvocation& c = GetParam();
  ProcessResult r = runSkinview(c.args);
  EXPECT_EQ(r.exitCode, c.exitCode) << r.out << r.err;
  EXPECT_CONTAINS(r.err, c.message);
  EXPECT_EQ(r.err.find("terminate called"), std::string::npos);
}

INSTANTIATE_TEST_SUITE_P(
    Cases, CliBadInput,
    ::testing::Values(
        BadInvocation{"SizeZero", {"render", "--size", "0x0"}, 2, "--size 0x0 is out of range"},
        BadInvocation{"SizeAbsurd", {"render", "--size", "100000x100000"}, 2, "from 1 to 8192"},
        BadInvocation{"SizeOverMaximum", {"render", "--size", "8193x10"}, 2, "from 1 to 8192"},
        BadInvocation{"SizeNotANumber", {"render", "--size", "abc"}, 2, "is not WIDTHxHEIGHT"},
        BadInvocation{"SizeNegative", {"render", "--size", "-5x10"}, 2, "is not WIDTHxHEIGHT"},
        BadInvocation{"BackgroundOutOfRange", {"render", "--background", "2,0,0"}, 2, "--background '2,0,0'"},
        BadInvocation{"ElevationOutOfRange", {"render", "--camera", "0,95"}, 2, "--camera"},
        BadInvocation{"UnknownOption", {"render", "--no-such-option"}, 2, "--no-such-option"},
        BadInvocation{"UnknownCommand", {"frobnicate"}, 2, "unknown command 'frobnicate'"},
        BadInvocation{"NoCommand", {}, 2, "subcommand"}),
    [](const ::testing::TestParamInfo<BadInvocation>& p) { return p.param.name; });

TEST(CliBadOutput, UnwritableOutFailsBeforeRendering) {
  const std::string dir = freshOutputDir("bad-out");
  const std::string file = dir + "/plain-file";
  std::ofstream(file) << "not a folder";
  ProcessResult r = runSkinview({"render", "--out", file + "/x.png"});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_CONTAINS(r.err, file + "/x.png");
  EXPECT_CONTAINS(r.err, "cannot create folder");
  ProcessResult folder = runSkinview({"render", "--out", dir});
  EXPECT_EQ(folder.exitCode, 1);
  EXPECT_CONTAINS(folder.err, "is a folder");
}

TEST(CliEnvironment, NoVulkanLoader) {
  ProcessResult r = runSkinview({"devices"}, {{"SKINVIEW_VULKAN_LOADER", "/nonexistent/libvulkan.so.1"}});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_CONTAINS(r.err, "no Vulkan loader");
  EXPECT_CONTAINS(r.err, "libvulkan1");
}

TEST(CliEnvironment, NoVulkanDevice) {
  const std::string dir = freshOutputDir("no-device");
  const std::map<std::string, std::string> noDriver = {{"VK_ICD_FILENAMES", "/nonexistent/icd.json"},
                                                       {"VK_DRIVER_FILES", ""}};
  for (std::vector<std::string> args : {std::vector<std::string>{"devices"},
                                        std::vector<std::string>{"render", "--out", dir + "/x.png"}}) {
    ProcessResult r = runSkinview(args, noDriver);
    EXPECT_EQ(r.exitCode, 1) << args[0];
    EXPECT_CONTAINS(r.err, "no Vulkan device");
    EXPECT_CONTAINS(r.err, "install mesa-vulkan-drivers");
  }
  EXPECT_FALSE(std::filesystem::exists(dir + "/x.png"));
}

TEST(CliEnvironment, ValidationLayerMissing) {
  ProcessResult r = runSkinview({"devices"}, {{"VK_LAYER_PATH", "/nonexistent"}, {"VK_ADD_LAYER_PATH", ""}});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_CONTAINS(r.err, "VK_LAYER_KHRONOS_validation");
  EXPECT_CONTAINS(r.err, "install the Debian package vulkan-validationlayers");
}
