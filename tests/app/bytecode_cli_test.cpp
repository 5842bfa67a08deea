// vs_1_1 bytecode from the command line (docs/vs11.md, "Bytecode"): `shader
// assemble` and `shader disasm`, every shader command reading a .vso or a C
// DWORD array in place of text with the same results, on the CPU and the GPU,
// a DX8 declaration driving a shader without a binding file, and the
// pictures and compare verdicts of a skinning shader as bytecode.
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "tests/app/cli_checks.hpp"
#include "tests/app/png_checks.hpp"
#include "tests/support/run_process.hpp"

using skinview::testing::freshOutputDir;
using skinview::testing::ourShader;
using skinview::testing::ProcessResult;
using skinview::testing::runSkinview;
using skinview::testing::samePicture;
using skinview::testing::sharedModel;

namespace {

std::string readText(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `shader assemble FILE -o OUT EXTRA...`, which must succeed.
std::string assemble(const std::string& file, const std::string& out, std::vector<std::string> extra = {}) {
  std::vector<std::string> args = {"shader", "assemble", file, "-o", out};
  args.insert(args.end(), extra.begin(), extra.end());
  const ProcessResult r = runSkinview(args);
  EXPECT_EQ(r.exitCode, 0) << r.out << r.err;
  EXPECT_CONTAINS(r.out, "wrote " + out);
  return out;
}

const std::vector<std::string> kSkinInputs = {
    "--const", "c0=0,1,0.5,765.01", "--const", "c1=1,0,0,0", "--const", "c2=0,1,0,0", "--const", "c3=0,0,1,0",
    "--const", "c4=0,0,0,1", "--const", "c5=0,0.6,0.8,0", "--const", "c6=0.8,0.7,0.6,0", "--const", "c7=0.1,0.1,0.1,1",
    "--const", "c9=1,0,0,0.5", "--const", "c10=0,1,0,0", "--const", "c11=0,0,1,0",
    "--const", "c12=0,-1,0,0", "--const", "c13=1,0,0,0", "--const", "c14=0,0,1,2",
    "--input", "v0=1,2,3,1", "--input", "v1=0.75,0.25,0,0", "--input", "v2=0,0.00392157,0,0",
    "--input", "v3=0,0,1,0", "--input", "v7=0.1,0.2,0,0"};

nlohmann::json runJson(const std::string& file, const std::string& backend) {
  std::vector<std::string> args = {"shader", "run", file, "--backend", backend};
  args.insert(args.end(), kSkinInputs.begin(), kSkinInputs.end());
  const ProcessResult r = runSkinview(args);
  EXPECT_EQ(r.exitCode, 0) << file << " " << backend << "\n" << r.err;
  return nlohmann::json::parse(r.out, nullptr, false);
}

TEST(BytecodeCli, AssembledShaderRunsLikeItsTextOnTheCpuAndTheGpu) {
  const std::string dir = freshOutputDir("bytecode_run");
  const std::string text = ourShader("skin4_dx8.vsh");
  const std::string vso = assemble(text, dir + "/skin4.vso");
  const std::string array = assemble(text, dir + "/skin4.h", {"--format", "c-array", "--name", "g_skin4"});
  EXPECT_CONTAINS(readText(array), "const unsigned long g_skin4[] = {");
  const nlohmann::json reference = runJson(text, "cpu");
  ASSERT_FALSE(reference.is_discarded());
  for (const std::string& file : {vso, array}) {
    for (const char* backend : {"cpu", "gpu"}) {
      const nlohmann::json j = runJson(file, backend);
      // The very same program: bit-identical on the CPU, and the GPU within
      // float rounding of the interpreter (tests/gpu/differential_test.cpp).
      if (std::string(backend) == "cpu") {
        EXPECT_EQ(j, reference) << file;
      } else {
        EXPECT_EQ(j, runJson(text, "gpu")) << file;
      }
    }
  }
}

TEST(BytecodeCli, DisassemblyAssemblesToTheSameBytes) {
  const std::string dir = freshOutputDir("bytecode_disasm");
  for (const std::string& text : {ourShader("skin4_dx9.vsh"), ourShader("skin2_dx8.vsh"),
                                  std::string(SKINVIEW_SOURCE_DIR) + "/tests/app/data/compare/sdk_skinmesh4.vsh"}) {
    const std::string name = std::filesystem::path(text).stem().string();
    const std::string vso = assemble(text, dir + "/" + name + ".vso");
    const ProcessResult d = runSkinview({"shader", "disasm", vso, "--offsets"});
    ASSERT_EQ(d.exitCode, 0) << d.err;
    EXPECT_CONTAINS(d.out, "; DWORD ");
    const ProcessResult plain = runSkinview({"shader", "disasm", vso, "-o", dir + "/" + name + ".dis.vsh"});
    ASSERT_EQ(plain.exitCode, 0) << plain.err;
    const std::string again = assemble(dir + "/" + name + ".dis.vsh", dir + "/" + name + ".2.vso");
    EXPECT_EQ(readText(again), readText(vso)) << name;
    // The disassembly is the text's program: the same SPIR-V (the GLSL differs only in
    // its comments, which quote the source lines).
    const std::string spvText = dir + "/" + name + ".text.spv", spvDis = dir + "/" + name + ".dis.spv";
    EXPECT_EQ(runSkinview({"shader", "spirv", text, "-o", spvText}).exitCode, 0);
    EXPECT_EQ(runSkinview({"shader", "spirv", dir + "/" + name + ".dis.vsh", "-o", spvDis}).exitCode, 0);
    EXPECT_EQ(readText(spvText), readText(spvDis)) << name;
    EXPECT_FALSE(readText(spvText).empty());
  }
}

TEST(BytecodeCli, EveryCommandTakesBytecodeAndGivesTheTextsResults) {
  const std::string dir = freshOutputDir("bytecode_commands");
  const std::string model = sharedModel("CesiumMan/CesiumMan.gltf");
  const std::string vso = assemble(ourShader("skin4_dx8.vsh"), dir + "/skin4.vso");
  // render: the same picture as the text shader.
  for (const std::string& shader : {vso, ourShader("skin4_dx8.vsh")}) {
    const std::string out = dir + "/" + std::filesystem::path(shader).extension().string().substr(1) + ".png";
    const ProcessResult r = runSkinview({"render", model, "--shader", shader, "--time", "1", "--size", "320x240", "--out", out});
    EXPECT_EQ(r.exitCode, 0) << r.err;
  }
  EXPECT_TRUE(samePicture(dir + "/vso.png", dir + "/vsh.png"));
  // compare and info.
  const ProcessResult cmp = runSkinview({"compare", model, "--shader", vso});
  EXPECT_EQ(cmp.exitCode, 0) << cmp.out << cmp.err;
  EXPECT_CONTAINS(cmp.out, "PASS: 61 of 61 frames");
  const ProcessResult info = runSkinview({"info", model, "--shader", vso});
  EXPECT_EQ(info.exitCode, 0) << info.err;
  EXPECT_CONTAINS(info.out, "batches: 1");
  // check and spirv, and the forced form.
  EXPECT_EQ(runSkinview({"shader", "check", vso}).exitCode, 0);
  EXPECT_EQ(runSkinview({"shader", "spirv", vso, "-o", dir + "/x.spv", "--format", "bytecode"}).exitCode, 0);
  const ProcessResult asText = runSkinview({"shader", "check", vso, "--format", "text"});
  EXPECT_EQ(asText.exitCode, 1);
  EXPECT_CONTAINS(asText.out, "skin4.vso:1:");
  // Without annotations the .vso has no interface: a clear error, and a binding file fixes it.
  const std::string bare = assemble(ourShader("skin4_dx8.vsh"), dir + "/bare.vso", {"--no-annotations"});
  const ProcessResult none = runSkinview({"render", model, "--shader", bare, "--out", dir + "/none.png"});
  EXPECT_EQ(none.exitCode, 1);
  EXPECT_CONTAINS(none.err, "bare.vso: the shader has no interface annotations");
  EXPECT_FALSE(std::filesystem::exists(dir + "/none.png"));
}

TEST(BytecodeCli, ADx8DeclarationGivesTheIndexFormatAndTheConstants) {
  const std::string dir = freshOutputDir("bytecode_declaration");
  const std::string model = sharedModel("CesiumMan/CesiumMan.gltf");
  const std::string bare = assemble(ourShader("skin4_dx8.vsh"), dir + "/skin4.vso", {"--no-annotations"});
  // The interface without the index format or the c0 literal: the declaration carries both,
  // as a DX8 application passed them to CreateVertexShader. As a C array:
  // D3DVSD_STREAM(0), REG(v0, FLOAT3), REG(v1, FLOAT3), REG(v2, D3DCOLOR), REG(v3, FLOAT3),
  // REG(v7, FLOAT2), D3DVSD_CONST(0, 1) 0, 1, 0.5, 765.01, D3DVSD_END().
  std::ofstream(dir + "/skin4.decl.h") << "// D3DVSD tokens of skin4_dx8.vsh\n"
                                          "DWORD decl[] = {\n"
                                          "  0x20000000, 0x40020000, 0x40020001, 0x40040002, 0x40020003, 0x40010007,\n"
                                          "  0x82000000, 0x00000000, 0x3f800000, 0x3f000000, 0x443f40a4,\n"
                                          "  0xffffffff,\n};\n";
  std::ofstream(dir + "/skin4.binding") << "input position v0\ninput weights v1\ninput indices v2\ninput normal v3\n"
                                           "input texcoord v7\ninfluences 4\npalette c9 rows=3 space=world\n"
                                           "viewprojection c1 layout=rows\nlight-direction c5\ndiffuse c6\nambient c7\n";
  const ProcessResult with = runSkinview({"compare", model, "--shader", bare, "--binding", dir + "/skin4.binding",
                                          "--declaration", dir + "/skin4.decl.h", "--fps", "5"});
  EXPECT_EQ(with.exitCode, 0) << with.out << with.err;
  // Without it the indices are taken as UBYTE4 and c0 is 0: compare says it is wrong.
  const ProcessResult without =
      runSkinview({"compare", model, "--shader", bare, "--binding", dir + "/skin4.binding", "--fps", "5"});
  EXPECT_EQ(without.exitCode, 1) << without.out;
  // shader run preloads the declaration's constants (--const wins over them).
  const ProcessResult run = runSkinview({"shader", "run", bare, "--declaration", dir + "/skin4.decl.h", "--input",
                                         "v2=0,0,0,0", "--input", "v1=1,0,0,0"});
  EXPECT_EQ(run.exitCode, 0) << run.err;
  // A DX9 stream (with dcl) given a declaration is refused: DX8 streams have none.
  const std::string dx9 = assemble(ourShader("skin4_dx9.vsh"), dir + "/dx9.vso");
  const ProcessResult refused = runSkinview({"shader", "check", dx9, "--declaration", dir + "/skin4.decl.h"});
  EXPECT_EQ(refused.exitCode, 1);
  EXPECT_CONTAINS(refused.out, "a dcl token in a DX8 stream");
}

}  // namespace
