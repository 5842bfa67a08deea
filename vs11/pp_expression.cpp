#include "vs11/pp_expression.hpp"

#include <charconv>
#include <string>

namespace vs11 {

std::optional<int64_t> parsePpInteger(std::string_view text) {
  while (!text.empty() && (text.back() == 'u' || text.back() == 'U' || text.back() == 'l' || text.back() == 'L'))
    text.remove_suffix(1);
  if (text.empty()) return std::nullopt;
  int base = 10;
  if (text.size() > 2 && text[0] == '0' && (text[1] == 'x' || text[1] == 'X')) {
    base = 16;
    text.remove_prefix(2);
  } else if (text.size() > 1 && text[0] == '0') {
    base = 8;
    text.remove_prefix(1);
  }
  uint64_t v = 0;
  auto [ptr, ec] = std::from_chars(text.data(), text.data() + text.size(), v, base);
  if (ec != std::errc() || ptr != text.data() + text.size()) return std::nullopt;
  return static_cast<int64_t>(v);
}

namespace {

// Parentheses, ?: branches and unary operators nest by recursion, one level each: bounded so
// that a line of "((((..." or "!!!!..." fails with a message instead of exhausting the stack.
constexpr unsigned kMaxNesting = 256;

class ExprParser {
 public:
  ExprParser(std::span<const Token> toks, SourceLocation where, DiagnosticEngine& diags)
      : toks_(toks), where_(where), diags_(diags) {}

  std::optional<int64_t> run() {
    int64_t v = ternary();
    if (!failed_ && pos_ < toks_.size()) fail("unexpected '" + toks_[pos_].text + "' in #if expression");
    if (failed_) return std::nullopt;
    return v;
  }

 private:
  const Token* peek() const { return pos_ < toks_.size() ? &toks_[pos_] : nullptr; }
  bool accept(std::string_view p) {
    const Token* t = peek();
    if (t != nullptr && t->is(p)) {
      ++pos_;
      return true;
    }
    return false;
  }
  void fail(const std::string& msg) {
    if (failed_) return;
    failed_ = true;
    diags_.error(peek() != nullptr ? peek()->loc : where_, msg);
  }
  static int64_t wrap(uint64_t v) { return static_cast<int64_t>(v); }
  static uint64_t u(int64_t v) { return static_cast<uint64_t>(v); }

  // Counts one level of recursion; false (after reporting) beyond kMaxNesting.
  class Nesting {
   public:
    explicit Nesting(ExprParser& p) : p_(p) {
      if (++p_.depth_ > kMaxNesting) p_.fail("#if expression nested too deeply (limit " + std::to_string(kMaxNesting) + ")");
    }
    ~Nesting() { --p_.depth_; }
    Nesting(const Nesting&) = delete;
    Nesting& operator=(const Nesting&) = delete;
    bool ok() const { return p_.depth_ <= kMaxNesting; }

   private:
    ExprParser& p_;
  };

