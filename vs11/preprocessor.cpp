#include "vs11/preprocessor.hpp"

#include <algorithm>
#include <map>

#include "vs11/lexer.hpp"
#include "vs11/pp_expression.hpp"

namespace vs11 {

std::string stripComments(std::string_view text, uint32_t fileId, DiagnosticEngine& diags) {
  std::string out(text);
  uint32_t line = 1;
  uint32_t col = 1;
  std::size_t i = 0;
  if (out.rfind("\xEF\xBB\xBF", 0) == 0) out.replace(0, 3, "   ");  // UTF-8 byte order mark
  auto advance = [&](std::size_t n, bool blank) {
    for (std::size_t k = 0; k < n && i < out.size(); ++k, ++i) {
      if (out[i] == '\n') {
        ++line;
        col = 1;
      } else {
        ++col;
        if (blank) out[i] = ' ';
      }
    }
  };
  while (i < out.size()) {
    char c = out[i];
    if (c == ';' || (c == '/' && i + 1 < out.size() && out[i + 1] == '/')) {
      while (i < out.size() && out[i] != '\n') advance(1, true);
    } else if (c == '/' && i + 1 < out.size() && out[i + 1] == '*') {
      SourceLocation start{fileId, line, col};
      std::size_t close = out.find("*/", i + 2);
      if (close == std::string::npos) {
        diags.error(start, "unterminated /* comment");
        advance(out.size() - i, true);
      } else {
        advance(close + 2 - i, true);
      }
    } else if (c == '"') {
      advance(1, false);
      while (i < out.size() && out[i] != '"' && out[i] != '\n') advance(1, false);
      if (i < out.size() && out[i] == '"') advance(1, false);
    } else {
      advance(1, false);
    }
  }
  return out;
}

namespace {

struct Macro {
  std::vector<Token> body;
  std::size_t bodyBytes = 0;  // sum of the body's spellings, for maxExpandedBytes
  SourceLocation loc;
};

std::size_t spelledBytes(const std::vector<Token>& tokens) {
  std::size_t n = 0;
  for (const Token& t : tokens) n += t.text.size();
  return n;
}

std::string limitText(std::size_t value, const char* option) {
  return std::to_string(value) + " (PreprocessorOptions::" + option + ")";
}

struct Conditional {
  bool parentActive = true;
  bool active = true;
  bool taken = false;  // some branch of this #if chain has been selected
  bool seenElse = false;
  SourceLocation loc;
};

struct LogicalLine {
  std::string text;
  LineMap map;
  uint32_t firstLine = 0;
};

std::string joinChain(const std::vector<std::string>& chain, const std::string& last) {
  std::string s;
  for (const auto& c : chain) s += c + " -> ";
  return s + last;
}

bool sameTokens(const std::vector<Token>& a, const std::vector<Token>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].kind != b[i].kind || a[i].text != b[i].text) return false;
  return true;
}

class Preprocessor {
 public:
  Preprocessor(const PreprocessorOptions& o, IncludeResolver& r, SourceManager& s, DiagnosticEngine& d)
      : opts_(o), resolver_(r), sources_(s), diags_(d) {}

  void defineFromOptions() {
    for (const auto& def : opts_.defines) {
      uint32_t fid = sources_.addFile("<command line>", def);
      std::string text = def;
      std::size_t eq = text.find('=');
      LineMap map;
      map.addPiece(0, {fid, 1, 1});
      std::vector<Token> toks;
      lexLine(std::string_view(text).substr(0, eq), map, toks, diags_);
      if (toks.size() != 1 || !toks[0].isIdent()) {
        diags_.error({fid, 1, 1}, "invalid -D definition '" + def + "': expected NAME or NAME=VALUE");
        continue;
      }
      Macro m;
      m.loc = toks[0].loc;
      if (eq == std::string::npos) {
        Token one;
        one.kind = TokenKind::Number;
        one.text = "1";
        one.loc = m.loc;
        m.body.push_back(one);
      } else {
        LineMap vmap;
        vmap.addPiece(0, {fid, 1, static_cast<uint32_t>(eq + 2)});
        lexLine(std::string_view(text).substr(eq + 1), vmap, m.body, diags_);
      }
      m.bodyBytes = spelledBytes(m.body);
      macros_[toks[0].text] = std::move(m);
    }
  }

