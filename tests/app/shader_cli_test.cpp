// skinview shader check|glsl|spirv|run, run as a user would (every run with --validation).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tests/app/cli_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ProcessResult;
using skinview::testing::runProcess;
using skinview::testing::runSkinview;
using skinview::testing::skinviewPath;

namespace {

const std::string kSkin = std::string(SKINVIEW_SOURCE_DIR) + "/tests/vs11/data/skin2_dx9.vsh";

std::string write(const std::string& dir, const std::string& name, const std::string& text) {
  const std::string path = dir + "/" + name;
  std::ofstream(path, std::ios::binary) << text;
  return path;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// Writes oPos, oD1, oT0 (partially), oFog; a def constant and two input registers.
const char* kSmall =
    "vs_1_1\n"
    "dcl_position v0\n"
    "dcl_texcoord v7\n"
    "def c10, 0.5, 2, 0, 1\n"
    "mul r0, v0, c4\n"
    "add oPos, r0, c5\n"
    "mov oT0.xy, v7\n"
    "mul oD1, v0, c10.y\n"
    "rcp oFog, v0.x\n";

// Every number of `a` equals `b`'s within 1e-6 (relative above 1), same keys.
void expectSameJson(const nlohmann::json& a, const nlohmann::json& b, const std::string& path = "") {
  if (a.is_number() && b.is_number()) {
    const double x = a.get<double>(), y = b.get<double>();
    EXPECT_LE(std::abs(x - y), 1e-6 * std::max(1.0, std::abs(y))) << path << ": " << x << " vs " << y;
    return;
  }
  ASSERT_EQ(a.type(), b.type()) << path << ": " << a.dump() << " vs " << b.dump();
  if (a.is_array()) {
    ASSERT_EQ(a.size(), b.size()) << path;
    for (size_t i = 0; i < a.size(); ++i) expectSameJson(a[i], b[i], path + "/" + std::to_string(i));
  } else if (a.is_object()) {
    ASSERT_EQ(a.size(), b.size()) << path << ": " << a.dump() << " vs " << b.dump();
    for (const auto& [key, value] : a.items()) {
      ASSERT_TRUE(b.contains(key)) << path << "/" << key;
      expectSameJson(value, b[key], path + "/" + key);
    }
  } else {
    EXPECT_EQ(a, b) << path;
  }
}

nlohmann::json parse(const ProcessResult& r) {
  nlohmann::json j = nlohmann::json::parse(r.out, nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << "not JSON:\n" << r.out;
  return j;
}

}  // namespace

TEST(ShaderCli, CheckAcceptsAGoodShaderAndPrintsWarnings) {
  ProcessResult good = runSkinview({"shader", "check", kSkin});
  EXPECT_EQ(good.exitCode, 0) << good.out << good.err;
  const std::string dir = freshOutputDir("shader-check-warn");
  const std::string warn = write(dir, "warn.vsh", "vs_1_1\ndcl_position v0\nrcp r0, v0\nmov oPos, r0\n");
  ProcessResult r = runSkinview({"shader", "check", warn});
  EXPECT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, "warn.vsh:3:9: warning:");
  EXPECT_CONTAINS(r.out, "rcp r0, v0");
}

TEST(ShaderCli, CheckReportsErrorsWithLineColumnAndCaret) {
  const std::string dir = freshOutputDir("shader-check-bad");
  const std::string bad = write(dir, "bad.vsh", "vs_1_1\ndcl_position v0\nmov oPos, r13\n");
  ProcessResult r = runSkinview({"shader", "check", bad});
  EXPECT_EQ(r.exitCode, 1);
  EXPECT_CONTAINS(r.out, "bad.vsh:3:11: error:");
  EXPECT_CONTAINS(r.out, "r13");
  EXPECT_CONTAINS(r.out, "\n            ^");
}

TEST(ShaderCli, CheckHonoursDefinesAndIncludePaths) {
  const std::string dir = freshOutputDir("shader-check-pp");
  write(dir, "inc.h", "#define OUTREG oPos\n");
  const std::string src = write(dir, "pp.vsh",
                                "vs_1_1\n#include \"inc.h\"\ndcl_position v0\n#ifdef GOOD\nmov OUTREG, v0\n#else\n"
                                "mov oPos, r99\n#endif\n");
  ProcessResult ok = runSkinview({"shader", "check", "-D", "GOOD", "-I", dir, src});
  EXPECT_EQ(ok.exitCode, 0) << ok.out << ok.err;
  ProcessResult bad = runSkinview({"shader", "check", "-I", dir, src});
  EXPECT_EQ(bad.exitCode, 1);
  EXPECT_CONTAINS(bad.out, "pp.vsh:7:");
}

TEST(ShaderCli, GlslToStandardOutputAndToAFile) {
  ProcessResult r = runSkinview({"shader", "glsl", kSkin});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  for (const char* word : {"#version 450", "gl_Position", "inversesqrt", "uniform Vs11Constants"})
    EXPECT_CONTAINS(r.out, word);
  const std::string out = freshOutputDir("shader-glsl") + "/sub/skin.vert";
  ProcessResult f = runSkinview({"shader", "glsl", kSkin, "-o", out});
  ASSERT_EQ(f.exitCode, 0) << f.err;
  EXPECT_EQ(f.out, "");
  EXPECT_EQ(slurp(out), r.out);
}

TEST(ShaderCli, GlslHonoursDeclOverrides) {
  const std::string dir = freshOutputDir("shader-glsl-decl");
  const std::string src = write(dir, "dx8.vsh", "vs.1.1\nmov oPos, v0\nmov oT0, v3\n");
  ProcessResult plain = runSkinview({"shader", "glsl", src});
  ASSERT_EQ(plain.exitCode, 0) << plain.err;
  EXPECT_CONTAINS(plain.out, "layout(location = 3) in vec4 v3");
  ProcessResult r = runSkinview({"shader", "glsl", src, "--decl", "v3=texcoord0"});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  EXPECT_CONTAINS(r.out, "layout(location = 7) in vec4 v3");
}

TEST(ShaderCli, SpirvWritesAModule) {
  const std::string out = freshOutputDir("shader-spirv") + "/skin.spv";
  ProcessResult r = runSkinview({"shader", "spirv", kSkin, "-o", out});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  const std::string bytes = slurp(out);
  ASSERT_GE(bytes.size(), 20u);
  EXPECT_EQ(bytes.size() % 4, 0u);
  uint32_t magic = 0;
  for (int i = 3; i >= 0; --i) magic = (magic << 8) | static_cast<unsigned char>(bytes[static_cast<size_t>(i)]);
  EXPECT_EQ(magic, 0x07230203u);
  ProcessResult noOut = runSkinview({"shader", "spirv", kSkin});
  EXPECT_EQ(noOut.exitCode, 2);
}

TEST(ShaderCli, RunOnCpuAndGpuAgree) {
  const std::string src = write(freshOutputDir("shader-run"), "small.vsh", kSmall);
  const std::vector<std::string> values = {"--const", "c4=1,2,3,4",        "--const", "c5=0.1,0.2,0.3,0.4",
                                           "--input", "v0=3,-2,0.5,1",     "--input", "v7=0.25,0.5,7,9"};
  std::vector<std::string> cpuArgs = {"shader", "run", src, "--backend", "cpu"};
  cpuArgs.insert(cpuArgs.end(), values.begin(), values.end());
  std::vector<std::string> gpuArgs = cpuArgs;
  gpuArgs[4] = "gpu";
  ProcessResult cpu = runSkinview(cpuArgs);
  ProcessResult gpu = runSkinview(gpuArgs);
  ASSERT_EQ(cpu.exitCode, 0) << cpu.err;
  ASSERT_EQ(gpu.exitCode, 0) << gpu.err;
  const nlohmann::json c = parse(cpu), g = parse(gpu);
  ASSERT_TRUE(c.is_object());
  // oPos = v0 * c4 + c5; oD0 unwritten (default); oD1 = v0 * 2 = (6, -4, 1, 2) saturated as the
  // rasterizer receives it; oT0.xy from v7, .zw default; oFog scalar.
  nlohmann::json expected = {{"colors", "saturated"}, {"oPos", {3.1, -3.8, 1.8, 4.4}}, {"oD0", {1, 1, 1, 1}},
                             {"oD1", {1, 0, 1, 1}},   {"oT0", {0.25, 0.5, 0, 1}},      {"oFog", 1.0 / 3.0}};
  expectSameJson(c, expected);
  expectSameJson(g, c);
  EXPECT_TRUE(c["oFog"].is_number());
  // --raw: the register values, and the JSON says so.
  for (std::vector<std::string> args : {cpuArgs, gpuArgs}) {
    args.push_back("--raw");
    ProcessResult raw = runSkinview(args);
    ASSERT_EQ(raw.exitCode, 0) << raw.err;
    expected["colors"] = "raw";
    expected["oD1"] = {6, -4, 1, 2};
    expectSameJson(parse(raw), expected);
  }
}

TEST(ShaderCli, RunDefaultsUnsetInputsAndConstants) {
  const std::string src = write(freshOutputDir("shader-run-defaults"), "small.vsh", kSmall);
  ProcessResult r = runSkinview({"shader", "run", src});
  ASSERT_EQ(r.exitCode, 0) << r.err;
  // v0 = (0,0,0,1), c4 = c5 = 0: oPos 0; rcp(0) = FLT_MAX.
  expectSameJson(parse(r), {{"colors", "saturated"}, {"oPos", {0, 0, 0, 0}}, {"oD0", {1, 1, 1, 1}},
                            {"oD1", {0, 0, 0, 1}}, {"oT0", {0, 0, 0, 1}}, {"oFog", 3.40282347e38}});
}

TEST(ShaderCli, RunSkinningShaderOnCpuAndGpu) {
  std::vector<std::string> args = {"shader", "run", kSkin, "--backend", "cpu",
                                   "--const", "c1=0,0,1,0", "--const", "c2=1,0,0,0", "--const", "c3=0,1,0,0",
                                   "--const", "c4=0,0,1,0", "--const", "c5=0,0,0,1", "--const", "c9=1,0,0,0.5",
                                   "--const", "c10=0,1,0,0", "--const", "c11=0,0,1,0",
                                   "--input", "v0=1,2,3,1", "--input", "v1=0.75,0,0,0", "--input", "v3=0,0,1,0",
                                   "--input", "v7=0.1,0.2,0,0"};
  ProcessResult cpu = runSkinview(args);
  args[4] = "gpu";
  ProcessResult gpu = runSkinview(args);
  ASSERT_EQ(cpu.exitCode, 0) << cpu.err;
  ASSERT_EQ(gpu.exitCode, 0) << gpu.err;
  expectSameJson(parse(gpu), parse(cpu));
}

TEST(ShaderCli, RunCasesGivesOneObjectPerCaseAndCpuEqualsGpu) {
  const std::string dir = freshOutputDir("shader-run-cases");
  const std::string src = write(dir, "small.vsh", kSmall);
  const std::string cases = write(dir, "cases.json",
                                  R"([{"const":{"c4":[1,2,3,4]},"input":{"v0":[1,2,3,1]}},
                                      {"input":{"v0":[3,2,3,1],"v7":[0.5,0.25,0,1]}},
                                      {"const":{"c4":[1,2,3,4]},"input":{"v0":[-1,2,3,1]}}])");
  ProcessResult cpu = runSkinview({"shader", "run", src, "--cases", cases, "--const", "c5=1,1,1,1"});
  ProcessResult gpu = runSkinview({"shader", "run", src, "--backend", "gpu", "--cases", cases, "--const", "c5=1,1,1,1"});
  ASSERT_EQ(cpu.exitCode, 0) << cpu.err;
  ASSERT_EQ(gpu.exitCode, 0) << gpu.err;
  const nlohmann::json c = parse(cpu), g = parse(gpu);
  ASSERT_TRUE(c.is_array());
  ASSERT_EQ(c.size(), 3u);
  expectSameJson(g, c);
  // Case 1 has no c4 (zero): oPos = c5, the --const value every case starts from.
  expectSameJson(c[1]["oPos"], {1, 1, 1, 1});
  expectSameJson(c[2]["oPos"], {0, 5, 10, 5});
  expectSameJson(c[1]["oT0"], {0.5, 0.25, 0, 1});
}

