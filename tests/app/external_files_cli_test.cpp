// --allow-external-files, run as a user would: a glTF whose buffer lies
// outside its folder ("../outside/buf.bin") is refused by every command that
// loads a model, with the message naming the file, the element, the URI and
// the option; the option (after the command word, or before it as a global
// option) lets it load; --help shows it.
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/cli_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::runSkinview;
using skinview::testing::skinviewPath;

namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

constexpr const char* kRefusal =
    "doc.gltf: buffers[0].uri \"../outside/buf.bin\" is outside the model's folder; pass --allow-external-files to allow it";

// <dir>/model/doc.gltf: a triangle sliding along x for 1 s, its buffer in
// <dir>/outside/buf.bin. Returns the .gltf's path.
std::string writeEscapingModel(const std::string& name) {
  const fs::path dir = freshOutputDir("external-files-" + name);
  fs::create_directories(dir / "model");
  fs::create_directories(dir / "outside");
  const std::vector<float> floats = {0, 0, 0, 1, 0, 0, 0, 1, 0,  // positions
                                     0, 1,                       // times
                                     0, 0, 0, 1, 0, 0};          // translations
  {
    std::ofstream bin(dir / "outside" / "buf.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(floats.data()), static_cast<std::streamsize>(floats.size() * sizeof(float)));
  }
  const Json doc = {
      {"asset", {{"version", "2.0"}}},
      {"buffers", Json::array({{{"uri", "../outside/buf.bin"}, {"byteLength", floats.size() * sizeof(float)}}})},
      {"bufferViews", Json::array({{{"buffer", 0}, {"byteOffset", 0}, {"byteLength", 36}},
                                   {{"buffer", 0}, {"byteOffset", 36}, {"byteLength", 8}},
                                   {{"buffer", 0}, {"byteOffset", 44}, {"byteLength", 24}}})},
      {"accessors", Json::array({{{"bufferView", 0}, {"componentType", 5126}, {"count", 3}, {"type", "VEC3"},
                                  {"min", {0, 0, 0}}, {"max", {1, 1, 0}}},
                                 {{"bufferView", 1}, {"componentType", 5126}, {"count", 2}, {"type", "SCALAR"},
                                  {"min", {0}}, {"max", {1}}},
                                 {{"bufferView", 2}, {"componentType", 5126}, {"count", 2}, {"type", "VEC3"}}})},
      {"meshes", Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", 0}}}}})}}})},
      {"nodes", Json::array({{{"name", "triangle"}, {"mesh", 0}}})},
      {"scenes", Json::array({{{"nodes", {0}}}})},
      {"animations", Json::array({{{"name", "slide"},
                                   {"channels", Json::array({{{"sampler", 0}, {"target", {{"node", 0}, {"path", "translation"}}}}})},
                                   {"samplers", Json::array({{{"input", 1}, {"output", 2}}})}}})}};
  const fs::path gltf = dir / "model" / "doc.gltf";
  std::ofstream(gltf) << doc.dump(1);
  return gltf.string();
}

TEST(ExternalFilesCli, InfoRefusesTheEscapeAndTheOptionAllowsIt) {
  const std::string model = writeEscapingModel("info");
  const ProcessResult refused = runSkinview({"info", model});
  EXPECT_EQ(refused.exitCode, 1) << refused.err;
  EXPECT_CONTAINS(refused.err, kRefusal);
  const ProcessResult allowed = runSkinview({"info", model, "--allow-external-files"});
  ASSERT_EQ(allowed.exitCode, 0) << allowed.err;
  EXPECT_CONTAINS(allowed.out, "vertices: 3");
}

TEST(ExternalFilesCli, TheGlobalOptionBeforeTheCommandAllowsIt) {
  const std::string model = writeEscapingModel("global");
  const ProcessResult allowed =
      runProcess({skinviewPath(), "--allow-external-files", "--validation", "info", model});
  ASSERT_EQ(allowed.exitCode, 0) << allowed.err;
  EXPECT_CONTAINS(allowed.out, "vertices: 3");
}

TEST(ExternalFilesCli, RenderRefusesTheEscapeAndTheOptionAllowsIt) {
  const std::string model = writeEscapingModel("render");
  const std::string out = fs::path(model).parent_path().parent_path().string() + "/frame.png";
  const ProcessResult refused = runSkinview({"render", model, "--size", "32x24", "--out", out});
  EXPECT_EQ(refused.exitCode, 1) << refused.err;
  EXPECT_CONTAINS(refused.err, kRefusal);
  EXPECT_FALSE(fs::exists(out));
  const ProcessResult allowed =
      runSkinview({"render", model, "--allow-external-files", "--size", "32x24", "--out", out});
  ASSERT_EQ(allowed.exitCode, 0) << allowed.err;
  EXPECT_TRUE(fs::exists(out));
}

TEST(ExternalFilesCli, PoseRefusesTheEscapeAndTheOptionAllowsIt) {
  const std::string model = writeEscapingModel("pose");
  const std::string out = fs::path(model).parent_path().parent_path().string() + "/pose.obj";
  const ProcessResult refused = runSkinview({"pose", model, "--time", "0.5", "--out", out});
  EXPECT_EQ(refused.exitCode, 1) << refused.err;
  EXPECT_CONTAINS(refused.err, kRefusal);
  const ProcessResult allowed = runSkinview({"pose", model, "--allow-external-files", "--time", "0.5", "--out", out});
  ASSERT_EQ(allowed.exitCode, 0) << allowed.err;
  std::ifstream obj(out);
  std::string first;
  std::getline(obj, first);
  EXPECT_FALSE(first.empty()) << "pose wrote an OBJ";
}

TEST(ExternalFilesCli, CompareRefusesTheEscapeAndTheOptionAllowsIt) {
  const std::string model = writeEscapingModel("compare");
  const ProcessResult refused = runSkinview({"compare", model, "--time", "0.5", "--no-images"});
  EXPECT_EQ(refused.exitCode, 1) << refused.err;
  EXPECT_CONTAINS(refused.err, kRefusal);
  const ProcessResult allowed = runSkinview({"compare", model, "--allow-external-files", "--time", "0.5", "--no-images"});
  EXPECT_EQ(allowed.err.find("outside the model's folder"), std::string::npos) << allowed.err;
  EXPECT_EQ(allowed.exitCode, 0) << allowed.err;
}

// export-native cannot hold a glTF's palette, so it fails either way; with the
// option it fails for that reason, past the load.
TEST(ExternalFilesCli, ExportNativeRefusesTheEscapeAndTheOptionGetsPastTheLoad) {
  const std::string model = writeEscapingModel("export");
  const std::string out = fs::path(model).parent_path().parent_path().string() + "/doc.skv.json";
  const ProcessResult refused = runSkinview({"export-native", model, "--out", out});
  EXPECT_EQ(refused.exitCode, 1) << refused.err;
  EXPECT_CONTAINS(refused.err, kRefusal);
  const ProcessResult allowed = runSkinview({"export-native", model, "--allow-external-files", "--out", out});
  EXPECT_EQ(allowed.err.find("outside the model's folder"), std::string::npos) << allowed.err;
}

TEST(ExternalFilesCli, HelpShowsTheOption) {
  const ProcessResult top = runSkinview({"--help"});
  ASSERT_EQ(top.exitCode, 0) << top.err;
  EXPECT_CONTAINS(top.out, "--allow-external-files");
  for (const char* command : {"render", "view", "info", "pose", "export-native", "compare"}) {
    SCOPED_TRACE(command);
    const ProcessResult r = runSkinview({command, "--help"});
    ASSERT_EQ(r.exitCode, 0) << r.err;
    EXPECT_CONTAINS(r.out, "--allow-external-files");
    EXPECT_CONTAINS(r.out, "outside the model's folder");
  }
}

}  // namespace
