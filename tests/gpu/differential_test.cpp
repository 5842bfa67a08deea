// Differential test of the vs_1_1 translation: random valid programs (tests/vs11/random_program)
// run on the CPU interpreter and, translated to GLSL/SPIR-V, on lavapipe through the output
// capture buffer (as in translation_test.cpp); every output component of every vertex must
// agree within the tolerance of the program's operation class.
//
// Error measure: |gpu - cpu| / max(1, |cpu|) (absolute near zero, relative above 1). The
// generator bounds every intermediate magnitude by 64 (random_program.hpp), so rounding
// differences of a few ulp cannot be blown up by later cancellation beyond the bounds below.
// Tolerances per class (a program is in the loosest class of the operations it contains;
// makeCase limits 30% of the programs to the exact class, 20% to rcp/rsq, 20% to exp/log):
//   exact     add sub mul mad min max mov dp3 dp4 sge slt frc dst m*x* and a0 loads:
//             correctly rounded on both sides except fused mad / dot-product order on the
//             GPU: an ulp or two of an intermediate (<= 64 in magnitude): 1e-6
//   rcp/rsq   GLSL allows 2.5 ulp for 1/x and 2 ulp for inversesqrt: 4e-6
//   exp/log   GLSL exp2/log2 allow 3 + 2|x| ulp (|x| <= 4 here), then bounded ops: 2e-5
//   lit (pow) pow = exp2(w * log2(y)), error growing with |w log2 y| (up to 128 * 0.15 for
//             the clamp test): 1e-4
// Observed with the default seed: 4.8e-7, 1.2e-7, 2.2e-6 and 9.5e-7; about 97% of all output
// components are bit-identical.
//
// Discontinuities: a GPU rounding difference of one ulp can flip sge/slt, the floor inside
// frc/expp, or lit's > 0 tests when a computed value sits on the boundary. The generator
// avoids this where it is cheap (a0 and most expp/lit read exact loaded values); for the
// rest, a vertex that exceeds the tolerance in a program with such an operation is re-run on
// the interpreter with its inputs and constants perturbed by a relative 4e-6 (a few dozen
// ulp, far above the GPU's rounding differences); if a perturbation moves the failing output
// by at least half the observed difference, the vertex sits on a discontinuity and is
// skipped (counted and printed). The test fails if more than 0.5% of the vertices are
// skipped, and on any other difference.
//
// SKINVIEW_DIFF_SEED (default 20261213) and SKINVIEW_DIFF_PROGRAMS (default 1000) change the
// run; SKINVIEW_DIFF_FIRST starts at a given program index, so a reported failure reproduces
// with SKINVIEW_DIFF_SEED=<seed> SKINVIEW_DIFF_FIRST=<index> SKINVIEW_DIFF_PROGRAMS=1.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstring>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <future>
#include <cstddef>
#include <limits>
#include <random>
#include <span>
#include <string>
#include <vector>

#include "engine/render/vertex_capture.hpp"
#include "tests/support/gpu_test_context.hpp"
#include "tests/vs11/random_program.hpp"
#include "vs11/assemble.hpp"
#include "vs11/bytecode.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/input_mapping.hpp"
#include "vs11/interpreter.hpp"
#include "vs11/spirv_backend.hpp"

using namespace skinview;
using vs11::testing::OpClass;

namespace {

constexpr uint64_t kDefaultSeed = 20261213;
constexpr uint64_t kDefaultPrograms = 1000;
constexpr uint32_t kVertices = 16;  // per program: one pipeline, one captureVertices call
constexpr double kTolerance[vs11::testing::kOpClasses] = {1e-6, 4e-6, 2e-5, 1e-4};
constexpr double kMaxSkippedFraction = 0.005;
constexpr float kPerturbation = 4e-6f;
constexpr int kPerturbationRuns = 16;

uint64_t envNumber(const char* name, uint64_t fallback) {
  const char* s = std::getenv(name);
  if (s == nullptr || *s == '\0') return fallback;
  return std::strtoull(s, nullptr, 0);
}

// |gpu - cpu| / max(1, |cpu|); equal non-finite values (inf, NaN) count as equal.
double difference(float gpu, float cpu) {
  if (gpu == cpu || (std::isnan(gpu) && std::isnan(cpu))) return 0.0;
  if (!std::isfinite(gpu) || !std::isfinite(cpu)) return std::numeric_limits<double>::infinity();
  const double c = static_cast<double>(cpu);
  return std::abs(static_cast<double>(gpu) - c) / std::max(1.0, std::abs(c));
}

std::string vec4Text(const vs11::Vec4& v) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g, %.9g)", static_cast<double>(v.x), static_cast<double>(v.y),
                static_cast<double>(v.z), static_cast<double>(v.w));
  return buf;
}