  // The main file: checked against maxFileBytes here; included files in include().
  void processMainFile(const std::string& name, std::string_view text) {
    if (text.size() > opts_.maxFileBytes) {
      uint32_t fid = sources_.addFile(name, "");
      diags_.error({fid, 0, 0}, "file is " + std::to_string(text.size()) + " bytes, over the limit of " +
                                    limitText(opts_.maxFileBytes, "maxFileBytes") + "; it is not read");
      return;
    }
    totalBytes_ = text.size();
    processFile(name, text);
  }

  void processFile(const std::string& name, std::string_view text) {
    uint32_t fid = sources_.addFile(name, text);
    includeStack_.push_back(normalizePath(name));
    std::string clean = stripComments(text, fid, diags_);
    std::vector<Conditional> conds;
    std::size_t pos = 0;
    uint32_t lineNo = 0;
    while (pos <= clean.size()) {
      LogicalLine ll;
      bool more = true;
      std::size_t lineBytes = 0;  // of the whole logical line, also once it is over the limit
      while (more && pos <= clean.size()) {
        std::size_t nl = clean.find('\n', pos);
        std::size_t end = nl == std::string::npos ? clean.size() : nl;
        std::string_view phys = std::string_view(clean).substr(pos, end - pos);
        pos = nl == std::string::npos ? clean.size() + 1 : nl + 1;
        ++lineNo;
        if (ll.firstLine == 0) ll.firstLine = lineNo;
        std::size_t last = phys.find_last_not_of(" \t\r");
        more = last != std::string::npos && phys[last] == '\\';
        if (more) phys = phys.substr(0, last);
        lineBytes += phys.size();
        if (lineBytes > opts_.maxLineBytes) continue;  // reported below; the text is not kept
        ll.map.addPiece(ll.text.size(), {fid, lineNo, 1});
        ll.text += phys;
      }
      if (lineBytes > opts_.maxLineBytes) {
        diags_.error({fid, ll.firstLine, 1}, "line is " + std::to_string(lineBytes) + " bytes long" +
                                                 (lineNo > ll.firstLine ? " with its continuations" : "") +
                                                 ", over the limit of " + limitText(opts_.maxLineBytes, "maxLineBytes") +
                                                 "; it is skipped");
        continue;
      }
      processLine(ll, fid, conds);
    }
    for (const auto& c : conds) diags_.error(c.loc, "unterminated conditional directive (missing #endif)");
    includeStack_.pop_back();
  }

  std::vector<Token> finish(uint32_t lastFile) {
    Token end;
    end.kind = TokenKind::End;
    end.loc = {lastFile, 0, 0};
    out_.push_back(end);
    return std::move(out_);
  }

 private:
  static bool activeNow(const std::vector<Conditional>& conds) { return conds.empty() || conds.back().active; }

  void processLine(const LogicalLine& ll, uint32_t fid, std::vector<Conditional>& conds) {
    std::size_t first = ll.text.find_first_not_of(" \t\r\f\v");
    if (first == std::string::npos) return;
    if (ll.text[first] == '#') {
      directive(ll, fid, conds);
      return;
    }
    if (!activeNow(conds) || tokensCapped_) return;
    std::vector<Token> toks;
    lexLine(ll.text, ll.map, toks, diags_);
    if (toks.empty()) return;
    expandInto(toks, out_, nullptr, 0);
    if (out_.size() > opts_.maxTokens) {
      diags_.error(toks.front().loc, "the preprocessed program exceeds " + limitText(opts_.maxTokens, "maxTokens") +
                                         " tokens; the rest of the input is ignored");
      out_.resize(opts_.maxTokens);
      tokensCapped_ = true;
    }
    Token nl;
    nl.kind = TokenKind::Newline;
    nl.loc = ll.map.locate(ll.text.size());
    out_.push_back(nl);
  }

