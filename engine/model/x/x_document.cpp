#include "engine/model/x/x_document.hpp"

#include <zlib.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>

#include "engine/util/text_file.hpp"

namespace skinview::model::x {
namespace {

// One token of either encoding, as the object parser sees it.
enum class Kind { Name, String, Number, Guid, OpenBrace, CloseBrace, Separator, Template, Other, End };

struct Token {
  Kind kind = Kind::End;
  std::string text;  // Name, String
  double number = 0.0;
  XWhere where;
};

// Inflates an MSZIP payload (after the 16-byte header). Every block is raw
// deflate with the previous 32 KiB of output as its dictionary.
Result<std::string> inflateMszip(std::string_view data, const std::string& file, const XLimits& limits) {
  auto fail = [&](size_t at, const std::string& m) {
    return makeError(file + ": byte " + std::to_string(at + 16) + " (compressed data): " + m);
  };
  if (data.size() < 4) return fail(0, "the compressed file ends before its size");
  uint32_t total = 0;
  std::memcpy(&total, data.data(), 4);
  if (total < 16 || total - 16 > limits.maxDecompressedBytes) {
    return fail(0, "it claims " + std::to_string(total) + " bytes uncompressed; the limit is " +
                       formatByteCount(limits.maxDecompressedBytes));
  }
  std::string out;
  out.reserve(total - 16);
  size_t pos = 4;
  while (pos < data.size()) {
    if (pos + 6 > data.size()) return fail(pos, "a block header is cut short");
    uint16_t usize = 0, csize = 0;
    std::memcpy(&usize, data.data() + pos, 2);
    std::memcpy(&csize, data.data() + pos + 2, 2);
    if (data[pos + 4] != 'C' || data[pos + 5] != 'K') return fail(pos + 4, "a block does not start with \"CK\"");
    if (csize < 2 || pos + 4 + csize > data.size()) return fail(pos, "a block's " + std::to_string(csize) + " bytes run past the end");
    if (out.size() + usize > total - 16) return fail(pos, "the blocks hold more than the " + std::to_string(total) + " bytes claimed");
    z_stream z{};
    if (inflateInit2(&z, -15) != Z_OK) return fail(pos, "zlib cannot start");
    const size_t dict = std::min<size_t>(out.size(), 32768);
    if (dict > 0 &&
        inflateSetDictionary(&z, reinterpret_cast<const Bytef*>(out.data() + out.size() - dict), static_cast<uInt>(dict)) != Z_OK) {
      inflateEnd(&z);
      return fail(pos, "zlib refuses the block's dictionary");
    }
    const size_t start = out.size();
    out.resize(start + usize);
    z.next_in = reinterpret_cast<Bytef*>(const_cast<char*>(data.data() + pos + 6));
    z.avail_in = static_cast<uInt>(csize - 2);
    z.next_out = reinterpret_cast<Bytef*>(out.data() + start);
    z.avail_out = usize;
    const int rc = inflate(&z, Z_FINISH);
    const size_t got = usize - z.avail_out;
    inflateEnd(&z);
    if ((rc != Z_STREAM_END && rc != Z_OK && rc != Z_BUF_ERROR) || got != usize) {
      return fail(pos, "a block does not inflate to its " + std::to_string(usize) + " bytes (zlib: " +
                           (z.msg ? z.msg : std::to_string(rc)) + ")");
    }
    pos += 4 + csize;
  }
  if (out.size() != total - 16) {
    return fail(pos, "the blocks inflate to " + std::to_string(out.size()) + " bytes, not the " +
                         std::to_string(total - 16) + " claimed");
  }
  return out;
}

bool isWordChar(char c) {
  return !(std::isspace(static_cast<unsigned char>(c)) || c == '{' || c == '}' || c == '[' || c == ']' || c == '<' ||
           c == '>' || c == '(' || c == ')' || c == ',' || c == ';' || c == '"');
}

Result<std::vector<Token>> tokenizeText(std::string_view s, const std::string& file, const XLimits& limits) {
  std::vector<Token> out;
  uint64_t line = 1;
  size_t i = 0;
  auto at = [&] { return XWhere{false, line}; };
  while (i < s.size()) {
    const char c = s[i];
    if (c == '\n') {
      ++line;
      ++i;
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      ++i;
    } else if (c == '#' || (c == '/' && i + 1 < s.size() && s[i + 1] == '/')) {
      while (i < s.size() && s[i] != '\n') ++i;
    } else if (c == '{' || c == '}') {
      out.push_back({c == '{' ? Kind::OpenBrace : Kind::CloseBrace, {}, 0.0, at()});
      ++i;
    } else if (c == ',' || c == ';') {
      out.push_back({Kind::Separator, {}, 0.0, at()});
      ++i;
    } else if (c == '<') {
      const size_t end = s.find('>', i);
      if (end == std::string_view::npos) return makeError(file + ": line " + std::to_string(line) + ": a GUID's '<' is never closed");
      out.push_back({Kind::Guid, std::string(s.substr(i + 1, end - i - 1)), 0.0, at()});
      i = end + 1;
    } else if (c == '"') {
      const size_t end = s.find('"', i + 1);
      if (end == std::string_view::npos) return makeError(file + ": line " + std::to_string(line) + ": a string is never closed");
      if (end - i - 1 > limits.maxStringBytes) {
        return makeError(file + ": line " + std::to_string(line) + ": a string longer than the limit of " +
                         std::to_string(limits.maxStringBytes) + " bytes");
      }
      Token t{Kind::String, std::string(s.substr(i + 1, end - i - 1)), 0.0, at()};
      for (char ch : t.text) line += ch == '\n' ? 1 : 0;
      out.push_back(std::move(t));
      i = end + 1;
    } else if (c == '[' || c == ']' || c == '(' || c == ')' || c == '>') {
      out.push_back({Kind::Other, std::string(1, c), 0.0, at()});
      ++i;
    } else {
      const size_t start = i;
      while (i < s.size() && isWordChar(s[i])) ++i;
      const std::string word(s.substr(start, i - start));
      if (word.size() > limits.maxStringBytes) {
        return makeError(file + ": line " + std::to_string(line) + ": a word longer than the limit of " +
                         std::to_string(limits.maxStringBytes) + " bytes");
      }
      const char f = word[0];
      char* end = nullptr;
      std::string lower = word;
      for (char& ch : lower) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      // "nan" and "inf" as some exporters print them: numbers, which the
      // model layer then refuses as not finite, naming the member.
      const bool special = lower == "nan" || lower == "-nan" || lower == "inf" || lower == "-inf" || lower == "+inf" ||
                           lower == "infinity" || lower == "-infinity";
      const bool numeric = special || std::isdigit(static_cast<unsigned char>(f)) || f == '-' || f == '+' || f == '.';
      const double v = numeric ? std::strtod(word.c_str(), &end) : 0.0;
      if (numeric && end == word.c_str() + word.size()) {
        out.push_back({Kind::Number, {}, v, at()});
      } else if (numeric) {
        // Not a number ("..." in a template's restriction list): a word, which
        // data objects refuse where they expect a value.
        out.push_back({Kind::Other, word, 0.0, at()});
      } else if (word == "template") {
        out.push_back({Kind::Template, word, 0.0, at()});
      } else {
        out.push_back({Kind::Name, word, 0.0, at()});
      }
    }
    if (out.size() > limits.maxValues) return makeError(file + ": more than " + std::to_string(limits.maxValues) + " tokens, the limit");
  }
  out.push_back({Kind::End, {}, 0.0, at()});
  return out;
}

Result<std::vector<Token>> tokenizeBinary(std::string_view s, uint32_t floatBits, const std::string& file,
                                          const XLimits& limits) {
  std::vector<Token> out;
  size_t p = 0;
  auto fail = [&](size_t at, const std::string& m) {
    return makeError(file + ": byte " + std::to_string(at + 16) + ": " + m);
  };
  auto dword = [&](size_t at, uint32_t& v) {
    if (at + 4 > s.size()) return false;
    std::memcpy(&v, s.data() + at, 4);
    return true;
  };
  const size_t floatBytes = floatBits == 64 ? 8 : 4;
  while (p + 2 <= s.size()) {
    const size_t at = p;
    uint16_t id = 0;
    std::memcpy(&id, s.data() + p, 2);
    p += 2;
    const XWhere where{true, at + 16};
    uint32_t n = 0;
    switch (id) {
      case 1:
      case 2: {
        if (!dword(p, n)) return fail(at, "a name or string token is cut short");
        if (n > limits.maxStringBytes) return fail(at, "a name of " + std::to_string(n) + " bytes, over the limit of " + std::to_string(limits.maxStringBytes));
        if (p + 4 + n > s.size()) return fail(at, "a name or string of " + std::to_string(n) + " bytes runs past the end");
        out.push_back({id == 1 ? Kind::Name : Kind::String, std::string(s.substr(p + 4, n)), 0.0, where});
        p += 4 + n;
        break;
      }
      case 3:
        if (!dword(p, n)) return fail(at, "an integer token is cut short");
        out.push_back({Kind::Number, {}, static_cast<double>(n), where});
        p += 4;
        break;
      case 5:
        if (p + 16 > s.size()) return fail(at, "a GUID token is cut short");
        out.push_back({Kind::Guid, {}, 0.0, where});
        p += 16;
        break;
      case 6:
      case 7: {
        if (!dword(p, n)) return fail(at, "a list token is cut short");
        const size_t each = id == 6 ? 4 : floatBytes;
        if (n > limits.maxValues || out.size() + n > limits.maxValues) {
          return fail(at, "a list of " + std::to_string(n) + " values takes the file past the limit of " + std::to_string(limits.maxValues));
        }
        if (p + 4 + size_t{n} * each > s.size()) return fail(at, "a list of " + std::to_string(n) + " values runs past the end");
        for (uint32_t k = 0; k < n; ++k) {
          const char* v = s.data() + p + 4 + size_t{k} * each;
          double value = 0.0;
          if (id == 6) {
            uint32_t u = 0;
            std::memcpy(&u, v, 4);
            value = u;
          } else if (each == 8) {
            std::memcpy(&value, v, 8);
          } else {
            float f = 0.0f;
            std::memcpy(&f, v, 4);
            value = f;
          }
          out.push_back({Kind::Number, {}, value, XWhere{true, at + 16 + 6 + size_t{k} * each}});
        }
        p += 4 + size_t{n} * each;
        break;
      }
      case 10: out.push_back({Kind::OpenBrace, {}, 0.0, where}); break;
      case 11: out.push_back({Kind::CloseBrace, {}, 0.0, where}); break;
      case 19:
      case 20: out.push_back({Kind::Separator, {}, 0.0, where}); break;
      case 31: out.push_back({Kind::Template, "template", 0.0, where}); break;
      default:
        if ((id >= 12 && id <= 18) || (id >= 40 && id <= 53)) {
          out.push_back({Kind::Other, {}, 0.0, where});
          break;
        }
        return fail(at, "token id " + std::to_string(id) + " is not a .x binary token");
    }
    if (out.size() > limits.maxValues) return fail(at, "more than " + std::to_string(limits.maxValues) + " tokens, the limit");
  }
  if (p != s.size()) return fail(p, "a token is cut short at the end of the file");
  out.push_back({Kind::End, {}, 0.0, XWhere{true, s.size() + 16}});
  return out;
}

class ObjectParser {
 public:
  ObjectParser(const std::vector<Token>& t, const std::string& file, const XLimits& limits)
      : t_(t), file_(file), limits_(limits) {}