const char* kSlotNames[vs11::kCaptureVec4sPerVertex] = {"oPos", "oD0", "oD1", "oT0", "oT1", "oT2",
                                                        "oT3",  "oT4", "oT5", "oT6", "oT7", "(oFog, oPts)"};

struct Case {
  uint64_t seed = 0;
  uint64_t index = 0;
  vs11::testing::RandomProgram generated;
  vs11::Program program;
  std::vector<vs11::Vec4> constants;  // the application buffer
  std::vector<vs11::Vec4> registers;  // kVertices * 16 input registers
};

struct Worst {
  double error = 0.0;
  uint32_t slot = 0;
  int component = 0;
};

Worst compareVertex(const std::array<vs11::Vec4, vs11::kCaptureVec4sPerVertex>& cpu, const glm::vec4* gpu) {
  Worst w;
  for (uint32_t slot = 0; slot < vs11::kCaptureVec4sPerVertex; ++slot)
    for (int c = 0; c < 4; ++c) {
      const double e = difference(gpu[slot][c], cpu[slot][static_cast<unsigned>(c)]);
      if (e > w.error || (std::isnan(e) && !std::isnan(w.error))) w = {e, slot, c};
    }
  return w;
}

// True when a tiny perturbation of the vertex's inputs and of the constants moves the output
// component the GPU disagrees on by at least half the disagreement: the vertex sits on a
// discontinuity (sge/slt, floor, lit's tests), not on a translation error.
bool nearDiscontinuity(const Case& k, uint32_t vertex, const std::array<vs11::Vec4, vs11::kCaptureVec4sPerVertex>& base,
                       const Worst& w) {
  std::mt19937 rng(static_cast<uint32_t>(k.index * 7919u + vertex));
  std::uniform_real_distribution<float> u(-kPerturbation, kPerturbation);
  auto jiggle = [&](vs11::Vec4 v) {
    for (unsigned c = 0; c < 4; ++c) v[c] *= 1.0f + u(rng);
    return v;
  };
  for (int run = 0; run < kPerturbationRuns; ++run) {
    const auto begin = k.registers.begin() + static_cast<std::ptrdiff_t>(vertex * vs11::kInputRegisters);
    std::vector<vs11::Vec4> regs(begin, begin + vs11::kInputRegisters);
    for (const auto& in : k.generated.inputs) regs[in.reg] = jiggle(regs[in.reg]);
    std::vector<vs11::Vec4> consts;
    for (const vs11::Vec4& c : k.constants) consts.push_back(jiggle(c));
    const auto moved = vs11::captureLayout(vs11::runVertex(k.program, {regs, consts}));
    const float a = moved[w.slot][static_cast<unsigned>(w.component)];
    const float b = base[w.slot][static_cast<unsigned>(w.component)];
    if (difference(a, b) >= 0.5 * w.error) return true;
  }
  return false;
}