TEST(ShaderCli, BadInputGivesAClearMessageAndExitStatus) {
  const std::string dir = freshOutputDir("shader-bad-input");
  const std::string src = write(dir, "small.vsh", kSmall);
  struct Bad {
    std::vector<std::string> args;
    int exitCode;
    std::vector<std::string> words;
  };
  const std::string missing = dir + "/nosuch.vsh";
  const std::vector<Bad> bad = {
      {{"shader", "check", missing}, 1, {"nosuch.vsh", "no such file"}},
      {{"shader", "run", missing}, 1, {"nosuch.vsh"}},
      {{"shader", "run", src, "--const", "c4=1,2"}, 2, {"--const", "c4=1,2", "cN=x,y,z,w"}},
      {{"shader", "run", src, "--const", "c4=1,2,x,4"}, 2, {"--const", "'x'", "cN=x,y,z,w"}},
      {{"shader", "run", src, "--const", "4=1,2,3,4"}, 2, {"--const", "cN=x,y,z,w"}},
      {{"shader", "run", src, "--input", "v0:1,2,3,4"}, 2, {"--input", "vN=x,y,z,w"}},
      {{"shader", "run", src, "--const", "c300=1,2,3,4"}, 2, {"c300", "out of range", "c0..c95"}},
      {{"shader", "run", src, "--constants", "16", "--const", "c16=1,2,3,4"}, 2, {"c16", "c0..c15"}},
      {{"shader", "run", src, "--input", "v16=1,2,3,4"}, 2, {"v16", "out of range", "v0..v15"}},
      {{"shader", "run", src, "--backend", "metal"}, 2, {"--backend", "metal"}},
      {{"shader", "run", src, "--constants", "300"}, 2, {"--constants"}},
      {{"shader", "run", src, "--decl", "v2=nosuchusage"}, 2, {"--decl", "nosuchusage"}},
      {{"shader", "glsl", src, "--decl", "v99=normal"}, 2, {"--decl"}},
      {{"shader", "nosuch"}, 2, {}},
      {{"shader"}, 2, {}},
  };
  for (const Bad& b : bad) {
    ProcessResult r = runSkinview(b.args);
    std::string line;
    for (const std::string& a : b.args) line += a + " ";
    EXPECT_EQ(r.exitCode, b.exitCode) << line << "\n" << r.err;
    EXPECT_EQ(r.out, "") << line;
    for (const std::string& w : b.words) EXPECT_CONTAINS(r.err, w) << line;
  }
}

