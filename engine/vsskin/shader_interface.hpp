#pragma once
// How to drive a vs_1_1 skinning shader: which constant registers hold the
// bone palette, the (view-)projection, the light and the material, which
// literal vectors the shader expects, and which v registers carry position,
// weights, blend indices, normal and texture coordinates, in what format.
//
// The description is either in the shader's own header comment, one
// annotation per comment line ("; @palette c9 rows=3 space=world"), or in a
// sidecar file with the same lines without the comment and the "@"
// ("palette c9 rows=3 space=world"; '#' starts a comment). The format is
// documented in docs/gpu-skinning.md; shaders/skin/*.vsh are examples.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <glm/glm.hpp>

#include "engine/util/result.hpp"

namespace skinview::vsskin {

// How blend indices reach the shader (the D3D vertex declaration type).
enum class IndexFormat {
  D3DColor,  // 4 bytes B, G, R, A in memory, read as (R, G, B, A) / 255 (VK_FORMAT_B8G8R8A8_UNORM)
  UByte4,    // 4 bytes read as unnormalised floats in memory order (VK_FORMAT_R8G8B8A8_USCALED)
  Float,     // 4 floats as written
};

// The space the palette matrices map into: world (then the shader applies a
// view-projection) or view (world-view palette; the shader applies a projection).
enum class PaletteSpace { World, View };

// How a 4x4 matrix occupies its four registers: `Rows` holds the rows of the
// column-vector matrix (what m4x4 / four dp4 need; a D3D application uploads
// the transpose of its row-vector matrix to get this), `Columns` its columns.
enum class MatrixLayout { Rows, Columns };

struct Literal {
  uint32_t reg = 0;
  glm::vec4 value{0.0f};
};

// The most bones a vs_1_1 skinning shader blends per vertex: two registers
// of four blend indices (vs_1_1 has the input registers for more, D3D9's
// declarations and its drivers stopped at two sets). scene::limitInfluences
// makes a runtime that fits.
inline constexpr uint32_t kMaxShaderInfluences = 8;

struct ShaderInterface {
  // Inputs (v register numbers).
  uint32_t positionInput = 0;
  std::optional<uint32_t> weightsInput;  // absent only with one influence
  uint32_t indicesInput = 2;
  IndexFormat indexFormat = IndexFormat::UByte4;
  // Float indices only: already multiplied by registersPerBone (the shader
  // uses them as register offsets directly).
  bool indicesPremultiplied = false;
  std::optional<uint32_t> normalInput;
  std::optional<uint32_t> texcoordInput;
  // Bones per vertex the shader blends (1..kMaxShaderInfluences); it reads
  // influences - 1 weights and gives the last bone 1 minus their sum (the SDK
  // convention). Past four, a second register of each, as a D3D9
  // declaration's BLENDWEIGHT1 and BLENDINDICES1: weights 0-3 in
  // weightsInput and 4-6 in weightsInput2 (needed from six influences),
  // bones 0-3 in indicesInput and 4-7 in indicesInput2 (from five), in
  // indexFormat as the first.
  uint32_t influences = 4;
  std::optional<uint32_t> weightsInput2;
  std::optional<uint32_t> indicesInput2;

  // Constants.
  uint32_t paletteFirst = 0;     // first register of bone 0
  uint32_t registersPerBone = 3;  // 3 (rows of a 3x4 matrix) or 4 (rows of a 4x4)
  PaletteSpace paletteSpace = PaletteSpace::World;
  uint32_t transformFirst = 0;   // view-projection (world palette) or projection (view palette)
  MatrixLayout transformLayout = MatrixLayout::Rows;
  std::optional<uint32_t> lightDirection;  // unit vector toward the light, in the palette's space
  std::optional<uint32_t> diffuse;         // material diffuse * light colour
  std::optional<uint32_t> ambient;         // ambient colour; its w is the output alpha in our shaders
  std::vector<Literal> literals;

  // Registers the palette may not use: everything but the palette.
  std::vector<uint32_t> reservedRegisters() const;
  // Bones that fit in a constant file of `constantCount` registers from
  // paletteFirst, stopping at the first reserved register above it.
  uint32_t bonesPerBatch(uint32_t constantCount) const;
};

// Parses annotations: from a shader's comments (`sidecar` false: lines whose
// comment text starts with '@') or a sidecar file (`sidecar` true: every
// non-blank line). Messages name `sourceName` and the line. Checks that
// registers are in range (c0..c255, v0..v15), that required entries are there
// (indices, palette, the transform; weights when influences > 1, the second
// indices from 5, the second weights from 6) and that the
// fixed registers (transform, light, material, literals) do not overlap.
Result<ShaderInterface> parseShaderInterface(std::string_view text, std::string_view sourceName, bool sidecar);

// The interface of shader file `shader`: from `sidecar` when given, else from
// the shader's own annotations.
Result<ShaderInterface> loadShaderInterface(const std::filesystem::path& shader,
                                            const std::optional<std::filesystem::path>& sidecar = std::nullopt);

const char* indexFormatName(IndexFormat format);

}  // namespace skinview::vsskin
