#pragma once
// The per-vertex half of `skinview compare`'s verdict (docs/gpu-skinning.md):
// what a vs_1_1 skinning shader wrote, captured on the GPU in vs11's capture
// layout, judged against references that do not come from the shader's own
// skinning:
//   positions  oPos of a capture with identity view and projection (the
//              skinned model-space position) against the reference skinner,
//              in model units;
//   screen     oPos of a capture through the frame's camera against the
//              reference positions projected on the CPU in double precision,
//              in pixels, and its depth (z / w, range 0..1): this catches a
//              transform the binding gets wrong (a transposed matrix), which
//              the identity capture cannot see;
//   outputs    oD0 and oD1 (saturated to [0, 1], as the rasterizer receives
//              them), oT0..oT7, oFog and oPts that the program writes, against
//              the same shader run over the CPU-skinned mesh with an identity
//              palette: the same lighting code, so only the skinning of
//              positions and normals can make them differ;
//   triangles  the batched index buffer against the model's triangles.
// Every finding names the lowest-numbered model vertex (or triangle) beyond its
// tolerance, with the value got and the value wanted there. No Vulkan here.
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/vsskin/batching.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/program.hpp"
#include "vs11/vec4.hpp"

namespace skinview::vsskin {

// One vertex's outputs in vs11's capture layout: oPos, oD0, oD1, oT0..oT7,
// (oFog, oPts, 0, 0); raw, unclamped.
using OutputRecord = std::array<vs11::Vec4, vs11::kCaptureVec4sPerVertex>;
inline constexpr size_t kRecordPosition = 0;
inline constexpr size_t kRecordColor0 = 1;     // oD0; oD1 at 2
inline constexpr size_t kRecordTexcoord0 = 3;  // oT0; oTn at 3 + n
inline constexpr size_t kRecordFogPoint = 11;  // x: oFog, y: oPts

// Per record slot, the components (vs11 write-mask bits) some instruction of
// `program` writes. oFog is slot kRecordFogPoint's x, oPts its y.
std::array<uint8_t, vs11::kCaptureVec4sPerVertex> writtenOutputs(const vs11::Program& program);

// The tolerances of the verdict. One definition: `skinview compare` prints them.
struct OutputTolerances {
  double position = 1e-5;          // of the diagonal of the model's bounds over the animation
  double screen = 1e-5;            // of the image diagonal, in pixels
  double depth = 1e-5;             // of z / w (range 0..1)
  double colour = 1.0 / 1024.0;    // per channel of a saturated colour: a quarter of an 8-bit step
  double other = 1e-4;             // oTn, oFog, oPts: |got - want| <= other * max(1, |want|)
};

// The outcome of one check over every vertex of a frame.
struct Finding {
  std::string name;          // "positions", "screen", "depth", "oD0", "oT1", "oFog", "oPts", "triangles"
  double max = 0.0;          // largest error, in the check's unit (infinite for a non-finite value)
  double rms = 0.0;
  double tolerance = 0.0;    // in the same unit
  uint64_t checked = 0;      // vertices (batched copies) or triangles looked at
  uint64_t failing = 0;      // of those, beyond tolerance
  int64_t first = -1;        // lowest model vertex (or triangle) beyond tolerance; -1: none
  glm::dvec4 got{0.0};       // at `first`: the value the GPU gave ...
  glm::dvec4 want{0.0};      // ... and the reference value
  bool pass() const { return failing == 0; }
};

// positions: captured oPos.xyz (a capture with identity view and projection)
// of batched vertex b against reference[sourceVertex[b]], Euclidean distance
// in model units; `tolerance` in model units too.
Finding checkPositions(std::span<const OutputRecord> captured, std::span<const uint32_t> sourceVertex,
                       std::span<const glm::vec3> reference, double tolerance);

// Where a clip-space point lands in a width x height image with Vulkan's
// conventions as the engine draws (y up in clip space, flipped by the
// viewport): x right and y down in pixels, z = depth (z / w). Non-finite
// (NaN) when w <= 0 or any part is not finite.
glm::dvec3 clipToScreen(const glm::dvec4& clip, uint32_t width, uint32_t height);

// The reference positions through `viewProjection` (in double) to the screen.
std::vector<glm::dvec3> projectToScreen(std::span<const glm::vec3> reference, const glm::dmat4& viewProjection,
                                        uint32_t width, uint32_t height);

// screen and depth: captured oPos (a capture through the camera of
// `referenceScreen`) of batched vertex b, to the screen, against
// referenceScreen[sourceVertex[b]]; pixel distance and depth difference.
// When `vertexOk` is not empty (one entry per model vertex) it is cleared at
// every model vertex where either check fails.
struct ScreenFindings {
  Finding screen;
  Finding depth;
};
ScreenFindings checkScreen(std::span<const OutputRecord> captured, std::span<const uint32_t> sourceVertex,
                           std::span<const glm::dvec3> referenceScreen, uint32_t width, uint32_t height,
                           double tolerancePixels, double toleranceDepth, std::span<uint8_t> vertexOk = {});

// The outputs other than oPos that `written` marks (writtenOutputs), batched
// vertex b of `got` against the record of the same model vertex in `want`
// (gotSource and wantSource map batched vertices to model vertices; every
// model vertex below modelVertices that `got` names must be in `want`). One
// finding per written output, in record order: oD0, oD1 (largest channel
// difference after saturation), oT0..oT7, oFog, oPts (largest relative
// difference, see OutputTolerances::other).
std::vector<Finding> checkOutputs(std::span<const OutputRecord> got, std::span<const uint32_t> gotSource,
                                  std::span<const OutputRecord> want, std::span<const uint32_t> wantSource,
                                  size_t modelVertices, const std::array<uint8_t, vs11::kCaptureVec4sPerVertex>& written,
                                  const OutputTolerances& tolerances);

// triangles: the batched triangles, mapped back to model vertices, are the
// model's triangles (`modelIndices`, a triangle list), each once, with the
// same winding (in any rotation and any order). `first` is the lowest model
// triangle missing from the batches (or, when all are there, the first extra
// batched triangle); `got` and `want` hold its three vertices.
Finding checkTriangles(const BatchedMesh& batched, std::span<const uint32_t> modelIndices);

}  // namespace skinview::vsskin
