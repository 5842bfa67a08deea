#pragma once
// Tokens shared by the preprocessor, lexer and parser. The assembly is line oriented, so the
// preprocessor ends every logical line with a Newline token and the stream with End.
#include <cstdint>
#include <string>
#include <string_view>

#include "vs11/source.hpp"

namespace vs11 {

enum class TokenKind : uint8_t { Identifier, Number, String, Punct, Newline, End };

struct Token {
  TokenKind kind = TokenKind::End;
  std::string text;        // spelling; for String the contents without quotes
  SourceLocation loc;      // for macro-expanded tokens: where the macro was used
  bool spaceBefore = false;  // whitespace preceded it on its line

  bool is(std::string_view punct) const { return kind == TokenKind::Punct && text == punct; }
  bool isIdent() const { return kind == TokenKind::Identifier; }
  bool atLineEnd() const { return kind == TokenKind::Newline || kind == TokenKind::End; }
};

}  // namespace vs11
