#include "vs11/lexer.hpp"

#include <algorithm>
#include <array>
#include <cctype>

namespace vs11 {

namespace {
bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
// "\x7f": how a byte that cannot be printed is named in a message.
std::string hexByte(unsigned char c) {
  constexpr char kDigits[] = "0123456789abcdef";
  return std::string("\\x") + kDigits[c >> 4] + kDigits[c & 0xf];
}
}  // namespace

SourceLocation LineMap::locate(std::size_t offset) const {
  if (pieces_.empty()) return {};
  // The last piece starting at or before `offset` (pieces are added in offset order): a binary
  // search, since a line of many '\' continuations has as many pieces as it has tokens.
  auto after = std::upper_bound(pieces_.begin(), pieces_.end(), offset,
                                [](std::size_t o, const Piece& p) { return o < p.offset; });
  const Piece* best = after == pieces_.begin() ? &pieces_.front() : &*(after - 1);
  SourceLocation loc = best->start;
  loc.column += static_cast<uint32_t>(offset - best->offset);
  return loc;
}

void lexLine(std::string_view text, const LineMap& map, std::vector<Token>& out, DiagnosticEngine& diags) {
  static constexpr std::array<std::string_view, 8> kTwoChar = {"&&", "||", "==", "!=", "<=", ">=", "<<", ">>"};
  static constexpr std::string_view kOneChar = ",.[]()+-*/%!~&|^<>?:#";
  std::size_t i = 0;
  bool space = true;
  while (i < text.size()) {
    char c = text[i];
    if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
      ++i;
      space = true;
      continue;
    }
    Token t;
    t.loc = map.locate(i);
    t.spaceBefore = space;
    space = false;
    std::size_t start = i;
    if (isIdentStart(c)) {
      while (i < text.size() && isIdentChar(text[i])) ++i;
      t.kind = TokenKind::Identifier;
      t.text = std::string(text.substr(start, i - start));
    } else if (isDigit(c) || (c == '.' && i + 1 < text.size() && isDigit(text[i + 1]))) {
      bool hex = c == '0' && i + 1 < text.size() && (text[i + 1] == 'x' || text[i + 1] == 'X');
      ++i;
      while (i < text.size()) {
        char d = text[i];
        if (isIdentChar(d) || d == '.') {
          ++i;
        } else if ((d == '+' || d == '-') && !hex && (text[i - 1] == 'e' || text[i - 1] == 'E')) {
          ++i;
        } else {
          break;
        }
      }
      t.kind = TokenKind::Number;
      t.text = std::string(text.substr(start, i - start));
    } else if (c == '"') {
      std::size_t close = text.find('"', i + 1);
      if (close == std::string_view::npos) {
        diags.error(t.loc, "missing terminating '\"'");
        close = text.size();
      }
      t.kind = TokenKind::String;
      t.text = std::string(text.substr(i + 1, close - i - 1));
      i = close < text.size() ? close + 1 : close;
    } else {
      bool two = false;
      if (i + 1 < text.size()) {
        for (auto p : kTwoChar) {
          if (text.substr(i, 2) == p) two = true;
        }
      }
      if (two) {
        t.text = std::string(text.substr(i, 2));
        i += 2;
      } else if (kOneChar.find(c) != std::string_view::npos) {
        t.text = std::string(1, c);
        ++i;
      } else {
        std::string shown = std::isprint(static_cast<unsigned char>(c)) != 0 ? std::string(1, c) : hexByte(static_cast<unsigned char>(c));
        diags.error(t.loc, "unexpected character '" + shown + "'");
        ++i;
        continue;
      }
      t.kind = TokenKind::Punct;
    }
    out.push_back(std::move(t));
  }
}

}  // namespace vs11