std::string describe(const Case& k, uint32_t vertex, const std::array<vs11::Vec4, vs11::kCaptureVec4sPerVertex>& cpu,
                     const glm::vec4* gpu, const Worst& w) {
  std::string s = "program " + std::to_string(k.index) + " (reproduce: SKINVIEW_DIFF_SEED=" + std::to_string(k.seed) +
                  " SKINVIEW_DIFF_FIRST=" + std::to_string(k.index) + " SKINVIEW_DIFF_PROGRAMS=1), class " +
                  vs11::testing::opClassName(k.generated.opClass) + ", vertex " + std::to_string(vertex) + ": " +
                  kSlotNames[w.slot] + "." + "xyzw"[w.component] + " differs by " + std::to_string(w.error) + "\n";
  s += "--- program ---\n" + k.generated.source + "--- inputs ---\n";
  for (const auto& in : k.generated.inputs)
    s += "v" + std::to_string(in.reg) + " = " + vec4Text(k.registers[vertex * vs11::kInputRegisters + in.reg]) + "\n";
  s += "--- constants (application buffer; defs override) ---\n";
  for (size_t i = 0; i < k.constants.size(); ++i) s += "c" + std::to_string(i) + " = " + vec4Text(k.constants[i]) + "\n";
  s += "--- outputs: interpreter | gpu ---\n";
  for (uint32_t slot = 0; slot < vs11::kCaptureVec4sPerVertex; ++slot)
    s += std::string(kSlotNames[slot]) + ": " + vec4Text(cpu[slot]) + " | " +
         vec4Text({gpu[slot].x, gpu[slot].y, gpu[slot].z, gpu[slot].w}) + "\n";
  return s;
}

Case makeCase(uint64_t seed, uint64_t index) {
  Case k;
  k.seed = seed;
  k.index = index;
  std::seed_seq sequence{static_cast<uint32_t>(seed), static_cast<uint32_t>(seed >> 32), static_cast<uint32_t>(index)};
  std::mt19937 rng(sequence);
  // Programs limited to each class, so that the tight classes get their own share.
  vs11::testing::GeneratorOptions options;
  const int r = std::uniform_int_distribution<int>(0, 9)(rng);
  options.maxClass = r < 3 ? OpClass::Exact : r < 5 ? OpClass::Reciprocal : r < 7 ? OpClass::ExpLog : OpClass::Pow;
  k.generated = vs11::testing::generateProgram(rng, options);
  k.constants.resize(vs11::kDefaultConstants);
  for (vs11::Vec4& c : k.constants)
    c = {vs11::testing::generalValue(rng), vs11::testing::generalValue(rng), vs11::testing::generalValue(rng),
         vs11::testing::generalValue(rng)};
  k.registers.assign(size_t{kVertices} * vs11::kInputRegisters, vs11::Vec4{0, 0, 0, 1});
  for (uint32_t v = 0; v < kVertices; ++v)
    for (const auto& in : k.generated.inputs) {
      auto value = [&] { return in.indexLike ? vs11::testing::indexValue(rng) : vs11::testing::generalValue(rng); };
      k.registers[v * vs11::kInputRegisters + in.reg] = {value(), value(), value(), value()};
    }
  return k;
}

struct Prepared {
  Case k;
  vs11::Program fromBytecode;  // k.program through encodeBytecode and decodeBytecode
  vs11::SpirvResult spirv;
  std::string error;  // empty when compile and emitSpirv succeeded
  double seconds = 0.0;  // spent generating, compiling and in glslang
};

Prepared prepare(uint64_t seed, uint64_t index) {
  const auto start = std::chrono::steady_clock::now();
  Prepared p;
  p.k = makeCase(seed, index);
  vs11::CompileResult compiled = vs11::compile(p.k.generated.source);
  const std::string where = "seed " + std::to_string(seed) + " program " + std::to_string(index) + ":\n";
  if (!compiled.ok()) {
    p.error = where + p.k.generated.source + compiled.formatted();
    return p;
  }
  p.k.program = std::move(compiled.program);
  vs11::GlslOptions glsl;
  glsl.constantBinding = 0;
  glsl.captureBinding = 1;
  p.spirv = vs11::emitSpirv(p.k.program, glsl);
  if (!p.spirv.ok()) p.error = where + p.k.generated.source + p.spirv.error;
  // The same program from its bytecode: it must translate to the very same
  // SPIR-V words, so lavapipe runs one module for both paths (bit-identical
  // results by construction), and the interpreter is compared in the loop.
  const vs11::DecodeResult decoded = vs11::decodeBytecode(vs11::encodeBytecode(p.k.program));
  if (!decoded.ok()) {
    p.error = where + p.k.generated.source + "from bytecode: " + decoded.compiled.formatted();
    return p;
  }
  p.fromBytecode = decoded.compiled.program;
  const vs11::SpirvResult fromBytecode = vs11::emitSpirv(p.fromBytecode, glsl);
  if (p.error.empty() && fromBytecode.words != p.spirv.words) {
    p.error = where + p.k.generated.source + "the program from its bytecode translates to other SPIR-V";
  }
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return p;
}

