// The fast paths of `skinview render` write what the plain ones would: PNG
// frames encoded on worker threads, CPU skinning and framing split over the
// cores, Vulkan started while the model loads. "One core" is the same
// command under `taskset -c 0`, where skinview finds one core and runs every
// part on the calling thread, one frame at a time. Also --timings and the
// generated chains of the scaling benchmarks (builtin:chainN:V).
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/cli_checks.hpp"
#include "tests/app/png_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::runSkinview;
using skinview::testing::samePicture;
using skinview::testing::sharedModel;
using skinview::testing::skinviewPath;

namespace {

std::vector<char> bytesOf(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<char>(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// skinview on one core (validation on, as runSkinview).
ProcessResult runOnOneCore(const std::vector<std::string>& args) {
  std::vector<std::string> argv = {"taskset", "-c", "0", skinviewPath(), "--validation"};
  argv.insert(argv.end(), args.begin(), args.end());
  return runProcess(argv);
}

TEST(ThreadedOutput, PngFramesAreTheBytesOfFramesWrittenOneAtATime) {
  const std::string model = sharedModel("CesiumMan/CesiumMan.gltf");
  const std::string all = freshOutputDir("threaded-png-all");
  ProcessResult r = runSkinview({"render", model, "--size", "640x360", "--frames", "0:7", "--out", all + "/{frame}.png"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  for (const char* frame : {"0002", "0005", "0007"}) {
    const std::string one = freshOutputDir(std::string("threaded-png-one-") + frame);
    const std::string n = std::to_string(std::stoi(frame));
    r = runOnOneCore({"render", model, "--size", "640x360", "--frames", n + ":" + n, "--out", one + "/{frame}.png"});
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    const std::vector<char> threaded = bytesOf(all + "/" + frame + ".png");
    ASSERT_GT(threaded.size(), 1000u);
    EXPECT_EQ(threaded, bytesOf(one + "/" + frame + ".png")) << "frame " << frame;
  }
}

TEST(ThreadedOutput, ALargeMeshSkinnedOverTheCoresIsThePictureOfOneCore) {
  // 100 000 vertices: skinned and framed in parts (skin::kParallelGrain).
  for (const char* path : {"cpu", "gpu"}) {
    const std::string dir = freshOutputDir(std::string("threaded-chain-") + path);
    const std::vector<std::string> args = {"render", "builtin:chain64:100000", "--skinning", path, "--size", "320x240",
                                           "--out"};
    std::vector<std::string> cores = args, one = args;
    cores.push_back(dir + "/cores.png");
    one.push_back(dir + "/one.png");
    ProcessResult r = runSkinview(cores);
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    r = runOnOneCore(one);
    ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
    EXPECT_TRUE(samePicture(dir + "/cores.png", dir + "/one.png")) << path;
  }
}

TEST(Timings, NameEveryStageOfTheStartUp) {
  const std::string dir = freshOutputDir("timings");
  ProcessResult r = runSkinview({"render", sharedModel("CesiumMan/CesiumMan.gltf"), "--size", "320x240", "--timings",
                                 "--out", dir + "/a.png"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const char* const stages[] = {"model load and image decode", "Vulkan instance and device", "textures (upload, mips)",
                                "pipelines", "draw (record, submit, wait)", "readback (copy out of mapped memory)",
                                "PNG encode and write"};
  for (const char* stage : stages) EXPECT_CONTAINS(r.out, std::string(" ms  ") + stage);
  // lavapipe's target is read in place (gpu::OffscreenTarget): no copy into
  // a readback buffer.
  EXPECT_EQ(r.out.find("copy to the readback buffer"), std::string::npos) << r.out;
  EXPECT_CONTAINS(r.out, "peak memory");

  r = runSkinview({"render", sharedModel("CesiumMan/CesiumMan.gltf"), "--size", "320x240", "--skinning", "gpu",
                   "--timings", "--json", "--out", dir + "/b.png"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  const nlohmann::json& timings = report.at("timings");
  EXPECT_GT(timings.at("peakMemoryBytes").get<double>(), 1e6);
  std::vector<std::string> names;
  double lastStart = -1.0;
  for (const nlohmann::json& s : timings.at("stages")) {
    names.push_back(s.at("name"));
    EXPECT_GE(s.at("ms").get<double>(), 0.0);
    EXPECT_GE(s.at("startMs").get<double>(), lastStart) << "stages in the order they started";
    lastStart = s.at("startMs").get<double>();
    EXPECT_LE(lastStart + s.at("ms").get<double>(), timings.at("totalMs").get<double>() + 1.0);
  }
  for (const char* stage : stages) EXPECT_NE(std::find(names.begin(), names.end(), stage), names.end()) << stage;
  EXPECT_NE(std::find(names.begin(), names.end(), "shader to GLSL and SPIR-V"), names.end());
  // Without --timings the report has none.
  r = runSkinview({"render", "--size", "32x24", "--json", "--out", dir + "/c.png"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out).contains("timings"));
}

// compare's breakdown: its start-up stages, the first frame, every frame;
// in --json the report's timings, which end by the command's total.
TEST(Timings, CompareNamesItsStages) {
  ProcessResult r = runSkinview({"compare", "--frames", "0:3", "--timings"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const char* const stages[] = {"model load and image decode", "Vulkan instance and device",
                                "vs_1_1 shader (read, assemble, check)",
                                "the check's set-up (captures, renderers, pipelines, textures)",
                                "the first frame (pose, GPU work, verdict)", "every frame (pipelined)"};
  for (const char* stage : stages) EXPECT_CONTAINS(r.out, std::string(" ms  ") + stage);
  EXPECT_CONTAINS(r.out, "peak memory");
  EXPECT_LT(r.out.find("PASS: 4 of 4 frames"), r.out.find("where the time went")) << "after the verdict";

  r = runSkinview({"compare", "--frames", "0:3", "--timings", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const nlohmann::json timings = nlohmann::json::parse(r.out).at("timings");
  std::vector<std::string> names;
  for (const nlohmann::json& s : timings.at("stages")) {
    names.push_back(s.at("name"));
    EXPECT_LE(s.at("startMs").get<double>() + s.at("ms").get<double>(), timings.at("totalMs").get<double>() + 1.0);
  }
  for (const char* stage : stages) EXPECT_NE(std::find(names.begin(), names.end(), stage), names.end()) << stage;
  r = runSkinview({"compare", "--frames", "0:0", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_FALSE(nlohmann::json::parse(r.out).contains("timings"));
}

TEST(BuiltinChain, OfAGivenSizeHasAboutThatManyVertices) {
  ProcessResult r = runSkinview({"info", "builtin:chain256:50000", "--json"});
  ASSERT_EQ(r.exitCode, 0) << r.out << r.err;
  const nlohmann::json info = nlohmann::json::parse(r.out);
  const size_t vertices = info.at("mesh").at("vertices").get<size_t>();
  EXPECT_GE(vertices, 50000u);
  EXPECT_LT(vertices, 50000u + 256u * 16u) << "at most a ring per bone more";
  EXPECT_EQ(info.at("bones").size(), 256u);
  for (const char* bad : {"builtin:chain64:0", "builtin:chain64:x", "builtin:chain64:", "builtin:chain64:16000001",
                          "builtin:chain1:5000", "builtin:chain64:99999999999999999999"}) {
    r = runSkinview({"info", bad});
    EXPECT_EQ(r.exitCode, 1) << bad;
    EXPECT_CONTAINS(r.err, std::string("'") + bad + "': no such built-in model");
    EXPECT_CONTAINS(r.err, "builtin:chainN:V with V vertices from 1 to 16000000");
  }
}

}  // namespace
