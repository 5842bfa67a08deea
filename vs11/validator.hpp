#pragma once
// Validator: the vs_1_1 rules the parser cannot see. Reports every violation (up to the
// engine's error limit) with the position of the offending operand. The DX9 dialect is
// strict; in DX8 reading an uninitialised temp, an undeclared input or an unwritten a0 is a
// warning instead of an error (the DX8 assembler accepted them).
#include "vs11/diagnostics.hpp"
#include "vs11/program.hpp"

namespace vs11 {

// Checks `program` (whose constantCount sets the c range). Returns true when no error was found.
bool validateProgram(const Program& program, DiagnosticEngine& diags);

// Components of each source operand an instruction actually reads, as positions 0..3 of the
// swizzle (before swizzling): e.g. dp3 -> .xyz, rcp -> .x, add -> the destination mask.
uint8_t sourcePositionsRead(const Instruction& ins, unsigned sourceIndex);

}  // namespace vs11