TEST(ShaderCli, MalformedCasesNameTheFileAndTheJsonPath) {
  const std::string dir = freshOutputDir("shader-bad-cases");
  const std::string src = write(dir, "small.vsh", kSmall);
  const std::vector<std::pair<std::string, std::string>> bad = {
      {"[{\"const\":{", "not valid JSON"},
      {"{\"const\":{}}", "expected an array of cases"},
      {"[{}, 3]", "/1: expected an object"},
      {"[{\"const\":{\"c4\":[1,2,\"x\",4]}}]", "/0/const/c4/2: expected a number"},
      {"[{\"const\":{\"c4\":[1,2,3]}}]", "/0/const/c4: expected an array of four numbers"},
      {"[{\"const\":{\"c300\":[1,2,3,4]}}]", "/0/const/c300: c300 is out of range"},
      {"[{\"input\":{\"v16\":[1,2,3,4]}}]", "/0/input/v16: v16 is out of range"},
      {"[{\"input\":{\"r0\":[1,2,3,4]}}]", "/0/input/r0: 'r0' is not a register name"},
      {"[{}, {\"inputs\":{}}]", "/1/inputs: unknown member"},
  };
  int n = 0;
  for (const auto& [json, message] : bad) {
    const std::string file = write(dir, "cases" + std::to_string(n++) + ".json", json);
    for (const char* backend : {"cpu", "gpu"}) {
      ProcessResult r = runSkinview({"shader", "run", src, "--backend", backend, "--cases", file});
      EXPECT_EQ(r.exitCode, 1) << json << "\n" << r.err;
      EXPECT_EQ(r.out, "") << json;
      EXPECT_CONTAINS(r.err, file);
      EXPECT_CONTAINS(r.err, message);
    }
  }
  ProcessResult missing = runSkinview({"shader", "run", src, "--cases", dir + "/nosuch.json"});
  EXPECT_EQ(missing.exitCode, 1);
  EXPECT_CONTAINS(missing.err, "nosuch.json");
}