TEST(DifferentialGenerator, ProgramsAreValidAndCoverEveryInstruction) {
  std::vector<uint32_t> counts(static_cast<size_t>(vs11::Opcode::Nop) + 1, 0);
  uint32_t relative = 0, special = 0;
  for (uint64_t i = 0; i < 2000; ++i) {
    Case k = makeCase(kDefaultSeed, i);
    vs11::CompileResult compiled = vs11::compile(k.generated.source);
    ASSERT_TRUE(compiled.ok()) << "program " << i << ":\n" << k.generated.source << compiled.formatted();
    EXPECT_LE(compiled.program.slotCount, vs11::kMaxInstructionSlots);
    for (size_t op = 0; op < counts.size(); ++op) counts[op] += k.generated.opcodeCounts[op];
    if (k.generated.source.find("a0.x]") != std::string::npos || k.generated.source.find("a0 +") != std::string::npos)
      ++relative;
    if (k.generated.source.find("200") != std::string::npos) ++special;
  }
  for (size_t op = 0; op < counts.size(); ++op)
    EXPECT_GT(counts[op], 20u) << vs11::opcodeInfo(static_cast<vs11::Opcode>(op)).name << " hardly generated";
  EXPECT_GT(relative, 500u);
  EXPECT_GT(special, 50u);
}

