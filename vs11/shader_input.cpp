#include "vs11/shader_input.hpp"

#include <cctype>
#include <cstring>

namespace vs11 {
namespace {

Diagnostic errorAt(const std::string& file, uint32_t line, uint32_t column, std::string message,
                   std::string sourceLine = {}) {
  Diagnostic d;
  d.file = file;
  d.line = line;
  d.column = column;
  d.message = std::move(message);
  d.sourceLine = std::move(sourceLine);
  return d;
}

// A cursor over C text that skips white space and comments and knows its
// line and column.
class CText {
 public:
  explicit CText(std::string_view text) : s_(text) {}

  // Skips white space and comments; false (with `error` set) on an
  // unterminated block comment.
  bool skip(std::string& error) {
    errorLine_ = line_;
    errorColumn_ = column_;
    while (i_ < s_.size()) {
      const char c = s_[i_];
      if (c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v') {
        advance();
      } else if (c == '\n') {
        advance();
      } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '/') {
        while (i_ < s_.size() && s_[i_] != '\n') advance();
      } else if (c == '/' && i_ + 1 < s_.size() && s_[i_ + 1] == '*') {
        const uint32_t line = line_, column = column_;
        advance();
        advance();
        while (i_ + 1 < s_.size() && !(s_[i_] == '*' && s_[i_ + 1] == '/')) advance();
        if (i_ + 1 >= s_.size()) {
          errorLine_ = line;
          errorColumn_ = column;
          error = "the comment opened at line " + std::to_string(line) + ", column " + std::to_string(column) +
                  " is never closed";
          i_ = s_.size();
          return false;
        }
        advance();
        advance();
      } else {
        return true;
      }
    }
    return true;
  }

  bool atEnd() const { return i_ >= s_.size(); }
  // Where the error of the last skip() is.
  uint32_t errorLine() const { return errorLine_; }
  uint32_t errorColumn() const { return errorColumn_; }
  char peek() const { return i_ < s_.size() ? s_[i_] : '\0'; }
  uint32_t line() const { return line_; }
  uint32_t column() const { return column_; }
  void advance() {
    if (s_[i_] == '\n') {
      ++line_;
      column_ = 1;
    } else {
      ++column_;
    }
    ++i_;
  }
  // An identifier or number-like word (letters, digits, '_', and '.' so that
  // "vs.1.1" is one word).
  std::string_view word() {
    const size_t start = i_;
    while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_' || s_[i_] == '.')) {
      advance();
    }
    return s_.substr(start, i_ - start);
  }
  std::string lineText(uint32_t line) const {
    uint32_t n = 1;
    size_t start = 0;
    for (size_t k = 0; k < s_.size() && n < line; ++k) {
      if (s_[k] == '\n') {
        ++n;
        start = k + 1;
      }
    }
    const size_t end = s_.find('\n', start);
    std::string l(s_.substr(start, end == std::string_view::npos ? std::string_view::npos : end - start));
    if (!l.empty() && l.back() == '\r') l.pop_back();
    return l;
  }

 private:
  std::string_view s_;
  size_t i_ = 0;
  uint32_t line_ = 1, column_ = 1;
  uint32_t errorLine_ = 1, errorColumn_ = 1;
};

// A C integer literal (hex or decimal, suffixes u/l): its value, or nullopt
// with a reason.
std::optional<uint64_t> literalValue(std::string_view w, std::string& why) {
  while (!w.empty() && (w.back() == 'u' || w.back() == 'U' || w.back() == 'l' || w.back() == 'L')) w.remove_suffix(1);
  int base = 10;
  if (w.size() > 2 && w[0] == '0' && (w[1] == 'x' || w[1] == 'X')) {
    base = 16;
    w.remove_prefix(2);
  }
  if (w.empty()) {
    why = "is not a number";
    return std::nullopt;
  }
  uint64_t v = 0;
  for (char c : w) {
    int digit = -1;
    if (c >= '0' && c <= '9') digit = c - '0';
    if (base == 16 && c >= 'a' && c <= 'f') digit = c - 'a' + 10;
    if (base == 16 && c >= 'A' && c <= 'F') digit = c - 'A' + 10;
    if (digit < 0) {
      why = "is not a number";
      return std::nullopt;
    }
    v = v * static_cast<uint64_t>(base) + static_cast<uint64_t>(digit);
    if (v > 0xFFFFFFFFull) {
      why = "is above 0xFFFFFFFF: a DWORD holds 32 bits";
      return std::nullopt;
    }
  }
  return v;
}

}  // namespace

