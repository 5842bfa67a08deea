#pragma once
// A seeded generator of random, VALID vs_1_1 (DirectX 9 dialect) programs, as source text,
// for differential testing (interpreter vs GPU). Every instruction and macro appears, with
// write masks, swizzles (short ones too, and rgba letters), negation, defs and relative
// addressing c[a0.x + n] after mov a0.x.
//
// Validity by construction: one distinct c and one distinct v per instruction, temps read
// only in components already written, a0 written only by mov, matrix macros with a plain
// c src1 (absolute or relative, every row in range) and dst != src0, frc with .y/.xy,
// fewer than 128 slots, oPos always written.
//
// Bounded magnitudes by construction: the generator keeps an interval [lo, hi] on |value|
// for every temp component, computed from the value ranges below, and refuses an
// instruction whose result could exceed kMagnitudeCap. rcp/rsq/log take only sources with
// lo > 0; exp/expp take only sources with hi <= 4; lit only sources whose pow() is bounded.
// The one exception: the special cases rcp(0), rsq(0), log(0) (via a def holding 0 and -0)
// and lit with power 0 or beyond the +-127.9961 clamp write straight to an output, so their
// extreme values never feed another instruction.
//
// Discontinuous functions are fed values that are exact on both sides wherever that is cheap:
// mov a0.x reads only a freshly loaded v or c component (floor of an exact value), expp and
// lit mostly read loaded values. sge/slt/frc (and the rest) may still see computed values;
// the test detects the rare vertex near a discontinuity (see differential_test.cpp).
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "vs11/vec4.hpp"

namespace vs11::testing {

// Ranges the generator assumes for values the application supplies.
// General inputs and buffer constants: sign * [0.25, 2] (never near 0, so rcp/rsq/log are
// bounded). Index-like values (for a0): k + {0.25, 0.5, 0.75}, k in [-3, 8], i.e. well away
// from the integers where floor() jumps.
inline constexpr double kGeneralMin = 0.25, kGeneralMax = 2.0, kIndexMax = 8.75;
inline constexpr double kMagnitudeCap = 64.0;

float generalValue(std::mt19937& rng);
float indexValue(std::mt19937& rng);

struct RandomInput {
  uint32_t reg = 0;          // v register
  bool indexLike = false;    // fill every component with indexValue(), else generalValue()
};

// Operation classes, ordered from tight to loose. The loosest class a program contains a program contains; decides its tolerance.
enum class OpClass : uint8_t {
  Exact,        // add sub mul mad min max mov dp3 dp4 sge slt frc dst m*x*, a0
  Reciprocal,   // + rcp rsq
  ExpLog,       // + exp expp log logp
  Pow,          // + lit (pow)
};
const char* opClassName(OpClass c);
inline constexpr int kOpClasses = 4;

struct RandomProgram {
  std::string source;                // complete vs_1_1 text
  std::vector<RandomInput> inputs;   // declared inputs
  OpClass opClass = OpClass::Exact;
  bool discontinuous = false;        // contains sge, slt, frc, expp or lit on computed values
  std::vector<uint32_t> opcodeCounts;  // per vs11::Opcode value: how many were generated
  uint32_t instructions = 0;
  uint32_t slots = 0;
};

struct GeneratorOptions {
  uint32_t minInstructions = 4;
  uint32_t maxInstructions = 40;
  uint32_t constantCount = 96;  // application buffer c0..c(N-1), the default constant file
  OpClass maxClass = OpClass::Pow;  // leave out the operations of looser classes
};

// The class of one instruction.
OpClass opClassOf(uint8_t opcode);

RandomProgram generateProgram(std::mt19937& rng, const GeneratorOptions& options = {});

}  // namespace vs11::testing
