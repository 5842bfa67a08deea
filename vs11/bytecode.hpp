#pragma once
// Compiled Direct3D vertex shader bytecode (DX8 and DX9 vs_1_0 / vs_1_1 token
// streams) to and from the Program the text front end builds, so that the
// validator, the interpreter and both back ends serve bytecode unchanged.
// docs/vs11.md has the token layouts; in short (D3D9 "Shader Code Format"):
//   version      0xFFFE0100 (vs_1_0) or 0xFFFE0101 (vs_1_1), first
//   instruction  bits 0-15 opcode; 16-23 controls and 24-27 length are 0 for
//                vs_1_x (the length is implied by the opcode); bits 28-31 0
//   parameter    bit 31 set; bits 0-10 register number; register type in
//                bits 28-30 (low three bits) and 11-12 (high two); bit 13
//                relative addressing (sources: c[a0.x + n], a0.x implied, no
//                extra token before vs_2_0); destination: bits 16-19 write
//                mask; source: bits 16-23 swizzle, 24-27 modifier (none or
//                negate in vs_1_1)
//   dcl          opcode 31, a usage token (bits 0-4 usage, 16-19 index),
//                the v register as a destination (DX9 streams only)
//   def          opcode 81, the c register as a destination, four floats
//   comment      opcode 0xFFFE, bits 16-30 its length in DWORDs; skipped,
//                except a constant table ("CTAB") read for names and our
//                own "SKVW" block of interface annotations
//   end          0x0000FFFF, last
// Streams are little-endian DWORDs. A stream with a dcl is the DX9 dialect
// (vs_1_1), one without is DX8 (vs.1.1), as the text front end has it.
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "vs11/assemble.hpp"
#include "vs11/diagnostics.hpp"
#include "vs11/program.hpp"

namespace vs11 {

inline constexpr uint32_t kVersionVs10 = 0xFFFE0100;
inline constexpr uint32_t kVersionVs11 = 0xFFFE0101;
inline constexpr uint32_t kEndToken = 0x0000FFFF;
inline constexpr uint32_t kCommentOpcode = 0xFFFE;
inline constexpr uint32_t kFourCcCtab = 0x42415443;    // "CTAB": D3DX constant table
inline constexpr uint32_t kFourCcAnnotations = 0x57564B53;  // "SKVW": skinview interface annotations
// The most DWORDs a stream may hold (docs/limits.md): 128 instruction slots
// of at most 6 tokens, 256 defs of 6, 16 dcls of 3, comments, with room.
inline constexpr size_t kMaxBytecodeDwords = 256 * 1024;

// A name the stream's constant table gives registers.
struct ConstantName {
  std::string name;
  uint32_t first = 0;  // register
  uint32_t count = 0;
};

struct DecodeOptions {
  std::string fileName = "<bytecode>";
  uint32_t constantCount = kDefaultConstants;  // 1..256, as CompileOptions
  std::size_t errorLimit = DiagnosticEngine::kDefaultErrorLimit;
  // Refuse dcl tokens (a DX8 stream, e.g. one given with a D3DVSD declaration).
  bool dx8Only = false;
  // Where each DWORD was written, for a stream read from a C array's text:
  // messages then name the line and column too. Empty: a binary file.
  std::vector<std::pair<uint32_t, uint32_t>> wordPositions;  // (line, column), 1-based
};

struct DecodeResult {
  CompileResult compiled;                 // program + diagnostics ("file: error: at DWORD N ...")
  std::vector<uint32_t> instructionOffsets;  // DWORD offset of each program instruction
  std::vector<ConstantName> constantNames;   // from a CTAB, when present
  std::string annotations;                // our SKVW block as "; @..." lines, when present
  uint32_t version = 0;                   // the version token
  bool ok() const { return compiled.ok(); }
};

// Decodes and validates a token stream. Every structural error names the DWORD
// offset (and byte offset) where it is found; validation errors name the
// offset of the instruction they concern.
DecodeResult decodeBytecode(std::span<const uint32_t> tokens, const DecodeOptions& options = {});

struct EncodeOptions {
  // Interface annotation lines ("@palette c9 rows=3", without the comment
  // marker) to carry in a SKVW comment after the version token; empty: none,
  // and the stream is what Microsoft's assembler writes for the program.
  std::vector<std::string> annotations;
};

// Program -> tokens by the DX9 encoding rules for vs_1_1: version, [comment],
// dcl tokens (DX9 programs), def tokens, the instructions, end. Text ->
// bytecode -> text -> bytecode is stable.
std::vector<uint32_t> encodeBytecode(const Program& program, const EncodeOptions& options = {});

// The annotation lines ("; @x" or "// @x" comments) of shader text, without
// the marker: what encodeBytecode carries for `skinview shader assemble`.
std::vector<std::string> annotationLines(std::string_view text);

// The D3D opcode number of an instruction (D3DSIO_*).
uint32_t d3dOpcode(Opcode op);

// A DWORD as messages spell it: "0x0000ffff".
std::string dwordHex(uint32_t v);

// `v` with its four bytes reversed (a big-endian DWORD read as little-endian).
constexpr uint32_t byteSwapped(uint32_t v) {
  return (v >> 24) | ((v >> 8) & 0xFF00u) | ((v << 8) & 0xFF0000u) | (v << 24);
}

}  // namespace vs11