  void directive(const LogicalLine& ll, uint32_t fid, std::vector<Conditional>& conds) {
    // Lex quietly first: text in skipped blocks and #error messages need not be valid tokens.
    DiagnosticEngine quiet(sources_);
    std::vector<Token> toks;
    lexLine(ll.text, ll.map, toks, quiet);
    if (toks.size() < 2) return;  // the null directive "#"
    const Token& nameTok = toks[1];
    const std::string& name = nameTok.text;
    bool active = activeNow(conds);
    SourceLocation here = toks[0].loc;

    if (name == "if" || name == "ifdef" || name == "ifndef") {
      Conditional c;
      c.parentActive = active;
      c.loc = here;
      bool value = false;
      if (active) {
        if (name == "if") {
          value = evaluateCondition(ll, nameTok);
        } else if (toks.size() < 3 || !toks[2].isIdent()) {
          diags_.error(toks.size() < 3 ? nameTok.loc : toks[2].loc, "#" + name + " expects a macro name");
        } else {
          bool defined = macros_.count(toks[2].text) != 0;
          value = name == "ifdef" ? defined : !defined;
        }
      }
      c.active = active && value;
      c.taken = c.active;
      conds.push_back(c);
      return;
    }
    if (name == "elif" || name == "else" || name == "endif") {
      if (conds.empty()) {
        diags_.error(here, "#" + name + " without #if");
        return;
      }
      Conditional& c = conds.back();
      if (name == "endif") {
        conds.pop_back();
        return;
      }
      if (c.seenElse) {
        diags_.error(here, "#" + name + " after #else");
        c.active = false;
        return;
      }
      if (name == "else") {
        c.seenElse = true;
        c.active = c.parentActive && !c.taken;
      } else {
        c.active = c.parentActive && !c.taken && evaluateCondition(ll, nameTok);
      }
      c.taken = c.taken || c.active;
      return;
    }
    if (!active) return;

    if (name == "define") {
      defineMacro(ll, here);
    } else if (name == "undef") {
      if (toks.size() < 3 || !toks[2].isIdent())
        diags_.error(nameTok.loc, "#undef expects a macro name");
      else
        macros_.erase(toks[2].text);
    } else if (name == "include") {
      include(ll, toks, fid);
    } else if (name == "error" || name == "warning") {
      std::string msg = restOfLine(ll, nameTok);
      diags_.report(name == "error" ? Severity::Error : Severity::Warning, here, "#" + name + (msg.empty() ? "" : " " + msg));
    } else if (name == "pragma" || name == "line") {
      // Accepted and ignored: no pragma changes vs_1_1 assembly; #line is not honoured.
    } else {
      diags_.error(nameTok.loc, "unknown preprocessor directive '#" + name + "'");
    }
  }

  static std::string restOfLine(const LogicalLine& ll, const Token& after) {
    // The directive name is on the first piece of the logical line; find its end by spelling.
    std::size_t at = ll.text.find(after.text, ll.text.find('#'));
    std::string rest = at == std::string::npos ? "" : ll.text.substr(at + after.text.size());
    std::size_t b = rest.find_first_not_of(" \t");
    std::size_t e = rest.find_last_not_of(" \t\r");
    return b == std::string::npos ? "" : rest.substr(b, e - b + 1);
  }

  std::vector<Token> argumentTokens(const LogicalLine& ll) {
    std::vector<Token> toks;
    lexLine(ll.text, ll.map, toks, diags_);
    toks.erase(toks.begin(), toks.begin() + std::min<std::ptrdiff_t>(2, static_cast<std::ptrdiff_t>(toks.size())));
    return toks;
  }

