#include "vs11/lexer.hpp"

#include <array>
#include <cctype>

namespace vs11 {

namespace {
bool isIdentStart(char c) { return std::isalpha(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool isIdentChar(char c) { return std::isalnum(static_cast<unsigned char>(c)) != 0 || c == '_'; }
bool isDigit(char c) { return c >= '0' && c <= '9'; }
}  // namespace

SourceLocation LineMap::locate(std::size_t offset) const {
  if (pieces_.empty()) return {};
  const Piece* best = &pieces_.front();
  for (const auto& p : pieces_)
    if (p.offset <= offset) best = &p;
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
        std::string shown = std::isprint(static_cast<unsigned char>(c)) != 0 ? std::string(1, c) : "\\x" + std::to_string(static_cast<unsigned char>(c));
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
