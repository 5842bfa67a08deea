// vs11 front end and back end costs: parse + validate (+ GLSL emission) of a full 128-slot
// shader, decode + validate of the same shader as bytecode, SPIR-V compilation (GLSL -> SPIR-V with glslang, plus SPIRV-Tools validation) of
// the SDK-style two-bone skinning shader, and CPU interpreter throughput (vertices per
// second) on that shader.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "vs11/assemble.hpp"
#include "vs11/bytecode.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/interpreter.hpp"
#include "vs11/spirv_backend.hpp"

namespace {

// 128 slots: 8 movs seeding r0..r7, a mix of 1-slot instructions and matrix macros with
// relative addressing, masks and swizzles, then the oPos / oD0 / oT0 writes.
std::string shader128() {
  std::string s =
      "vs_1_1\n"
      "dcl_position v0\n"
      "dcl_normal v3\n"
      "dcl_texcoord v7\n"
      "def c0, 0, 1, 0.5, 765.01\n";
  uint32_t slots = 0;
  for (int r = 0; r < 8; ++r, ++slots) s += "mov r" + std::to_string(r) + ", v" + (r % 2 ? "3" : "0") + "\n";
  s += "mov a0.x, v7.x\n";
  ++slots;
  for (int i = 0; slots < 125; ++i) {
    const std::string d = "r" + std::to_string(i % 8), a = "r" + std::to_string((i + 3) % 8);
    const std::string c = "c" + std::to_string(1 + i % 80);
    switch (i % 8) {
      case 0: s += "mad " + d + ", " + a + ", " + c + ", v0\n"; ++slots; break;
      case 1: s += "dp4 " + d + ".x, " + a + ", " + c + ".wzyx\n"; ++slots; break;
      case 2: s += "mul " + d + ".xyz, " + a + ".yzx, -" + c + "\n"; ++slots; break;
      case 3: s += "m4x3 " + d + ".xyz, " + a + ", c[a0.x + " + std::to_string(9 + i % 60) + "]\n"; slots += 3; break;
      case 4: s += "max " + d + ", " + a + ", c0.x\n"; ++slots; break;
      case 5: s += "rsq " + d + ".w, " + a + ".w\n"; ++slots; break;
      case 6: s += "add " + d + ", " + a + ", -v3.xyzz\n"; ++slots; break;
      default: s += "slt " + d + ", " + a + ", " + c + "\n"; ++slots; break;
    }
  }
  while (slots < 125) {
    s += "add r0, r0, c1\n";
    ++slots;
  }
  s += "mov oPos, r0\nmov oD0, r1\nmov oT0, r2\n";
  return s;
}

std::string readSkinShader() {
  std::ifstream in(std::filesystem::path(SKINVIEW_SOURCE_DIR) / "tests/vs11/data/skin2_dx9.vsh");
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void BM_Vs11Parse128Slots(benchmark::State& state) {
  const std::string source = shader128();
  vs11::CompileResult check = vs11::compile(source);
  if (!check.ok() || check.program.slotCount != 128) {
    state.SkipWithError(("the 128-slot shader does not compile to 128 slots: " + check.formatted()).c_str());
    return;
  }
  for (auto _ : state) {
    vs11::CompileResult r = vs11::compile(source);
    benchmark::DoNotOptimize(r.program.instructions.data());
  }
  state.counters["slots"] = 128;
}
BENCHMARK(BM_Vs11Parse128Slots);

void BM_Vs11ParseValidateEmitGlsl128Slots(benchmark::State& state) {
  const std::string source = shader128();
  vs11::CompileResult check = vs11::compile(source);
  if (!check.ok() || check.program.slotCount != 128) {
    state.SkipWithError(("the 128-slot shader does not compile to 128 slots: " + check.formatted()).c_str());
    return;
  }
  size_t bytes = 0;
  for (auto _ : state) {
    vs11::CompileResult r = vs11::compile(source);
    vs11::GlslResult g = vs11::emitGlsl(r.program);
    bytes = g.source.size();
    benchmark::DoNotOptimize(g.source.data());
  }
  state.counters["glsl_bytes"] = static_cast<double>(bytes);
}
BENCHMARK(BM_Vs11ParseValidateEmitGlsl128Slots);

// Bytecode: decode + validate the same 128-slot shader from its token stream
// (target < 0.05 ms, issue 16), beside the text front end above as the baseline.
void BM_Vs11DecodeValidateBytecode128Slots(benchmark::State& state) {
  const vs11::CompileResult text = vs11::compile(shader128());
  if (!text.ok() || text.program.slotCount != 128) {
    state.SkipWithError(("the 128-slot shader does not compile to 128 slots: " + text.formatted()).c_str());
    return;
  }
  const std::vector<uint32_t> tokens = vs11::encodeBytecode(text.program);
  for (auto _ : state) {
    vs11::DecodeResult r = vs11::decodeBytecode(tokens);
    if (!r.ok()) state.SkipWithError(r.compiled.formatted().c_str());
    benchmark::DoNotOptimize(r.compiled.program.instructions.data());
  }
  state.counters["dwords"] = static_cast<double>(tokens.size());
  state.counters["slots"] = 128;
}
BENCHMARK(BM_Vs11DecodeValidateBytecode128Slots)->Unit(benchmark::kMicrosecond);

void BM_Vs11EmitSpirvSkinning(benchmark::State& state) {
  vs11::CompileResult compiled = vs11::compile(readSkinShader());
  if (!compiled.ok()) {
    state.SkipWithError(("skin2_dx9.vsh: " + compiled.formatted()).c_str());
    return;
  }
  vs11::GlslOptions options;
  options.captureBinding = 1;  // as the GPU tests compile it
  for (auto _ : state) {
    vs11::SpirvResult r = vs11::emitSpirv(compiled.program, options);
    if (!r.ok()) {
      state.SkipWithError(r.error.c_str());
      return;
    }
    benchmark::DoNotOptimize(r.words.data());
  }
}
BENCHMARK(BM_Vs11EmitSpirvSkinning)->Unit(benchmark::kMillisecond);

void BM_Vs11InterpreterSkinning(benchmark::State& state) {
  vs11::CompileResult compiled = vs11::compile(readSkinShader());
  if (!compiled.ok()) {
    state.SkipWithError(("skin2_dx9.vsh: " + compiled.formatted()).c_str());
    return;
  }
  const size_t vertices = static_cast<size_t>(state.range(0));
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f), w(0.0f, 1.0f);
  std::uniform_int_distribution<int> bone(0, 27);  // 3 registers per bone from c9 in a 96-register file
  auto k = [&] { return static_cast<float>(bone(rng)) / 255.0f; };
  std::vector<vs11::Vec4> inputs(vertices * vs11::kInputRegisters, vs11::Vec4{0, 0, 0, 1});
  for (size_t v = 0; v < vertices; ++v) {
    vs11::Vec4* r = inputs.data() + v * vs11::kInputRegisters;
    r[0] = {u(rng), u(rng), u(rng), 1.0f};
    r[1] = {w(rng), w(rng), w(rng), w(rng)};
    r[2] = {k(), k(), k(), k()};
    r[3] = {u(rng), u(rng), u(rng), 0.0f};
    r[7] = {w(rng), w(rng), 0.0f, 1.0f};
  }
  std::vector<vs11::Vec4> constants(vs11::kDefaultConstants);
  for (vs11::Vec4& c : constants) c = {u(rng), u(rng), u(rng), u(rng)};
  std::vector<vs11::VertexOutputs> outputs(vertices);
  for (auto _ : state) {
    vs11::runVertices(compiled.program, inputs, constants, outputs);
    benchmark::DoNotOptimize(outputs.data());
  }
  state.SetItemsProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(vertices));
}
BENCHMARK(BM_Vs11InterpreterSkinning)->Arg(65536)->Unit(benchmark::kMillisecond);

}  // namespace
