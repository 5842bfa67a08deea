// Every vs_1_1 shader of the project (shaders/*.vsh) and of these tests
// (tests/vs11/data/*.vsh): the emitted GLSL equals its committed golden file
// (tests/vs11/golden/<name>.glsl; SKINVIEW_UPDATE_GOLDEN=1 rewrites them), the
// emission is deterministic, and the SPIR-V passes spirv-val.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "vs11/assemble.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/spirv_backend.hpp"

namespace fs = std::filesystem;

namespace {

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool updateRequested() {
  const char* v = std::getenv("SKINVIEW_UPDATE_GOLDEN");
  return v != nullptr && (std::string(v) == "1" || std::string(v) == "true" || std::string(v) == "yes");
}

std::vector<fs::path> projectShaders() {
  std::vector<fs::path> files;
  for (const char* folder : {"shaders", "tests/vs11/data"}) {
    const fs::path dir = fs::path(SKINVIEW_SOURCE_DIR) / folder;
    if (!fs::exists(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir)) {
      if (entry.path().extension() == ".vsh") files.push_back(entry.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

}  // namespace

TEST(GoldenGlsl, EveryProjectShaderMatchesItsGoldenAndValidates) {
  const std::vector<fs::path> shaders = projectShaders();
  ASSERT_GE(shaders.size(), 3u) << "the test shaders are missing";
  const fs::path goldenDir = fs::path(SKINVIEW_SOURCE_DIR) / "tests/vs11/golden";
  const fs::path outDir = fs::path(SKINVIEW_TEST_OUTPUT_DIR) / "golden-glsl";
  fs::create_directories(outDir);
  for (const fs::path& shader : shaders) {
    SCOPED_TRACE(shader.string());
    vs11::CompileOptions options;
    options.fileName = shader.string();
    vs11::CompileResult compiled = vs11::compile(readFile(shader), options);
    ASSERT_TRUE(compiled.ok()) << compiled.formatted();
    const vs11::GlslResult glsl = vs11::emitGlsl(compiled.program);
    ASSERT_TRUE(glsl.error.empty()) << glsl.error;
    EXPECT_EQ(vs11::emitGlsl(compiled.program).source, glsl.source) << "emission is not deterministic";

    const fs::path golden = goldenDir / (shader.stem().string() + ".glsl");
    if (updateRequested()) {
      std::ofstream(golden, std::ios::binary) << glsl.source;
    } else {
      ASSERT_TRUE(fs::exists(golden)) << "no golden " << golden << ": run scripts/update-goldens (or SKINVIEW_UPDATE_GOLDEN=1)";
      const fs::path actual = outDir / (shader.stem().string() + ".actual.glsl");
      if (readFile(golden) != glsl.source) {
        std::ofstream(actual, std::ios::binary) << glsl.source;
        ADD_FAILURE() << "GLSL differs from " << golden << "; actual written to " << actual << " (diff -u them)";
      }
    }

    // spirv-val, the SPIRV-Tools validator, on the emitted module.
    const vs11::SpirvResult spirv = vs11::emitSpirv(compiled.program);
    ASSERT_TRUE(spirv.ok()) << spirv.error;
    const fs::path spv = outDir / (shader.stem().string() + ".spv");
    std::ofstream(spv, std::ios::binary)
        .write(reinterpret_cast<const char*>(spirv.words.data()), static_cast<std::streamsize>(spirv.words.size() * 4));
    const std::string command = std::string(SKINVIEW_SPIRV_VAL) + " --target-env vulkan1.1 '" + spv.string() + "'";
    EXPECT_EQ(std::system(command.c_str()), 0) << command;
  }
}