  int64_t ternary() {
    Nesting level(*this);
    if (!level.ok()) return 0;
    int64_t c = logicalOr();
    if (accept("?")) {
      int64_t a = ternary();
      if (!accept(":")) fail("expected ':' in #if expression");
      int64_t b = ternary();
      return c != 0 ? a : b;
    }
    return c;
  }
  int64_t logicalOr() {
    int64_t v = logicalAnd();
    while (accept("||")) {
      int64_t r = logicalAnd();
      v = (v != 0 || r != 0) ? 1 : 0;
    }
    return v;
  }
  int64_t logicalAnd() {
    int64_t v = bitOr();
    while (accept("&&")) {
      int64_t r = bitOr();
      v = (v != 0 && r != 0) ? 1 : 0;
    }
    return v;
  }
  int64_t bitOr() {
    int64_t v = bitXor();
    while (accept("|")) v = wrap(u(v) | u(bitXor()));
    return v;
  }
  int64_t bitXor() {
    int64_t v = bitAnd();
    while (accept("^")) v = wrap(u(v) ^ u(bitAnd()));
    return v;
  }
  int64_t bitAnd() {
    int64_t v = equality();
    while (accept("&")) v = wrap(u(v) & u(equality()));
    return v;
  }
  int64_t equality() {
    int64_t v = relational();
    for (;;) {
      if (accept("==")) v = v == relational() ? 1 : 0;
      else if (accept("!=")) v = v != relational() ? 1 : 0;
      else return v;
    }
  }
  int64_t relational() {
    int64_t v = shift();
    for (;;) {
      if (accept("<=")) v = v <= shift() ? 1 : 0;
      else if (accept(">=")) v = v >= shift() ? 1 : 0;
      else if (accept("<")) v = v < shift() ? 1 : 0;
      else if (accept(">")) v = v > shift() ? 1 : 0;
      else return v;
    }
  }
  int64_t shift() {
    int64_t v = additive();
    for (;;) {
      bool left = accept("<<");
      if (!left && !accept(">>")) return v;
      int64_t r = additive();
      if (r < 0 || r > 63) {
        fail("shift count out of range in #if expression");
        return 0;
      }
      v = left ? wrap(u(v) << r) : (v >> r);
    }
  }
  int64_t additive() {
    int64_t v = multiplicative();
    for (;;) {
      if (accept("+")) v = wrap(u(v) + u(multiplicative()));
      else if (accept("-")) v = wrap(u(v) - u(multiplicative()));
      else return v;
    }
  }
  int64_t multiplicative() {
    int64_t v = unary();
    for (;;) {
      bool mul = accept("*");
      bool div = !mul && accept("/");
      bool mod = !mul && !div && accept("%");
      if (!mul && !div && !mod) return v;
      int64_t r = unary();
      if (mul) {
        v = wrap(u(v) * u(r));
      } else if (r == 0) {
        fail("division by zero in #if expression");
        return 0;
      } else if (r == -1) {
        v = div ? wrap(0 - u(v)) : 0;  // avoids INT64_MIN / -1 overflow
      } else {
        v = div ? v / r : v % r;
      }
    }
  }
  int64_t unary() {
    const Token* t = peek();
    if (t == nullptr || !(t->is("!") || t->is("-") || t->is("+") || t->is("~"))) return primary();
    Nesting level(*this);
    if (!level.ok()) return 0;
    if (accept("!")) return unary() == 0 ? 1 : 0;
    if (accept("-")) return wrap(0 - u(unary()));
    if (accept("+")) return unary();
    if (accept("~")) return wrap(~u(unary()));
    return primary();
  }
  int64_t primary() {
    const Token* t = peek();
    if (t == nullptr) {
      fail("unexpected end of #if expression");
      return 0;
    }
    if (accept("(")) {
      int64_t v = ternary();
      if (!accept(")")) fail("expected ')' in #if expression");
      return v;
    }
    if (t->kind == TokenKind::Number) {
      ++pos_;
      auto v = parsePpInteger(t->text);
      if (!v) {
        --pos_;
        fail("'" + t->text + "' is not an integer constant");
        return 0;
      }
      return *v;
    }
    if (t->kind == TokenKind::Identifier) {  // undefined macro names evaluate to 0, as in C
      ++pos_;
      return 0;
    }
    fail("unexpected '" + t->text + "' in #if expression");
    return 0;
  }

  std::span<const Token> toks_;
  SourceLocation where_;
  DiagnosticEngine& diags_;
  std::size_t pos_ = 0;
  unsigned depth_ = 0;
  bool failed_ = false;
};

}  // namespace

std::optional<int64_t> evaluatePpExpression(std::span<const Token> tokens, SourceLocation where,
                                            DiagnosticEngine& diags) {
  if (tokens.empty()) {
    diags.error(where, "#if with no expression");
    return std::nullopt;
  }
  return ExprParser(tokens, where, diags).run();
}

}  // namespace vs11
