#pragma once
// Program -> canonical vs_1_1 text (lower-case mnemonics, D3D register spellings, explicit
// relative form c[a0.x + n]). Reparsing the text gives the same Program apart from source
// positions; used for GLSL comments, debugging and round-trip tests.
#include <string>

#include "vs11/program.hpp"

namespace vs11 {

std::string sourceOperandText(const SourceOperand& s);
std::string destOperandText(const DestOperand& d, Opcode op);
std::string instructionText(const Instruction& ins);
// Header, dcl lines, def lines, then the instructions, one per line.
std::string programText(const Program& p);

}  // namespace vs11
