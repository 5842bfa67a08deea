#pragma once
// DirectX 8 vertex shader declarations: the D3DVSD_* token array a DX8
// application passed beside the shader function to CreateVertexShader. It
// says which stream and format feeds each input register and can carry
// constants to preload. Token layout (d3d8types.h), type in bits 29-31:
//   0 NOP         0x00000000
//   1 STREAM      bits 0-3 the stream; bit 28 a tessellator stream (refused)
//   2 STREAMDATA  bit 28 clear: REG, bits 16-19 the D3DVSDT type, bits 0-4 v;
//                 bit 28 set: SKIP, bits 16-19 DWORDs to skip
//   3 TESSELLATOR refused: skinview draws no higher-order surfaces
//   4 CONSTMEM    bits 25-28 count of vec4s, bits 0-6 the first c register,
//                 then count * 4 floats
//   5 EXT         bits 24-28 count of DWORDs that follow (skipped)
//   7 END         0xFFFFFFFF, last
// Read from a binary file or a C DWORD array (shader_input.hpp's forms).
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "vs11/diagnostics.hpp"
#include "vs11/shader_input.hpp"

namespace vs11 {

// D3DVSDT_*: the data type of a REG token.
enum class VertexDataType : uint8_t { Float1, Float2, Float3, Float4, D3dColor, UByte4, Short2, Short4 };
std::string_view vertexDataTypeName(VertexDataType t);  // "FLOAT3", "D3DCOLOR", ...
uint32_t vertexDataTypeBytes(VertexDataType t);

struct DeclaredInput {
  uint32_t reg = 0;     // v register
  VertexDataType type = VertexDataType::Float4;
  uint32_t stream = 0;
  uint32_t offset = 0;  // bytes from the start of the stream's vertex
};

struct DeclaredConstant {
  uint32_t reg = 0;
  std::array<float, 4> value{};
};

struct VertexDeclaration {
  std::vector<DeclaredInput> inputs;
  std::vector<DeclaredConstant> constants;
  std::vector<std::pair<uint32_t, uint32_t>> streamStrides;  // (stream, bytes per vertex)

  const DeclaredInput* input(uint32_t reg) const;
};

struct DeclarationResult {
  VertexDeclaration declaration;
  std::vector<Diagnostic> diagnostics;
  bool ok() const { return diagnostics.empty(); }
};

// Decodes tokens; errors name the DWORD offset (and, for a C array, the line
// and column of `positions`). `constantCount` bounds CONST registers.
DeclarationResult decodeDeclaration(std::span<const uint32_t> tokens, const std::string& fileName,
                                    uint32_t constantCount = kDefaultConstants,
                                    std::span<const std::pair<uint32_t, uint32_t>> positions = {});

// A declaration file: binary DWORDs or a C DWORD array, told by content (its
// first 16 bytes all printable or white space, or not whole DWORDs: text).
DeclarationResult readDeclaration(std::string_view bytes, const std::string& fileName,
                                  uint32_t constantCount = kDefaultConstants);

}  // namespace vs11
