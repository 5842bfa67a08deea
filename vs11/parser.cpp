#include "vs11/parser.hpp"

#include <cctype>
#include <charconv>
#include <optional>
#include <string>

#include "vs11/pp_expression.hpp"

namespace vs11 {

namespace {

constexpr unsigned kMaxIndexNesting = 32;  // parentheses in a register index, as in c[(2 + (3))]

std::string lower(std::string_view s) {
  std::string r(s);
  for (auto& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

std::optional<float> parseFloat(std::string_view text) {
  if (!text.empty() && (text.back() == 'f' || text.back() == 'F') &&
      !(text.size() > 1 && (text[1] == 'x' || text[1] == 'X')))
    text.remove_suffix(1);
  float v = 0.0f;
  auto [p, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
  if (ec != std::errc() || p != text.data() + text.size() || text.empty()) return std::nullopt;
  return v;
}

std::optional<int32_t> parseDigits(std::string_view s) {
  if (s.empty() || s.size() > 6) return std::nullopt;
  int32_t v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size()) return std::nullopt;
  return v;
}

// Component number of a swizzle/mask letter (xyzw or rgba), or -1.
int componentOf(char c, bool& rgba) {
  switch (c) {
    case 'x': rgba = false; return 0;
    case 'y': rgba = false; return 1;
    case 'z': rgba = false; return 2;
    case 'w': rgba = false; return 3;
    case 'r': rgba = true; return 0;
    case 'g': rgba = true; return 1;
    case 'b': rgba = true; return 2;
    case 'a': rgba = true; return 3;
    default: return -1;
  }
}

struct ParsedOperand {
  SourceLocation loc;
  bool negate = false;
  bool isNumber = false;
  float number = 0.0f;
  RegisterFile file = RegisterFile::Temp;
  int32_t index = 0;
  std::string modifier;  // text after '_' in the register token ("abs", "sat", ...)
  SourceLocation modifierLoc;
  bool bracket = false;
  RelativeAddress relative;
  std::string letters;  // swizzle or mask letters, lower case, without the '.'
  bool hasDot = false;
  SourceLocation dotLoc;
};

struct IndexValue {
  int64_t value = 0;
  bool hasA0 = false;
  RelativeAddress rel;
};

// Cursor over the tokens of one line.
class Line {
 public:
  Line(std::span<const Token> toks, const Token& endTok) : toks_(toks), end_(endTok) {}
  const Token& peek() const { return pos_ < toks_.size() ? toks_[pos_] : end_; }
  const Token& next() { return pos_ < toks_.size() ? toks_[pos_++] : end_; }
  bool atEnd() const { return pos_ >= toks_.size(); }
  bool accept(std::string_view p) {
    if (peek().is(p)) {
      ++pos_;
      return true;
    }
    return false;
  }

 private:
  std::span<const Token> toks_;
  const Token& end_;
  std::size_t pos_ = 0;
};

class Parser {
 public:
  Parser(std::span<const Token> toks, DiagnosticEngine& d) : toks_(toks), diags_(d) {}

  Program run() {
    std::size_t i = 0;
    while (i < toks_.size() && toks_[i].kind != TokenKind::End) {
      std::size_t j = i;
      while (j < toks_.size() && !toks_[j].atLineEnd()) ++j;
      const Token& endTok = j < toks_.size() ? toks_[j] : toks_.back();
      if (j > i) parseLine(toks_.subspan(i, j - i), endTok);
      i = j < toks_.size() && toks_[j].kind == TokenKind::Newline ? j + 1 : j;
    }
    if (!headerSeen_) {
      SourceLocation where = toks_.empty() ? SourceLocation{} : toks_.back().loc;
      diags_.error(where, "missing version header: expected vs_1_1 or vs.1.1");
    }
    return std::move(prog_);
  }

 private:
  bool fail(const Token& at, std::string msg) {
    diags_.error(at.loc, std::move(msg));
    return false;
  }

  // "vs_1_1" / "vs.1.1" spelled by the whole line, or a different version header.
  enum class Header { None, Dx9, Dx8, Other };
  static Header classifyHeader(std::span<const Token> line, std::string& spelled) {
    spelled.clear();
    for (const auto& t : line) spelled += t.text;
    std::string l = lower(spelled);
    if (l == "vs_1_1") return Header::Dx9;
    if (l == "vs.1.1") return Header::Dx8;
    // A known header followed by something else: still the header; the caller reports the rest.
    std::string head = lower(line[0].text);
    if (head == "vs_1_1") {
      spelled = line[0].text;
      return Header::Dx9;
    }
    if (head == "vs" && line.size() > 1 && line[1].text == ".1.1") {
      spelled = line[0].text + line[1].text;
      return Header::Dx8;
    }
    std::string first = lower(line[0].text);
    bool versionLike = (first.rfind("vs_", 0) == 0 || first.rfind("ps_", 0) == 0 || first.rfind("cs_", 0) == 0) ||
                       ((first == "vs" || first == "ps") && line.size() > 1 && line[1].kind == TokenKind::Number);
    return versionLike ? Header::Other : Header::None;
  }

  void parseLine(std::span<const Token> toks, const Token& endTok) {
    std::string spelled;
    Header h = classifyHeader(toks, spelled);
    if (h != Header::None) {
      if (headerSeen_) {
        diags_.error(toks[0].loc, "duplicate version header '" + spelled + "'");
      } else if (h == Header::Other) {
        diags_.error(toks[0].loc, "unsupported shader version '" + spelled + "': expected vs_1_1 or vs.1.1");
      } else {
        prog_.dialect = h == Header::Dx9 ? Dialect::Dx9 : Dialect::Dx8;
        std::size_t used = h == Header::Dx9 ? 1 : 2;
        if (toks.size() > used)
          diags_.error(toks[used].loc, "unexpected '" + toks[used].text + "' after the version header");
      }
      headerSeen_ = true;
      return;
    }
    if (!headerSeen_) {
      diags_.error(toks[0].loc, "missing version header: expected vs_1_1 or vs.1.1 before the first statement");
      headerSeen_ = true;  // report once, then check the rest as vs_1_1
    }
    Line line(toks, endTok);
    const Token& op = line.next();
    if (!op.isIdent()) {
      fail(op, "expected an instruction, found '" + op.text + "'");
      return;
    }
    std::string name = lower(op.text);
    if (name == "dcl" || name.rfind("dcl_", 0) == 0) {
      parseDcl(op, name, line);
      return;
    }
    if (name == "def") {
      parseDef(op, line);
      return;
    }
    std::string base = name.substr(0, name.find('_'));
    auto opcode = findOpcode(base);
    if (!opcode) {
      fail(op, "unknown instruction '" + op.text + "'");
      return;
    }
    if (base.size() != name.size())
      fail(op, "instruction modifier '" + op.text.substr(base.size()) + "' is not supported in vs_1_1");
    instructionSeen_ = true;
    std::vector<ParsedOperand> ops;
    if (!parseOperands(line, ops)) return;
    const OpcodeInfo& info = opcodeInfo(*opcode);
    std::size_t expected = info.sourceCount + (info.hasDest ? 1u : 0u);
    if (ops.size() != expected) {
      fail(op, "'" + std::string(info.name) + "' expects " + std::to_string(expected) + " operand" +
                   (expected == 1 ? "" : "s") + ", got " + std::to_string(ops.size()));
      return;
    }
    Instruction ins;
    ins.opcode = *opcode;
    ins.location = op.loc;
    // An operand error that leaves the meaning clear (mask order, a modifier) keeps the
    // instruction so the validator still checks it; one that does not drops the line.
    std::size_t k = 0;
    bool usable = true;
    if (info.hasDest) {
      usable = toDest(ops[k++], ins.dst) && usable;
      if (!ins.dst.explicitMask) ins.dst.mask = defaultMask(*opcode);
    }
    ins.sourceCount = info.sourceCount;
    for (uint8_t s = 0; s < info.sourceCount; ++s) usable = toSource(ops[k++], ins.src[s]) && usable;
    if (!usable) return;
    prog_.slotCount += info.slots;
    prog_.instructions.push_back(ins);
  }

  bool parseOperands(Line& line, std::vector<ParsedOperand>& ops) {
    if (line.atEnd()) return true;
    for (;;) {
      ParsedOperand p;
      if (!parseOperand(line, p)) return false;
      ops.push_back(std::move(p));
      if (line.atEnd()) return true;
      if (!line.accept(",")) return fail(line.peek(), "expected ',' or end of line, found '" + line.peek().text + "'");
    }
  }

  bool parseOperand(Line& line, ParsedOperand& p) {
    p.loc = line.peek().loc;
    if (line.accept("-")) p.negate = true;
    else line.accept("+");
    const Token& t = line.next();
    if (t.kind == TokenKind::Number) {
      auto v = parseFloat(t.text);
      if (!v) return fail(t, "invalid number '" + t.text + "'");
      p.isNumber = true;
      p.number = p.negate ? -*v : *v;
      return true;
    }
    if (!t.isIdent()) return fail(t, t.atLineEnd() ? "expected an operand" : "expected an operand, found '" + t.text + "'");
    std::string name = lower(t.text);
    std::size_t us = name.find('_');
    if (us != std::string::npos) {
      p.modifier = t.text.substr(us);
      p.modifierLoc = t.loc;
      p.modifierLoc.column += static_cast<uint32_t>(us);
      name.erase(us);
    }
    bool needsBracket = false;
    if (!parseRegisterName(name, p, needsBracket)) return fail(t, "unknown register '" + t.text + "'");
    if (line.accept("[")) {
      p.bracket = true;
      IndexValue v;
      if (!parseIndexSum(line, v)) return false;
      if (!line.accept("]")) return fail(line.peek(), "expected ']'");
      int64_t idx = int64_t{p.index} + v.value;
      if (idx < -100000 || idx > 100000) return fail(t, "register index out of range");
      p.index = static_cast<int32_t>(idx);
      if (v.hasA0) p.relative = v.rel;
    } else if (needsBracket) {
      return fail(t, "register '" + t.text + "' needs an index");
    }
    if (line.peek().is(".")) {
      p.hasDot = true;
      p.dotLoc = line.next().loc;
      const Token& s = line.next();
      if (!s.isIdent()) return fail(s.atLineEnd() ? line.peek() : s, "expected swizzle or write mask letters after '.'");
      p.letters = lower(s.text);
    }
    return true;
  }

  // Register file and number from a lower-cased name; bare "c", "v", "r" need a [index].
  static bool parseRegisterName(const std::string& n, ParsedOperand& p, bool& needsBracket) {
    auto numbered = [&](std::size_t prefix, RegisterFile f) {
      auto idx = parseDigits(std::string_view(n).substr(prefix));
      if (!idx) return false;
      p.file = f;
      p.index = *idx;
      return true;
    };
    if (n == "opos") { p.file = RegisterFile::OutPos; return true; }
    if (n == "ofog") { p.file = RegisterFile::OutFog; return true; }
    if (n == "opts") { p.file = RegisterFile::OutPointSize; return true; }
    if (n.rfind("od", 0) == 0) return numbered(2, RegisterFile::OutColor);
    if (n.rfind("ot", 0) == 0) return numbered(2, RegisterFile::OutTexcoord);
    if (n == "c" || n == "v" || n == "r") {
      p.file = n == "c" ? RegisterFile::Const : n == "v" ? RegisterFile::Input : RegisterFile::Temp;
      p.index = 0;
      needsBracket = true;
      return true;
    }
    if (n.size() < 2) return false;
    switch (n[0]) {
      case 'v': return numbered(1, RegisterFile::Input);
      case 'r': return numbered(1, RegisterFile::Temp);
      case 'c': return numbered(1, RegisterFile::Const);
      case 'a': return numbered(1, RegisterFile::Address);
      default: return false;
    }
  }

  bool parseIndexSum(Line& line, IndexValue& out) {
    int64_t sign = 1;
    if (line.accept("-")) sign = -1;
    for (;;) {
      const Token& at = line.peek();
      IndexValue term;
      if (!parseIndexProduct(line, term)) return false;
      if (term.hasA0) {
        if (out.hasA0) return fail(at, "only one a0.x term is allowed in an index");
        if (sign < 0) return fail(at, "a0.x cannot be subtracted in an index");
        out.hasA0 = true;
        out.rel = term.rel;
      }
      out.value += sign * term.value;
      if (line.accept("+")) sign = 1;
      else if (line.accept("-")) sign = -1;
      else return true;
    }
  }

  bool parseIndexProduct(Line& line, IndexValue& out) {
    const Token& at = line.peek();
    if (!parseIndexFactor(line, out)) return false;
    while (line.accept("*")) {
      IndexValue r;
      if (!parseIndexFactor(line, r)) return false;
      if (out.hasA0 || r.hasA0) return fail(at, "a0.x cannot be scaled in an index");
      out.value *= r.value;
      if (out.value > 100000 || out.value < -100000) return fail(at, "index expression out of range");
    }
    return true;
  }

  bool parseIndexFactor(Line& line, IndexValue& out) {
    const Token& t = line.next();
    if (t.is("(")) {
      // Parentheses nest by recursion: bounded so that "c[((((..." cannot exhaust the stack.
      if (indexNesting_ >= kMaxIndexNesting)
        return fail(t, "index expression nested too deeply (limit " + std::to_string(kMaxIndexNesting) + ")");
      ++indexNesting_;
      bool ok = parseIndexSum(line, out);
      --indexNesting_;
      if (!ok) return false;
      if (!line.accept(")")) return fail(line.peek(), "expected ')' in index");
      return true;
    }
    if (t.kind == TokenKind::Number) {
      auto v = parsePpInteger(t.text);
      if (!v || *v > 100000) return fail(t, "register index must be an integer, found '" + t.text + "'");
      out.value = *v;
      return true;
    }
    if (t.isIdent() && lower(t.text) == "a0") {
      out.hasA0 = true;
      out.rel.present = true;
      out.rel.location = t.loc;
      out.rel.component = 0;
      if (line.accept(".")) {
        const Token& c = line.next();
        bool rgba = false;
        std::string l = lower(c.text);
        if (!c.isIdent() || l.size() != 1 || componentOf(l[0], rgba) < 0)
          return fail(c, "a0 takes a single component, as in a0.x");
        out.rel.component = static_cast<uint8_t>(componentOf(l[0], rgba));
      }
      return true;
    }
    if (t.isIdent()) return fail(t, "only a0.x can index a register, found '" + t.text + "'");
    return fail(t, t.atLineEnd() ? "incomplete index expression" : "unexpected '" + t.text + "' in index");
  }

  bool toSource(const ParsedOperand& p, SourceOperand& s) {
    s.location = p.loc;
    if (p.isNumber) {
      diags_.error(p.loc, "expected a source register, found a number (use def to make constants)");
      return false;
    }
    s.file = p.file;
    s.index = p.index;
    s.negate = p.negate;
    s.relative = p.relative;
    if (!p.modifier.empty())
      diags_.error(p.modifierLoc, "source modifier '" + p.modifier + "' is not supported in vs_1_1; only negation (-) is");
    if (p.bracket && !p.relative.present && p.file != RegisterFile::Const)
      diags_.error(p.loc, "only constant registers can be indexed with [...]");
    if (p.hasDot) {
      bool rgba = false, first = true, mixed = false, firstRgba = false;
      if (p.letters.empty() || p.letters.size() > 4) {
        diags_.error(p.dotLoc, "invalid swizzle '." + p.letters + "'");
        return false;
      }
      for (std::size_t i = 0; i < 4; ++i) {
        char c = p.letters[std::min(i, p.letters.size() - 1)];
        int comp = componentOf(c, rgba);
        if (comp < 0) {
          diags_.error(p.dotLoc, "invalid swizzle '." + p.letters + "': letters are x y z w (or r g b a)");
          return false;
        }
        if (first) firstRgba = rgba;
        else if (rgba != firstRgba) mixed = true;
        first = false;
        s.swizzle[i] = static_cast<uint8_t>(comp);
      }
      if (mixed) diags_.error(p.dotLoc, "swizzle '." + p.letters + "' mixes xyzw and rgba letters");
    }
    return true;
  }

  bool toDest(const ParsedOperand& p, DestOperand& d) {
    d.location = p.loc;
    if (p.isNumber) {
      diags_.error(p.loc, "expected a destination register, found a number");
      return false;
    }
    d.file = p.file;
    d.index = p.index;
    if (p.negate) diags_.error(p.loc, "a destination register cannot be negated");
    if (!p.modifier.empty())
      diags_.error(p.modifierLoc, "destination modifier '" + p.modifier + "' is not supported in vs_1_1");
    if (p.bracket) diags_.error(p.loc, "a destination register cannot be indexed");
    if (p.hasDot) {
      d.explicitMask = true;
      d.maskLocation = p.dotLoc;
      uint8_t mask = 0;
      int last = -1;
      bool rgba = false, ordered = true;
      for (char c : p.letters) {
        int comp = componentOf(c, rgba);
        if (comp < 0) {
          diags_.error(p.dotLoc, "invalid write mask '." + p.letters + "': letters are x y z w (or r g b a)");
          return false;
        }
        if (comp <= last) ordered = false;
        last = comp;
        mask = static_cast<uint8_t>(mask | (1u << comp));
      }
      if (!ordered || p.letters.size() > 4)
        diags_.error(p.dotLoc, "write mask '." + p.letters + "' must list components in xyzw order, each at most once");
      d.mask = mask;
    }
    return true;
  }

  void parseDcl(const Token& op, const std::string& name, Line& line) {
    if (instructionSeen_) diags_.error(op.loc, "dcl must come before the first instruction");
    if (prog_.dialect == Dialect::Dx8)
      diags_.warning(op.loc, "dcl is not part of the DX8 vs.1.1 dialect; it is honoured anyway");
    std::string usageText = name.size() > 4 ? name.substr(4) : "";
    std::size_t digits = usageText.find_first_of("0123456789");
    std::string usageName = usageText.substr(0, digits);
    auto usage = findUsage(usageName);
    if (usageText.empty() || !usage) {
      fail(op, usageText.empty() ? "dcl needs a usage, as in dcl_position or dcl_texcoord0"
                                 : "unknown dcl usage '" + usageName + "'");
      return;
    }
    uint32_t usageIndex = 0;
    if (digits != std::string::npos) {
      auto idx = parseDigits(std::string_view(usageText).substr(digits));
      if (!idx || *idx > static_cast<int32_t>(kMaxUsageIndex)) {
        fail(op, "dcl usage index must be 0..15 in '" + op.text + "'");
        return;
      }
      usageIndex = static_cast<uint32_t>(*idx);
    }
    std::vector<ParsedOperand> ops;
    if (!parseOperands(line, ops)) return;
    if (ops.size() != 1) {
      fail(op, "dcl expects 1 operand, got " + std::to_string(ops.size()));
      return;
    }
    const ParsedOperand& p = ops[0];
    if (p.isNumber || p.file != RegisterFile::Input || p.bracket || p.negate || !p.modifier.empty()) {
      diags_.error(p.loc, "dcl expects an input register v0..v15");
      return;
    }
    Declaration d;
    d.usage = *usage;
    d.usageIndex = usageIndex;
    d.reg = p.index;
    d.location = op.loc;
    prog_.declarations.push_back(d);
  }

  void parseDef(const Token& op, Line& line) {
    std::vector<ParsedOperand> ops;
    if (!parseOperands(line, ops)) return;
    if (ops.size() != 5) {
      fail(op, "def expects 5 operands (cN, x, y, z, w), got " + std::to_string(ops.size()));
      return;
    }
    const ParsedOperand& r = ops[0];
    if (r.isNumber || r.file != RegisterFile::Const || r.relative.present || r.negate || r.hasDot || !r.modifier.empty()) {
      diags_.error(r.loc, "def expects a constant register cN as its first operand");
      return;
    }
    DefConstant d;
    d.reg = r.index;
    d.location = r.loc;
    for (std::size_t i = 0; i < 4; ++i) {
      if (!ops[i + 1].isNumber) {
        diags_.error(ops[i + 1].loc, "def expects a number");
        return;
      }
      d.value[i] = ops[i + 1].number;
    }
    prog_.defs.push_back(d);
  }

  std::span<const Token> toks_;
  DiagnosticEngine& diags_;
  Program prog_;
  bool headerSeen_ = false;
  bool instructionSeen_ = false;
  unsigned indexNesting_ = 0;  // open '(' of the index being parsed
};

}  // namespace

Program parseProgram(std::span<const Token> tokens, DiagnosticEngine& diags) { return Parser(tokens, diags).run(); }

}  // namespace vs11