std::optional<ShaderFormat> parseShaderFormat(std::string_view name) {
  if (name == "auto") return ShaderFormat::Auto;
  if (name == "text") return ShaderFormat::Text;
  if (name == "bytecode") return ShaderFormat::Bytecode;
  if (name == "c-array") return ShaderFormat::CArray;
  return std::nullopt;
}

ShaderFormat detectShaderFormat(std::string_view bytes) {
  if (bytes.size() >= 4) {
    uint32_t le = 0;
    std::memcpy(&le, bytes.data(), 4);
    const uint32_t be = byteSwapped(le);
    for (uint32_t v : {le, be}) {
      if ((v & 0xFFFE0000u) == 0xFFFE0000u) return ShaderFormat::Bytecode;  // vs (0xFFFE) or ps (0xFFFF) version
    }
    // A control character (other than white space) among the first four
    // bytes: no text, so bytecode whose version the decoder will judge.
    for (size_t i = 0; i < 4; ++i) {
      const auto c = static_cast<unsigned char>(bytes[i]);
      if (c < 0x20 && c != '\t' && c != '\n' && c != '\r' && c != '\f' && c != '\v') return ShaderFormat::Bytecode;
    }
  }
  // The first word after comments and a declaration.
  CText c(bytes);
  std::string ignored;
  bool arraySyntax = false;  // '[', '=' or '{' seen: a declaration
  while (c.skip(ignored) && !c.atEnd()) {
    const char ch = c.peek();
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') {
      const std::string_view w = c.word();
      if (w.size() >= 10 && w[0] == '0' && (w[1] == 'x' || w[1] == 'X')) {
        std::string why;
        const std::optional<uint64_t> v = literalValue(w, why);
        return v && (*v & 0xFFFFFF00u) == 0xFFFE0100u ? ShaderFormat::CArray : ShaderFormat::Text;
      }
      if (std::isdigit(static_cast<unsigned char>(w[0])) || w.rfind("vs", 0) == 0 || w.rfind("VS", 0) == 0) {
        return ShaderFormat::Text;
      }
      continue;  // a declaration word: const, DWORD, a name
    }
    if (ch == '[' || ch == ']' || ch == '=' || ch == '{' || ch == '*') {
      arraySyntax = arraySyntax || ch != '*';
      c.advance();
      continue;
    }
    // An array with no value at all ("= { };") is still an array: its reader says so.
    return arraySyntax && ch == '}' ? ShaderFormat::CArray : ShaderFormat::Text;
  }
  return arraySyntax ? ShaderFormat::CArray : ShaderFormat::Text;
}

