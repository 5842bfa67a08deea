#pragma once
// Lexer: splits one logical line of comment-free text into tokens. Offsets are mapped back to
// file positions through a LineMap because a logical line may span continued physical lines.
#include <cstddef>
#include <string_view>
#include <vector>

#include "vs11/diagnostics.hpp"
#include "vs11/token.hpp"

namespace vs11 {

// Piecewise map from byte offsets in a logical line to file positions.
class LineMap {
 public:
  // A piece starting at text offset `offset` that begins at `start` in its file. Pieces are
  // added in increasing (or equal) offset order.
  void addPiece(std::size_t offset, SourceLocation start) { pieces_.push_back({offset, start}); }
  SourceLocation locate(std::size_t offset) const;

 private:
  struct Piece {
    std::size_t offset;
    SourceLocation start;
  };
  std::vector<Piece> pieces_;
};

// Appends the tokens of `text` (no Newline is added). Numbers: digits or '.'digit, followed by
// digits, letters, '.', and a sign right after an exponent 'e' (so "1e-3", ".04f", "0x1F").
// Punctuators: , . [ ] ( ) + - * / % ! ~ & | ^ < > ? : # and && || == != <= >= << >>.
// Strings: "..." (for #include). Any other character is reported and skipped.
void lexLine(std::string_view text, const LineMap& map, std::vector<Token>& out, DiagnosticEngine& diags);

}  // namespace vs11