TEST(Differential, RandomProgramsInterpreterVsLavapipe) {
  SKINVIEW_REQUIRE_GPU(ctx);
  const uint64_t seed = envNumber("SKINVIEW_DIFF_SEED", kDefaultSeed);
  const uint64_t programs = envNumber("SKINVIEW_DIFF_PROGRAMS", kDefaultPrograms);
  const uint64_t first = envNumber("SKINVIEW_DIFF_FIRST", 0);
  const auto start = std::chrono::steady_clock::now();

  std::array<double, vs11::testing::kOpClasses> maxError{};
  std::array<uint64_t, vs11::testing::kOpClasses> classPrograms{}, classVertices{}, classSkipped{};
  double frontSeconds = 0.0, gpuSeconds = 0.0;
  uint64_t vertices = 0, skipped = 0, failures = 0, exactComponents = 0, components = 0;
  // The front end and glslang (CPU) for program i + 1 run on a worker thread while lavapipe
  // creates the pipeline for program i and runs it.
  std::future<Prepared> next = std::async(std::launch::async, prepare, seed, first);
  for (uint64_t index = first; index < first + programs; ++index) {
    Prepared prepared = next.get();
    if (index + 1 < first + programs) next = std::async(std::launch::async, prepare, seed, index + 1);
    ASSERT_TRUE(prepared.error.empty()) << prepared.error;
    frontSeconds += prepared.seconds;
    Case& k = prepared.k;
    const vs11::SpirvResult& spirv = prepared.spirv;

    const auto bindings = vs11::resolveInputBindings(k.program);
    std::vector<std::vector<vs11::Vec4>> streams;
    render::VertexCaptureJob job;
    for (uint32_t r = 0; r < vs11::kInputRegisters; ++r) {
      if (!bindings[r].used) continue;
      ASSERT_TRUE(bindings[r].location) << k.generated.source;
      std::vector<vs11::Vec4>& stream = streams.emplace_back(kVertices);
      for (uint32_t v = 0; v < kVertices; ++v) stream[v] = k.registers[v * vs11::kInputRegisters + r];
      job.attributes.push_back({*bindings[r].location, VK_FORMAT_R32G32B32A32_SFLOAT, 16,
                                std::as_bytes(std::span<const vs11::Vec4>(stream))});
    }
    std::vector<glm::vec4> constants;
    for (const vs11::Vec4& c : k.constants) constants.push_back({c.x, c.y, c.z, c.w});
    job.vertexSpirv = spirv.words;
    job.constants = constants;
    job.constantBinding = 0;
    job.captureBinding = 1;
    job.vertexCount = kVertices;
    job.vec4sPerVertex = vs11::kCaptureVec4sPerVertex;
    const auto gpuStart = std::chrono::steady_clock::now();
    Result<std::vector<glm::vec4>> gpu = render::captureVertices(ctx->device, job);
    gpuSeconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - gpuStart).count();
    ASSERT_TRUE(gpu) << gpu.error();

    std::vector<vs11::VertexOutputs> cpu(kVertices), cpuFromBytecode(kVertices);
    vs11::runVertices(k.program, k.registers, k.constants, cpu);
    vs11::runVertices(prepared.fromBytecode, k.registers, k.constants, cpuFromBytecode);
    for (uint32_t v = 0; v < kVertices; ++v) {
      const auto a = vs11::captureLayout(cpu[v]), b = vs11::captureLayout(cpuFromBytecode[v]);
      ASSERT_EQ(std::memcmp(&a, &b, sizeof(a)), 0) << "program " << index << " vertex " << v
                                                   << ": the interpreter differs on the program from bytecode";
    }

    const auto cls = static_cast<size_t>(k.generated.opClass);
    const double tolerance = kTolerance[cls];
    ++classPrograms[cls];
    for (uint32_t v = 0; v < kVertices; ++v) {
      const auto expected = vs11::captureLayout(cpu[v]);
      const glm::vec4* got = gpu->data() + size_t{v} * vs11::kCaptureVec4sPerVertex;
      for (uint32_t slot = 0; slot < vs11::kCaptureVec4sPerVertex; ++slot)
        for (int c = 0; c < 4; ++c) {
          ++components;
          if (got[slot][c] == expected[slot][static_cast<unsigned>(c)]) ++exactComponents;
        }
      ++vertices;
      ++classVertices[cls];
      const Worst w = compareVertex(expected, got);
      if (w.error <= tolerance) {
        maxError[cls] = std::max(maxError[cls], w.error);
        continue;
      }
      if (k.generated.discontinuous && nearDiscontinuity(k, v, expected, w)) {
        ++skipped;
        ++classSkipped[cls];
        std::printf("skipped (on a discontinuity): program %llu vertex %u, %s.%c differs by %.3g\n",
                    static_cast<unsigned long long>(index), v, kSlotNames[w.slot], "xyzw"[w.component], w.error);
        continue;
      }
      maxError[cls] = std::max(maxError[cls], w.error);
      ++failures;
      ADD_FAILURE() << describe(k, v, expected, got, w);
      break;  // one report per program
    }
    ASSERT_LT(failures, 5u) << "stopping after 5 mismatching programs";
  }

  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("differential: seed %llu, %llu programs, %llu vertices, %.1f s (front end + glslang %.1f s on a "
              "worker thread, captureVertices %.1f s); %llu skipped on discontinuities; "
              "%.2f%% of output components bit-identical\n",
              static_cast<unsigned long long>(seed), static_cast<unsigned long long>(programs),
              static_cast<unsigned long long>(vertices), seconds, frontSeconds, gpuSeconds, static_cast<unsigned long long>(skipped),
              100.0 * static_cast<double>(exactComponents) / static_cast<double>(std::max<uint64_t>(components, 1)));
  for (size_t c = 0; c < static_cast<size_t>(vs11::testing::kOpClasses); ++c)
    std::printf("  %-58s %5llu programs %6llu vertices, max error %.3g (tolerance %.0e), %llu skipped\n",
                vs11::testing::opClassName(static_cast<OpClass>(c)), static_cast<unsigned long long>(classPrograms[c]),
                static_cast<unsigned long long>(classVertices[c]), maxError[c], kTolerance[c],
                static_cast<unsigned long long>(classSkipped[c]));
  EXPECT_EQ(failures, 0u);
  EXPECT_LE(static_cast<double>(skipped), kMaxSkippedFraction * static_cast<double>(vertices))
      << skipped << " of " << vertices << " vertices skipped on discontinuities";
}

}  // namespace