  Result<XDocument> parse(XDocument doc) {
    while (t_[i_].kind != Kind::End) {
      const Token& k = t_[i_];
      if (k.kind == Kind::Template) {
        if (auto ok = skipTemplate(doc); !ok) return ok.failure();
      } else if (k.kind == Kind::Name) {
        Result<XObject> o = object(1);
        if (!o) return o.failure();
        doc.objects.push_back(std::move(o).value());
      } else if (k.kind == Kind::Separator) {
        ++i_;
      } else {
        return fail(k.where, "expected a template or a data object at the top level");
      }
    }
    return doc;
  }

 private:
  Error fail(const XWhere& w, const std::string& m) const { return makeError(file_ + ": " + w.text() + ": " + m); }

  // template Name { <guid> members... } skipped by its braces.
  Result<void> skipTemplate(XDocument& doc) {
    const XWhere start = t_[i_].where;
    ++i_;
    if (t_[i_].kind != Kind::Name) return fail(start, "a template without a name");
    doc.templates.push_back(t_[i_].text);
    ++i_;
    if (t_[i_].kind != Kind::OpenBrace) return fail(t_[i_].where, "template " + doc.templates.back() + ": expected '{'");
    int depth = 0;
    do {
      if (t_[i_].kind == Kind::End) return fail(start, "template " + doc.templates.back() + " is never closed");
      if (t_[i_].kind == Kind::OpenBrace) ++depth;
      if (t_[i_].kind == Kind::CloseBrace) --depth;
      ++i_;
    } while (depth > 0);
    return {};
  }

