#pragma once
// CPU reference interpreter: evaluates a validated Program for one vertex (or a batch) with
// the semantics of docs/vs11.md, in single precision. It owns nothing: the program, inputs
// and constants are borrowed for the duration of the call.
#include <cstdint>
#include <span>

#include "vs11/program.hpp"
#include "vs11/vec4.hpp"

namespace vs11 {

struct InterpreterInputs {
  // Input registers v0..v15 by register number; registers beyond the span read (0, 0, 0, 1).
  std::span<const Vec4> inputs;
  // The application's constant buffer c0..; registers beyond it (but inside the program's
  // constantCount) read (0, 0, 0, 0). def constants take precedence over it.
  std::span<const Vec4> constants;
};

// Bits of VertexOutputs::written.
enum OutputBit : uint32_t {
  kWrotePos = 1u << 0, kWroteD0 = 1u << 1, kWroteD1 = 1u << 2, kWroteFog = 1u << 3, kWrotePts = 1u << 4,
  kWroteT0 = 1u << 5,  // kWroteT0 << n for oTn
};

struct VertexOutputs {
  Vec4 pos{0.0f, 0.0f, 0.0f, 1.0f};  // oPos (D3D clip space, not flipped)
  Vec4 d0{1.0f, 1.0f, 1.0f, 1.0f};   // oD0, raw (the rasterizer clamps to [0, 1])
  Vec4 d1{0.0f, 0.0f, 0.0f, 1.0f};   // oD1, raw
  Vec4 t[kTexcoordOutputs] = {{0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1},
                              {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}, {0, 0, 0, 1}};
  float fog = 0.0f;  // oFog (x of the written value)
  float pts = 0.0f;  // oPts (x of the written value)
  uint32_t written = 0;  // OutputBit set for every output register written at least once
};

// The a0 conversion of vs_1_1 mov: floor (measured on hardware), saturated to the int range.
int32_t addressFromFloat(float value);

// Evaluates one vertex. The program should have passed validation; invalid register numbers
// are tolerated (reads give 0, writes are dropped) so the call is always memory-safe.
VertexOutputs runVertex(const Program& program, const InterpreterInputs& in);

// Evaluates `outputs.size()` vertices; vertex i reads inputs[i * 16 .. i * 16 + 15]
// (registers past the end of `inputs` read (0, 0, 0, 1)).
void runVertices(const Program& program, std::span<const Vec4> inputs, std::span<const Vec4> constants,
                 std::span<VertexOutputs> outputs);

// An input register from a vertex attribute of 0..4 components; the missing ones are taken
// from (0, 0, 0, 1), as D3D (and Vulkan) expand short formats. Extra components are ignored.
Vec4 attributeValue(std::span<const float> components);

// Helpers exposed for tests and back ends, one per semantic rule.
float reciprocal(float x);             // rcp: 0 -> +FLT_MAX
float reciprocalSqrt(float x);         // rsq: |x|, 0 -> +FLT_MAX
float log2Abs(float x);                // log/logp: |x|, 0 -> -FLT_MAX
Vec4 expPartial(float x);              // expp: (2^floor(x), x - floor(x), 2^x, 1)
Vec4 lighting(const Vec4& src);        // lit on the swizzled source
Vec4 distanceVector(const Vec4& a, const Vec4& b);  // dst

}  // namespace vs11
