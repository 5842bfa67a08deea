#pragma once
// The vs_1_1 instruction table: one row per instruction and macro, the single source of
// operand counts, slot costs and destination-mask rules used by parser, validator and back ends.
#include <cstdint>
#include <optional>
#include <string_view>

namespace vs11 {

enum class Opcode : uint8_t {
  Add, Sub, Mul, Mad, Min, Max, Mov, Dp3, Dp4, Sge, Slt,
  Rcp, Rsq, Exp, Expp, Log, Logp, Frc, Lit, Dst,
  M4x4, M4x3, M3x4, M3x3, M3x2, Nop,
};

// Which write masks an instruction accepts.
enum class MaskRule : uint8_t {
  Any,         // any ordered subset of xyzw (default .xyzw)
  FixedXyzw,   // .xyzw only (m4x4, m3x4); omitted means .xyzw
  FixedXyz,    // .xyz only (m4x3, m3x3); omitted means .xyz
  FixedXy,     // .xy only (m3x2); omitted means .xy
  FrcYorXy,    // .y or .xy, and a mask is required (frc)
};

struct OpcodeInfo {
  Opcode opcode;
  std::string_view name;   // lower-case mnemonic
  uint8_t sourceCount;     // number of source operands
  bool hasDest;            // false only for nop
  uint8_t slots;           // instruction slots counted against the 128 limit
  bool scalar;             // reads one source component (rcp rsq exp expp log logp)
  uint8_t matrixRows;      // m4x3 -> 3 (dot products); 0 for non-matrix instructions
  uint8_t matrixColumns;   // m4x3 -> 4 (components per dot product); 0 for non-matrix
  MaskRule maskRule;
};

const OpcodeInfo& opcodeInfo(Opcode op);
// Looks a mnemonic up case-insensitively; nullopt for unknown names (and for vs/def/dcl,
// which are not instructions).
std::optional<Opcode> findOpcode(std::string_view name);
// Write mask used when the destination has none (0xF, or the fixed mask of matrix macros).
uint8_t defaultMask(Opcode op);

constexpr unsigned kMaxInstructionSlots = 128;

}  // namespace vs11
