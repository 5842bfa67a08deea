#pragma once
// GLSL 450 (Vulkan) text back end. Interface of the emitted vertex shader:
//   inputs   layout(location = L) in vec4 vN, L from the input table (input_mapping.hpp);
//            missing attribute components are (0, 0, 0, 1) by Vulkan's rules, as in D3D.
//   consts   layout(std140, set, binding) uniform Vs11Constants { vec4 c[constantCount]; }
//   outputs  location base+0 oD0, +1 oD1, +2..+9 oT0..oT7 (vec4), +10 oFog (float);
//            all are always written (unwritten ones get the defaults of interpreter.hpp);
//            oD0 and oD1 saturated to [0, 1], as the D3D rasterizer saw them.
//   position gl_Position = oPos, D3D clip space (y up, z in [0, w]) unchanged by default:
//            the engine's negative-height viewport (engine/gpu/pipeline.hpp) is the
//            project's single y flip. flipY negates y here instead, for a renderer with a
//            positive viewport; never both. z is not remapped.
//            gl_PointSize = oPts when the program writes it; in capture mode 1.0
//            otherwise (a capture draws points, whose vertex stage must write it).
//   capture  (GlslOptions::captureBinding set) every output is also stored, raw, in
//            layout(std430, set = captureSet, binding = captureBinding) writeonly buffer
//            Vs11Capture { vec4 vs11_capture[]; }, kCaptureVec4sPerVertex vec4s per vertex
//            at base = gl_VertexIndex * kCaptureVec4sPerVertex:
//              [base + 0]      oPos as the program computed it (before any flipY)
//              [base + 1]      oD0            [base + 2]  oD1
//              [base + 3 + n]  oTn, n = 0..7
//              [base + 11]     vec4(oFog, oPts, 0, 0)
//            unclamped, with the interpreter's defaults for unwritten outputs, so that
//            captureLayout(runVertex(...)) is the element-wise expected value. Needs the
//            device feature vertexPipelineStoresAndAtomics.
// Semantics match the interpreter (floor for a0, rcp/rsq/log special cases, lit, expp, ...).
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "vs11/input_mapping.hpp"
#include "vs11/interpreter.hpp"
#include "vs11/program.hpp"

namespace vs11 {

struct GlslOptions {
  // Input bindings; nullopt: resolveInputBindings(program) without overrides.
  std::optional<std::array<InputBinding, kInputRegisters>> inputs;
  uint32_t constantSet = 0;
  uint32_t constantBinding = 0;
  uint32_t firstOutputLocation = 0;
  bool flipY = false;  // see the header comment: the engine flips in the viewport
  // Output capture storage buffer (see the header comment); nullopt: none. Must not be the
  // constant buffer's (set, binding).
  std::optional<uint32_t> captureBinding;
  uint32_t captureSet = 0;
};

// vec4s per vertex in the capture buffer: oPos, oD0, oD1, oT0..oT7, (oFog, oPts, 0, 0).
inline constexpr uint32_t kCaptureVec4sPerVertex = 12;

struct GlslResult {
  std::string source;  // empty on error
  std::string error;   // empty on success
};

// `program` must have passed validation.
GlslResult emitGlsl(const Program& program, const GlslOptions& options = {});

// The interpreter's outputs in the capture buffer's layout (see the header comment):
// { pos, d0, d1, t[0..7], (fog, pts, 0, 0) }.
std::array<Vec4, kCaptureVec4sPerVertex> captureLayout(const VertexOutputs& outputs);

// Shortest GLSL float literal that reads back as exactly `v` ("1.0", "-0.5", "1e-07").
std::string glslFloat(float v);

}  // namespace vs11
