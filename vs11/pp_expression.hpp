#pragma once
// Integer constant expressions of #if/#elif, evaluated in int64 with C precedence:
// ?: || && | ^ & == != < <= > >= << >> + - * / % and unary ! ~ - +, parentheses.
// The caller has already replaced defined(X) and expanded macros; identifiers left are 0.
#include <cstdint>
#include <optional>
#include <span>

#include "vs11/diagnostics.hpp"
#include "vs11/token.hpp"

namespace vs11 {

// nullopt after reporting an error (at the offending token, or `where` at end of line).
std::optional<int64_t> evaluatePpExpression(std::span<const Token> tokens, SourceLocation where,
                                            DiagnosticEngine& diags);

// Parses a C integer literal (decimal, 0x hex, 0 octal, u/l suffixes); nullopt if not one.
std::optional<int64_t> parsePpInteger(std::string_view text);

}  // namespace vs11