  // Type [Name] { [<guid>] (values | objects | { Name })* }
  Result<XObject> object(uint32_t depth) {
    XObject o;
    o.type = t_[i_].text;
    o.where = t_[i_].where;
    ++i_;
    if (depth > limits_.maxDepth) return fail(o.where, o.type + " nests deeper than " + std::to_string(limits_.maxDepth) + " levels, the limit");
    if (t_[i_].kind == Kind::Name) {
      o.name = t_[i_].text;
      ++i_;
    }
    if (t_[i_].kind != Kind::OpenBrace) return fail(t_[i_].where, label(o) + ": expected '{'");
    ++i_;
    if (t_[i_].kind == Kind::Guid) ++i_;
    while (true) {
      const Token& k = t_[i_];
      switch (k.kind) {
        case Kind::End:
          return fail(o.where, label(o) + " is never closed (unbalanced braces)");
        case Kind::CloseBrace: ++i_; return o;
        case Kind::Number:
        case Kind::String:
          if (++values_ > limits_.maxValues) return fail(k.where, "more than " + std::to_string(limits_.maxValues) + " values, the limit");
          o.values.push_back({k.kind == Kind::String, k.number, k.text, k.where});
          ++i_;
          break;
        case Kind::Other:
          if (!k.text.empty()) return fail(k.where, label(o) + ": '" + k.text + "' is not a number");
          ++i_;
          break;
        case Kind::Separator:
        case Kind::Guid: ++i_; break;
        case Kind::OpenBrace: {  // a reference: { Name } or { <guid> } or { Name <guid> }
          const XWhere w = k.where;
          ++i_;
          std::string name;
          if (t_[i_].kind == Kind::Name) name = t_[i_++].text;
          if (t_[i_].kind == Kind::Guid) ++i_;
          if (t_[i_].kind != Kind::CloseBrace) return fail(w, "a reference '{ ... }' that is not '{ Name }'");
          ++i_;
          o.references.push_back({name, w});
          break;
        }
        case Kind::Name: {
          Result<XObject> child = object(depth + 1);
          if (!child) return child.failure();
          o.children.push_back(std::move(child).value());
          break;
        }
        case Kind::Template: return fail(k.where, "a template declaration inside " + o.type);
      }
    }
  }