  void defineMacro(const LogicalLine& ll, SourceLocation here) {
    std::vector<Token> toks = argumentTokens(ll);
    if (toks.empty() || !toks[0].isIdent()) {
      diags_.error(toks.empty() ? here : toks[0].loc, "#define expects a macro name");
      return;
    }
    if (toks[0].text == "defined") {
      diags_.error(toks[0].loc, "'defined' cannot be used as a macro name");
      return;
    }
    if (toks.size() > 1 && toks[1].is("(") && !toks[1].spaceBefore) {
      diags_.error(toks[1].loc, "function-like macros are not supported; only object-like #define NAME value");
      return;
    }
    Macro m;
    m.loc = toks[0].loc;
    m.body.assign(toks.begin() + 1, toks.end());
    m.bodyBytes = spelledBytes(m.body);
    auto it = macros_.find(toks[0].text);
    if (it != macros_.end() && !sameTokens(it->second.body, m.body))
      diags_.warning(toks[0].loc, "macro '" + toks[0].text + "' redefined");
    macros_[toks[0].text] = std::move(m);
  }

  bool evaluateCondition(const LogicalLine& ll, const Token& nameTok) {
    std::vector<Token> toks = argumentTokens(ll);
    std::vector<Token> resolved;
    for (std::size_t i = 0; i < toks.size(); ++i) {
      if (toks[i].isIdent() && toks[i].text == "defined") {
        std::size_t j = i + 1;
        bool paren = j < toks.size() && toks[j].is("(");
        if (paren) ++j;
        if (j >= toks.size() || !toks[j].isIdent() || (paren && (j + 1 >= toks.size() || !toks[j + 1].is(")")))) {
          diags_.error(toks[i].loc, "'defined' expects a macro name");
          return false;
        }
        Token v = toks[i];
        v.kind = TokenKind::Number;
        v.text = macros_.count(toks[j].text) != 0 ? "1" : "0";
        resolved.push_back(v);
        i = paren ? j + 1 : j;
      } else {
        resolved.push_back(toks[i]);
      }
    }
    std::vector<Token> expanded;
    expandInto(resolved, expanded, nullptr, 0);
    auto v = evaluatePpExpression(expanded, nameTok.loc, diags_);
    return v.has_value() && *v != 0;
  }

  void include(const LogicalLine& ll, const std::vector<Token>& toks, uint32_t fid) {
    const Token& nameTok = toks[1];
    std::string requested;
    bool angled = false;
    if (toks.size() >= 3 && toks[2].kind == TokenKind::String) {
      requested = toks[2].text;
    } else if (toks.size() >= 3 && toks[2].is("<")) {
      std::size_t open = ll.text.find('<');
      std::size_t close = ll.text.find('>', open);
      if (close != std::string::npos) requested = ll.text.substr(open + 1, close - open - 1);
      angled = true;
    }
    if (requested.empty()) {
      diags_.error(toks.size() >= 3 ? toks[2].loc : nameTok.loc, "#include expects \"file\" or <file>");
      return;
    }
    // Each inclusion counts, repeats too: a file that includes another twice, which includes
    // another twice, ... would otherwise open 2^maxIncludeDepth files. Checked before any
    // lookup, so that the refusals past the limit cost nothing.
    if (includeCount_ >= opts_.maxIncludes) {
      diags_.error(toks[2].loc, "#include of '" + requested + "' refused: more than " +
                                     limitText(opts_.maxIncludes, "maxIncludes") + " files included");
      return;
    }
    std::vector<std::string> candidates;
    if (!angled) candidates.push_back(siblingPath(sources_.fileName(fid), requested));
    for (const auto& dir : opts_.includePaths) candidates.push_back(normalizePath(dir + "/" + requested));
    for (const auto& cand : candidates) {
      auto text = resolver_.read(cand);
      if (!text) continue;
      if (std::find(includeStack_.begin(), includeStack_.end(), cand) != includeStack_.end()) {
        diags_.error(toks[2].loc, "recursive #include of '" + requested + "' refused: " + joinChain(includeStack_, cand));
        return;
      }
      if (includeStack_.size() >= opts_.maxIncludeDepth) {
        diags_.error(toks[2].loc, "#include nested too deeply (limit " + std::to_string(opts_.maxIncludeDepth) +
                                       "): " + joinChain(includeStack_, cand));
        return;
      }
      if (text->size() > opts_.maxFileBytes) {
        diags_.error(toks[2].loc, "#include of '" + requested + "' refused: " + cand + " is " +
                                       std::to_string(text->size()) + " bytes, over the limit of " +
                                       limitText(opts_.maxFileBytes, "maxFileBytes"));
        return;
      }
      if (text->size() > opts_.maxTotalBytes - std::min(totalBytes_, opts_.maxTotalBytes)) {
        diags_.error(toks[2].loc, "#include of '" + requested + "' refused: the files read would total " +
                                       std::to_string(totalBytes_ + text->size()) + " bytes, over the limit of " +
                                       limitText(opts_.maxTotalBytes, "maxTotalBytes"));
        return;
      }
      ++includeCount_;
      totalBytes_ += text->size();
      processFile(cand, *text);
      return;
    }
    std::string searched;
    for (const auto& c : candidates) searched += (searched.empty() ? "" : ", ") + c;
    diags_.error(toks[2].loc, "cannot open include file '" + requested + "' (searched: " + searched + ")");
  }