DwordArray parseDwordArray(std::string_view text, const std::string& fileName) {
  DwordArray a;
  CText c(text);
  auto fail = [&](uint32_t line, uint32_t column, std::string message) {
    a.diagnostics.push_back(errorAt(fileName, line, column, std::move(message), c.lineText(line)));
    a.words.clear();
    a.positions.clear();
    return a;
  };
  std::string commentError;
  enum class State { Declaration, List, AfterValue, Done };
  State state = State::Declaration;
  bool braced = false;
  uint32_t braceLine = 0, braceColumn = 0;
  while (true) {
    if (!c.skip(commentError)) return fail(c.errorLine(), c.errorColumn(), commentError);
    if (c.atEnd()) break;
    const uint32_t line = c.line(), column = c.column();
    const char ch = c.peek();
    if (state == State::Done) {
      if (ch == ';') {
        c.advance();
        continue;
      }
      return fail(line, column, "stray text after the array's closing brace");
    }
    if (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_') {
      const std::string_view w = c.word();
      const bool number = std::isdigit(static_cast<unsigned char>(w[0])) != 0;
      if (!number) {
        if (state == State::Declaration) continue;  // const, DWORD, static, the array's name
        return fail(line, column, "stray word '" + std::string(w) + "' in the DWORD list");
      }
      if (state == State::AfterValue) return fail(line, column, "a ',' is missing before '" + std::string(w) + "'");
      std::string why;
      const std::optional<uint64_t> v = literalValue(w, why);
      if (!v) return fail(line, column, "'" + std::string(w) + "' " + why);
      if (a.words.size() >= kMaxBytecodeDwords) {
        return fail(line, column, "more than " + std::to_string(kMaxBytecodeDwords) + " DWORDs");
      }
      a.words.push_back(static_cast<uint32_t>(*v));
      a.positions.emplace_back(line, column);
      state = State::AfterValue;
      continue;
    }
    c.advance();
    switch (ch) {
      case '[':  // an array size in the declaration: skip to ']'
        if (state != State::Declaration) return fail(line, column, "stray '[' in the DWORD list");
        while (!c.atEnd() && c.peek() != ']') c.advance();
        if (c.atEnd()) return fail(line, column, "the '[' is never closed");
        c.advance();
        break;
      case '=':
      case '*':
        if (state != State::Declaration) return fail(line, column, std::string("stray '") + ch + "' in the DWORD list");
        break;
      case '{':
        if (state != State::Declaration || braced) return fail(line, column, "a second '{': nested braces are not a DWORD array");
        braced = true;
        braceLine = line;
        braceColumn = column;
        state = State::List;
        break;
      case ',':
        if (state != State::AfterValue) return fail(line, column, "a ',' with no value before it");
        state = State::List;
        break;
      case '}':
        if (!braced) return fail(line, column, "a '}' with no '{' before it");
        state = State::Done;
        break;
      case ';':
        if (braced) return fail(line, column, "a ';' inside the braces opened at line " + std::to_string(braceLine));
        state = State::Done;
        break;
      default:
        return fail(line, column, std::string("stray '") + ch + "' in the DWORD list");
    }
  }
  if (braced && state != State::Done) {
    return fail(braceLine, braceColumn, "the '{' is never closed");
  }
  if (a.words.empty()) return fail(c.line(), c.column(), "no DWORD values found");
  return a;
}

BinaryWords wordsOfBytes(std::string_view bytes) {
  BinaryWords b;
  if (bytes.size() % 4 != 0) {
    b.error = "the file is " + std::to_string(bytes.size()) + " bytes, not a whole number of DWORDs (cut short after DWORD " +
              std::to_string(bytes.size() / 4) + ", byte " + std::to_string(bytes.size() / 4 * 4) + ")";
    return b;
  }
  b.words.resize(bytes.size() / 4);
  if (!bytes.empty()) std::memcpy(b.words.data(), bytes.data(), bytes.size());  // little-endian host
  return b;
}

ShaderInput compileShaderInput(std::string_view bytes, const CompileOptions& options, ShaderFormat format, bool dx8Only) {
  ShaderInput in;
  if (format == ShaderFormat::Auto && bytes.empty()) {
    in.compiled.diagnostics.push_back(
        errorAt(options.fileName, 0, 0, "the file is empty: neither shader text nor bytecode (0 bytes)"));
    return in;
  }
  in.format = format == ShaderFormat::Auto ? detectShaderFormat(bytes) : format;
  if (in.format == ShaderFormat::Text) {
    in.compiled = compile(bytes, options);
    in.annotations = std::string(bytes);
    return in;
  }
  DecodeOptions decode;
  decode.fileName = options.fileName;
  decode.constantCount = options.constantCount;
  decode.errorLimit = options.errorLimit;
  decode.dx8Only = dx8Only;
  if (in.format == ShaderFormat::Bytecode) {
    BinaryWords words = wordsOfBytes(bytes);
    if (!words.error.empty()) {
      in.compiled.diagnostics.push_back(errorAt(options.fileName, 0, 0, words.error));
      return in;
    }
    in.tokens = std::move(words.words);
  } else {
    DwordArray array = parseDwordArray(bytes, options.fileName);
    if (!array.ok()) {
      in.compiled.diagnostics = std::move(array.diagnostics);
      return in;
    }
    in.tokens = std::move(array.words);
    decode.wordPositions = std::move(array.positions);
  }
  DecodeResult r = decodeBytecode(in.tokens, decode);
  in.compiled = std::move(r.compiled);
  in.instructionOffsets = std::move(r.instructionOffsets);
  in.constantNames = std::move(r.constantNames);
  in.annotations = std::move(r.annotations);
  return in;
}

}  // namespace vs11