TEST(ShaderCli, ShaderWithErrorsFailsEveryCommand) {
  const std::string dir = freshOutputDir("shader-errors");
  const std::string bad = write(dir, "bad.vsh", "vs_1_1\ndcl_position v0\nmov oPos, r13\n");
  for (const std::vector<std::string>& args :
       {std::vector<std::string>{"shader", "glsl", bad}, {"shader", "spirv", bad, "-o", dir + "/x.spv"},
        {"shader", "run", bad}, {"shader", "run", bad, "--backend", "gpu"}}) {
    ProcessResult r = runSkinview(args);
    EXPECT_EQ(r.exitCode, 1) << args[1];
    EXPECT_EQ(r.out, "") << args[1];
    EXPECT_CONTAINS(r.err, "bad.vsh:3:11: error:");
  }
}

TEST(ShaderCli, HelpDocumentsTheCommandsAndTheCaseGrouping) {
  ProcessResult top = runProcess({skinviewPath(), "--help"});
  EXPECT_EQ(top.exitCode, 0);
  EXPECT_CONTAINS(top.out, "shader");
  ProcessResult shader = runProcess({skinviewPath(), "shader", "--help"});
  EXPECT_EQ(shader.exitCode, 0);
  for (const char* word : {"check", "glsl", "spirv", "run"}) EXPECT_CONTAINS(shader.out, word);
  ProcessResult run = runProcess({skinviewPath(), "shader", "run", "--help"});
  EXPECT_EQ(run.exitCode, 0);
  for (const char* word : {"--backend", "--const", "--input", "--cases", "--decl", "--constants", "-D", "-I",
                           "grouped by identical constants", "one GPU submission"})
    EXPECT_CONTAINS(run.out, word);
}