  // Expands macros of `in` onto `out`. A macro is never re-expanded inside its own expansion
  // (the `expanding_` stack); total output and nesting are capped. Expanded tokens take the
  // location of the outermost use so diagnostics point at the line that used the macro.
  void expandInto(const std::vector<Token>& in, std::vector<Token>& out, const SourceLocation* useLoc, std::size_t depth) {
    for (const Token& t : in) {
      if (capped_) return;
      if (t.isIdent()) {
        auto it = macros_.find(t.text);
        if (it != macros_.end() && std::find(expanding_.begin(), expanding_.end(), t.text) == expanding_.end()) {
          SourceLocation loc = useLoc != nullptr ? *useLoc : t.loc;
          expandedCount_ += it->second.body.size();
          expandedBytes_ += it->second.bodyBytes;
          std::string refused;
          if (expandedCount_ > opts_.maxExpandedTokens)
            refused = "the expansion limit of " + limitText(opts_.maxExpandedTokens, "maxExpandedTokens") + " tokens";
          else if (expandedBytes_ > opts_.maxExpandedBytes)
            refused = "the expansion limit of " + limitText(opts_.maxExpandedBytes, "maxExpandedBytes") + " bytes";
          else if (depth >= opts_.maxMacroNesting)
            refused = "the expansion limit of " + limitText(opts_.maxMacroNesting, "maxMacroNesting") + " nested macros";
          if (!refused.empty()) {
            diags_.error(loc, "macro expansion of '" + t.text + "' exceeds " + refused +
                                  "; the rest of the input is not expanded");
            capped_ = true;
            return;
          }
          std::vector<Token> body = it->second.body;
          for (auto& b : body) b.loc = loc;
          if (!body.empty()) body.front().spaceBefore = t.spaceBefore;
          expanding_.push_back(t.text);
          expandInto(body, out, &loc, depth + 1);
          expanding_.pop_back();
          continue;
        }
      }
      out.push_back(t);
      if (useLoc != nullptr) out.back().loc = *useLoc;
    }
  }

  const PreprocessorOptions& opts_;
  IncludeResolver& resolver_;
  SourceManager& sources_;
  DiagnosticEngine& diags_;
  std::map<std::string, Macro> macros_;
  std::vector<std::string> expanding_;
  std::vector<std::string> includeStack_;
  std::vector<Token> out_;
  std::size_t expandedCount_ = 0;
  std::size_t expandedBytes_ = 0;
  bool capped_ = false;         // an expansion limit was hit: no more expansion output
  bool tokensCapped_ = false;   // maxTokens was hit: no more lines are read
  std::size_t totalBytes_ = 0;  // of all files read so far
  unsigned includeCount_ = 0;
};

}  // namespace

std::vector<Token> preprocess(const std::string& fileName, std::string_view text,
                              const PreprocessorOptions& options, IncludeResolver& resolver,
                              SourceManager& sources, DiagnosticEngine& diags) {
  Preprocessor pp(options, resolver, sources, diags);
  pp.defineFromOptions();
  uint32_t mainId = static_cast<uint32_t>(sources.fileCount());
  pp.processMainFile(fileName, text);
  return pp.finish(mainId);
}

}  // namespace vs11
