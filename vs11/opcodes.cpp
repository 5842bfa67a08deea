#include "vs11/opcodes.hpp"

#include <array>
#include <cctype>
#include <string>

namespace vs11 {

namespace {
using M = MaskRule;
constexpr std::array<OpcodeInfo, 26> kTable = {{
    {Opcode::Add, "add", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::Sub, "sub", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::Mul, "mul", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::Mad, "mad", 3, true, 1, false, 0, 0, M::Any},
    {Opcode::Min, "min", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::Max, "max", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::Mov, "mov", 1, true, 1, false, 0, 0, M::Any},
    {Opcode::Dp3, "dp3", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::Dp4, "dp4", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::Sge, "sge", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::Slt, "slt", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::Rcp, "rcp", 1, true, 1, true, 0, 0, M::Any},
    {Opcode::Rsq, "rsq", 1, true, 1, true, 0, 0, M::Any},
    {Opcode::Exp, "exp", 1, true, 10, true, 0, 0, M::Any},
    {Opcode::Expp, "expp", 1, true, 1, true, 0, 0, M::Any},
    {Opcode::Log, "log", 1, true, 10, true, 0, 0, M::Any},
    {Opcode::Logp, "logp", 1, true, 1, true, 0, 0, M::Any},
    {Opcode::Frc, "frc", 1, true, 3, false, 0, 0, M::FrcYorXy},
    {Opcode::Lit, "lit", 1, true, 1, false, 0, 0, M::Any},
    {Opcode::Dst, "dst", 2, true, 1, false, 0, 0, M::Any},
    {Opcode::M4x4, "m4x4", 2, true, 4, false, 4, 4, M::FixedXyzw},
    {Opcode::M4x3, "m4x3", 2, true, 3, false, 3, 4, M::FixedXyz},
    {Opcode::M3x4, "m3x4", 2, true, 4, false, 4, 3, M::FixedXyzw},
    {Opcode::M3x3, "m3x3", 2, true, 3, false, 3, 3, M::FixedXyz},
    {Opcode::M3x2, "m3x2", 2, true, 2, false, 2, 3, M::FixedXy},
    {Opcode::Nop, "nop", 0, false, 1, false, 0, 0, M::Any},
}};
}  // namespace

const OpcodeInfo& opcodeInfo(Opcode op) { return kTable[static_cast<std::size_t>(op)]; }

std::optional<Opcode> findOpcode(std::string_view name) {
  std::string lower(name);
  for (auto& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const auto& row : kTable)
    if (row.name == lower) return row.opcode;
  return std::nullopt;
}

uint8_t defaultMask(Opcode op) {
  switch (opcodeInfo(op).maskRule) {
    case MaskRule::FixedXyz: return 0x7;
    case MaskRule::FixedXy: return 0x3;
    default: return 0xF;
  }
}

}  // namespace vs11
