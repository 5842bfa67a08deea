#pragma once
// Parser: preprocessed tokens -> Program. Handles the syntax (version header, dcl_*, def,
// instructions and operands in every documented form) and reports syntax errors; the
// semantic rules (register ranges, access, per-instruction limits) are the validator's.
// Lines that fail to parse are left out of the Program, so validation does not cascade;
// recoverable operand errors (mask order, modifiers) keep the instruction for validation.
#include <span>

#include "vs11/diagnostics.hpp"
#include "vs11/program.hpp"
#include "vs11/token.hpp"

namespace vs11 {

// Operand forms: [-]reg[.swizzle], reg[index-expression], c[a0.x + n], c[n + a0.x], cN[a0.x],
// c[2 + a0.x + 12], cN[m] (= c(N+m)), c[2 + 10]; index expressions take + - * and parentheses
// over integers, with a0.x as at most one added term.
// Register names and mnemonics are case-insensitive.
Program parseProgram(std::span<const Token> tokens, DiagnosticEngine& diags);

}  // namespace vs11