  const std::vector<Token>& t_;
  const std::string& file_;
  const XLimits& limits_;
  size_t i_ = 0;
  uint64_t values_ = 0;
};

}  // namespace

std::string label(const XObject& o) { return o.type + (o.name.empty() ? "" : " '" + o.name + "'"); }

std::string XWhere::text() const { return (binary ? "byte " : "line ") + std::to_string(at); }

Result<XDocument> readXDocument(std::string_view bytes, const std::string& file, const XLimits& limits) {
  if (bytes.size() > limits.maxFileBytes) {
    return makeError(file + ": " + std::to_string(bytes.size()) + " bytes is over the limit of " +
                     formatByteCount(limits.maxFileBytes) + " for .x files");
  }
  if (bytes.size() < 16 || bytes.substr(0, 4) != "xof ") {
    return makeError(file + ": not a DirectX .x file (it does not start with the 16-byte header \"xof 0303txt 0032\")");
  }
  XDocument doc;
  doc.format = std::string(bytes.substr(8, 4));
  const std::string_view version = bytes.substr(4, 4), floats = bytes.substr(12, 4);
  for (char c : version) {
    if (!std::isdigit(static_cast<unsigned char>(c))) return makeError(file + ": header: version '" + std::string(version) + "' is not 4 digits");
  }
  if (floats == "0032") {
    doc.floatBits = 32;
  } else if (floats == "0064") {
    doc.floatBits = 64;
  } else {
    return makeError(file + ": header: float size '" + std::string(floats) + "' is neither 0032 nor 0064");
  }
  std::string inflated;
  std::string_view content = bytes.substr(16);
  const bool compressed = doc.format == "tzip" || doc.format == "bzip";
  if (compressed) {
    Result<std::string> out = inflateMszip(content, file, limits);
    if (!out) return out.failure();
    inflated = std::move(out).value();
    content = inflated;
  } else if (doc.format != "txt " && doc.format != "bin ") {
    return makeError(file + ": header: format '" + doc.format + "' is none of 'txt ', 'bin ', 'tzip', 'bzip'");
  }
  const bool binary = doc.format == "bin " || doc.format == "bzip";
  Result<std::vector<Token>> tokens =
      binary ? tokenizeBinary(content, doc.floatBits, file, limits) : tokenizeText(content, file, limits);
  if (!tokens) return tokens.failure();
  // Text lines count from the header's line.
  return ObjectParser(*tokens, file, limits).parse(std::move(doc));
}

std::string XReader::where() const {
  const XWhere& w = next_ < o_.values.size() ? o_.values[next_].where : o_.where;
  return file_ + ": " + w.text() + ": " + label(o_) + ": ";
}

Result<double> XReader::number(std::string_view member) {
  if (next_ >= o_.values.size()) return makeError(where() + "the data ends before " + std::string(member));
  const XValue& v = o_.values[next_];
  if (v.isString) return makeError(where() + std::string(member) + " is a string, a number was expected");
  if (!std::isfinite(v.number)) return makeError(where() + std::string(member) + " is not a finite number");
  ++next_;
  return v.number;
}

Result<uint32_t> XReader::count(std::string_view member, uint64_t max) {
  const std::string w = where();
  Result<double> v = number(member);
  if (!v) return v.failure();
  if (*v < 0 || *v != std::floor(*v) || *v > static_cast<double>(max)) {
    char text[32];
    std::snprintf(text, sizeof text, "%.10g", *v);
    return makeError(w + std::string(member) + " " + text + " is not a whole number in 0.." + std::to_string(max));
  }
  return static_cast<uint32_t>(*v);
}

Result<std::string> XReader::string(std::string_view member) {
  if (next_ >= o_.values.size()) return makeError(where() + "the data ends before " + std::string(member));
  const XValue& v = o_.values[next_];
  if (!v.isString) return makeError(where() + std::string(member) + " is a number, a string was expected");
  ++next_;
  return v.string;
}

}  // namespace skinview::model::x
