// Peer check of vs11's bytecode against MojoShader (Debian libmojoshader-dev,
// a test-time dependency of this executable only; never of vs11 or skinview).
// For each repository shader that vs11::compile accepts:
//   a) MOJOSHADER_parse accepts the stream vs11::encodeBytecode writes (no
//      annotations: the plain Microsoft layout) with its GLSL profile (which
//      translates every instruction) and with its D3D profile (a
//      disassembler); the D3D profile's text, compiled by vs11, is our
//      program instruction for instruction, so MojoShader reads every token
//      as we meant it;
//   b) MOJOSHADER_assemble of vs11::programText writes our tokens, comment
//      tokens aside.
// A refusal or difference of MojoShader's own (a peer limitation, not our
// error) is listed in a table with the exact text or token expected, so a
// change on either side fails the test instead of being skipped. Each check
// prints one line per shader for the CI log.
#include <gtest/gtest.h>
#include <mojoshader.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "vs11/assemble.hpp"
#include "vs11/bytecode.hpp"
#include "vs11/disassembler.hpp"

namespace {

namespace fs = std::filesystem;
using Key = std::pair<std::string, std::string>;  // file, our line (or DWORD index)

// MojoShader's GLSL profile wants a constant table (CTAB) to size the array
// c[a0.x + n] indexes; Microsoft's assembler writes none for vs_1_1, nor do
// we. Its D3D profile ignores the CTAB, so check a) still reads these.
constexpr const char* kNoCtab = "relative addressing unsupported without a CTAB";
// MojoShader's assembler writes the vs_2_0 relative-address token after
// c[a0.x + n] for vs_1_x too (mojoshader_assembler.c,
// parse_source_token_maybe_relative), where D3D has none (a0.x implied); its
// re-reading of its own output then goes out of step at the next token.
// Check b) then compares the program with those operands made absolute, and
// check a) covers the relative bit.
constexpr const char* kAsmRelative = "instruction token high bit must be zero";

// File -> the text every error must contain (GLSL-profile parse of our
// stream), or the text of the assembler's first error (the rest cascade).
const std::map<std::string, const char*> kParseRefusals = {
    {"compare/sdk_skinmesh4.vsh", kNoCtab}, {"data/skin2_dx8.vsh", kNoCtab}, {"data/skin2_dx9.vsh", kNoCtab},
    {"skin/skin1_dx9.vsh", kNoCtab},        {"skin/skin2_dx8.vsh", kNoCtab}, {"skin/skin2_dx9.vsh", kNoCtab},
    {"skin/skin3_dx9.vsh", kNoCtab},        {"skin/skin4_dx8.vsh", kNoCtab}, {"skin/skin4_dx9.vsh", kNoCtab},
    {"skin/skin8_dx9.vsh", kNoCtab},
};
const std::map<std::string, const char*> kAssembleFailures = {
    {"compare/sdk_skinmesh4.vsh", kAsmRelative}, {"data/skin2_dx8.vsh", kAsmRelative},
    {"data/skin2_dx9.vsh", kAsmRelative},        {"skin/skin1_dx9.vsh", kAsmRelative},
    {"skin/skin2_dx8.vsh", kAsmRelative},        {"skin/skin2_dx9.vsh", kAsmRelative},
    {"skin/skin3_dx9.vsh", kAsmRelative},        {"skin/skin4_dx8.vsh", kAsmRelative},
    {"skin/skin4_dx9.vsh", kAsmRelative},        {"skin/skin8_dx9.vsh", kAsmRelative},
};
// Differences between MojoShader and us, none at present: the one there was
// (a DX8 `oFog.x` written with mask .x by us, .xyzw by MojoShader, Microsoft's
// tools and Wine's tests) made our writer give the scalar oFog and oPts the
// full mask too.
//   a) (file, our instruction) -> MojoShader's reading of it;
//   b) (file, DWORD index, comments stripped) -> {ours, MojoShader's}.
const std::map<Key, std::string> kReadDifferences = {};
const std::map<Key, std::pair<uint32_t, uint32_t>> kTokenDifferences = {};

struct Shader {
  std::string name;  // "<folder>/<file>", the key of the tables
  vs11::Program program;
  std::vector<uint32_t> tokens;  // ours
};

vs11::CompileResult compileText(const std::string& text, const std::string& fileName) {
  vs11::CompileOptions options;
  options.fileName = fileName;  // #include "..." resolves beside the file
  return vs11::compile(text, options);
}

// The shaders under test; files vs11::compile refuses are counted, not checked.
struct Corpus {
  std::vector<Shader> shaders;
  std::size_t refused = 0;
};
const Corpus& corpus() {
  static const Corpus c = [] {
    Corpus out;
    const fs::path root = SKINVIEW_SOURCE_DIR;
    std::vector<fs::path> files = {root / "tests/app/data/compare/sdk_skinmesh4.vsh"};
    for (const char* dir : {"shaders/skin", "tests/vs11/data"})
      for (const auto& e : fs::directory_iterator(root / dir))
        if (e.path().extension() == ".vsh") files.push_back(e.path());
    std::sort(files.begin(), files.end());
    for (const fs::path& f : files) {
      std::ifstream in(f, std::ios::binary);
      std::ostringstream text;
      text << in.rdbuf();
      vs11::CompileResult r = compileText(text.str(), f.string());
      const std::string name = f.parent_path().filename().string() + "/" + f.filename().string();
      if (!r.ok()) {
        ++out.refused;
        std::printf("[peer] %s: not compiled by vs11, not checked\n", name.c_str());
        continue;
      }
      out.shaders.push_back({name, r.program, vs11::encodeBytecode(r.program)});
    }
    return out;
  }();
  return c;
}

// Owns the MOJOSHADER_parseData that parse and assemble return (never null).
struct Result {
  const MOJOSHADER_parseData* d;
  explicit Result(const MOJOSHADER_parseData* data) : d(data) {}
  Result(const Result&) = delete;
  Result& operator=(const Result&) = delete;
  ~Result() { MOJOSHADER_freeParseData(d); }
  std::string errors() const {  // "; "-separated, with MojoShader's positions
    std::string t;
    for (int i = 0; i < d->error_count; ++i)
      t += (i ? "; " : "") + std::string(d->errors[i].error ? d->errors[i].error : "(null)") + " @" +
           std::to_string(d->errors[i].error_position);
    return t;
  }
  bool errorContains(int i, const char* text) const {
    return i < d->error_count && d->errors[i].error && std::strstr(d->errors[i].error, text);
  }
};

const MOJOSHADER_parseData* parse(const char* profile, const std::vector<uint32_t>& tokens) {
  return MOJOSHADER_parse(profile, "main", reinterpret_cast<const unsigned char*>(tokens.data()),
                          static_cast<unsigned>(tokens.size() * 4), nullptr, 0, nullptr, 0, nullptr, nullptr,
                          nullptr);
}

const MOJOSHADER_parseData* assemble(const std::string& name, const std::string& text) {
  // The file name must not be null in this version (it strlen()s it).
  return MOJOSHADER_assemble(name.c_str(), text.data(), static_cast<unsigned>(text.size()), nullptr, 0, nullptr,
                             0, nullptr, 0, nullptr, nullptr, nullptr, nullptr, nullptr);
}

// A vs_1_x stream without its comment tokens (opcode 0xFFFE, DWORD length in
// bits 16-30): MojoShader's assembler adds one (its version banner) where
// the Microsoft layout we write has none, which is no difference in the
// program. Walked per instruction, as a def's floats may look like a comment
// token: parameter tokens have bit 31 set, instruction tokens (vs_1_x: no
// length field) have it clear, and a def carries its register and 4 floats.
std::vector<uint32_t> withoutComments(const uint32_t* t, std::size_t n) {
  std::vector<uint32_t> out;
  std::size_t i = 0;
  if (i < n) out.push_back(t[i++]);  // version
  while (i < n) {
    const uint32_t token = t[i];
    if ((token & 0xFFFFu) == vs11::kCommentOpcode && (token & 0x80000000u) == 0) {
      i += 1 + ((token >> 16) & 0x7FFFu);
      continue;
    }
    out.push_back(t[i++]);
    for (std::size_t fixed = (token & 0xFFFFu) == 81 ? 5 : 0;  // def: c register, four floats
         i < n && (fixed > 0 || (t[i] & 0x80000000u) != 0); fixed -= fixed > 0 ? 1 : 0)
      out.push_back(t[i++]);
  }
  return out;
}

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", v);
  return b;
}

// One line per dcl, def and instruction, every write mask spelled out (the
// text the same program prints whether or not its source wrote the mask).
std::vector<std::string> programLines(vs11::Program p) {
  for (vs11::Instruction& ins : p.instructions) ins.dst.explicitMask = true;
  std::vector<std::string> lines;
  std::istringstream text(vs11::programText(p));
  for (std::string line; std::getline(text, line);) lines.push_back(line);
  return lines;
}

// The program with every c[a0.x + n] read as c n (check b's workaround).
vs11::Program absolute(vs11::Program p, std::size_t& changed) {
  for (vs11::Instruction& ins : p.instructions)
    for (uint8_t i = 0; i < ins.sourceCount; ++i)
      if (ins.src[i].relative.present) {
        ins.src[i].relative.present = false;
        ++changed;
      }
  return p;
}

// A table entry that never matched is stale: the peer or our side changed.
template <typename Map, typename Seen>
void expectAllSeen(const Map& table, const Seen& seen) {
  for (const auto& [key, _] : table)
    EXPECT_TRUE(seen.count(key)) << "stale table entry: " << ::testing::PrintToString(key);
}

TEST(MojoShaderPeer, EnoughShaders) {
  std::printf("[peer] MojoShader %d (%s); %zu shaders checked, %zu not compiled by vs11\n", MOJOSHADER_version(),
              MOJOSHADER_changeset(), corpus().shaders.size(), corpus().refused);
  EXPECT_GE(corpus().shaders.size(), 8u);
}

// a) MojoShader's parser accepts our streams, and reads them as we do.
TEST(MojoShaderPeer, ParsesOurBytecode) {
  std::set<std::string> seen;
  std::set<Key> seenDiffs;
  for (const Shader& s : corpus().shaders) {
    const Result glsl{parse(MOJOSHADER_PROFILE_GLSL, s.tokens)};
    std::string line = glsl.d->error_count == 0 ? "glsl accepted" : "glsl REFUSED: " + glsl.errors();
    if (const auto known = kParseRefusals.find(s.name); known != kParseRefusals.end()) {
      seen.insert(s.name);
      bool all = glsl.d->error_count > 0;
      for (int i = 0; i < glsl.d->error_count; ++i) all = all && glsl.errorContains(i, known->second);
      EXPECT_TRUE(all) << s.name << ": expected only \"" << known->second << "\", got: " << glsl.errors();
      if (all) line = "glsl refused as known (" + std::string(known->second) + ")";
    } else {
      EXPECT_EQ(glsl.d->error_count, 0) << s.name << ": " << glsl.errors();
    }
    // The D3D profile's disassembly, back through vs11. A stream without dcl
    // is the DX8 dialect (bytecode.hpp) while MojoShader always writes
    // "vs_1_1", so that header becomes "vs.1.1"; its closing "end" is dropped.
    const Result d3d{parse(MOJOSHADER_PROFILE_D3D, s.tokens)};
    EXPECT_EQ(d3d.d->error_count, 0) << s.name << ": " << d3d.errors();
    std::string text(d3d.d->output ? d3d.d->output : "", static_cast<std::size_t>(d3d.d->output_len));
    if (const std::size_t end = text.rfind("\nend"); end != std::string::npos) text.resize(end + 1);
    if (s.program.dialect == vs11::Dialect::Dx8 && text.starts_with("vs_1_1")) text.replace(0, 6, "vs.1.1");
    const vs11::CompileResult back = compileText(text, s.name + " (MojoShader d3d)");
    line += d3d.d->error_count ? "; d3d REFUSED: " + d3d.errors() : "; d3d accepted";
    if (!back.ok()) {
      ADD_FAILURE() << s.name << ": vs11 refuses MojoShader's reading:\n" << back.formatted() << text;
      std::printf("[peer parse] %s: %s, its text REFUSED by vs11\n", s.name.c_str(), line.c_str());
      continue;
    }
    // Ours: the program as our own decoder reads our stream (what the tokens say).
    const vs11::DecodeResult decoded = vs11::decodeBytecode(s.tokens);
    ASSERT_TRUE(decoded.ok()) << s.name << ": " << decoded.compiled.formatted();
    const std::vector<std::string> ours = programLines(decoded.compiled.program), theirs = programLines(back.program);
    EXPECT_EQ(ours.size(), theirs.size()) << s.name << ": MojoShader's reading:\n" << text;
    std::size_t known = 0, unknown = 0;
    for (std::size_t i = 0; i < std::min(ours.size(), theirs.size()); ++i) {
      if (ours[i] == theirs[i]) continue;
      const auto diff = kReadDifferences.find({s.name, ours[i]});
      const bool listed = diff != kReadDifferences.end() && diff->second == theirs[i];
      (listed ? known : unknown)++;
      if (listed) seenDiffs.insert(diff->first);
      EXPECT_TRUE(listed) << s.name << " line " << i + 1 << ": ours \"" << ours[i] << "\", MojoShader read \""
                          << theirs[i] << "\"";
    }
    line += unknown ? ", read DIFFERENTLY" : ", read as ours (" + std::to_string(ours.size()) + " lines";
    if (!unknown) line += known ? ", " + std::to_string(known) + " known scalar-mask difference)" : ")";
    std::printf("[peer parse] %s: %s\n", s.name.c_str(), line.c_str());
  }
  expectAllSeen(kParseRefusals, seen);
  expectAllSeen(kReadDifferences, seenDiffs);
}

// b) MojoShader's assembler, given our canonical text, writes our tokens.
TEST(MojoShaderPeer, AssemblesOurTextToOurTokens) {
  std::set<std::string> seen;
  std::set<Key> seenDiffs;
  for (const Shader& s : corpus().shaders) {
    std::string line;
    vs11::Program program = s.program;
    std::vector<uint32_t> tokens = s.tokens;
    if (const auto known = kAssembleFailures.find(s.name); known != kAssembleFailures.end()) {
      seen.insert(s.name);
      const Result a{assemble(s.name, vs11::programText(s.program))};
      const bool matched = a.errorContains(0, known->second);
      EXPECT_TRUE(matched) << s.name << ": expected first \"" << known->second << "\", got: " << a.errors();
      std::size_t changed = 0;
      program = absolute(s.program, changed);
      tokens = vs11::encodeBytecode(program);
      EXPECT_GT(changed, 0u) << s.name << ": listed for relative addressing, but has none";
      line = (matched ? "failed as known (" + std::string(known->second) + ")" : "FAILED: " + a.errors()) +
             "; with " + std::to_string(changed) + " relative operands made absolute, ";
    }
    const std::string text = vs11::programText(program);
    const Result a{assemble(s.name, text)};
    if (a.d->error_count != 0 || a.d->output_len % 4 != 0) {
      ADD_FAILURE() << s.name << ": MojoShader's assembler failed: " << a.errors() << "\n" << text;
      std::printf("[peer asm] %s: %sFAILED: %s\n", s.name.c_str(), line.c_str(), a.errors().c_str());
      continue;
    }
    std::vector<uint32_t> words(static_cast<std::size_t>(a.d->output_len) / 4);
    std::memcpy(words.data(), a.d->output, words.size() * 4);
    const std::vector<uint32_t> theirs = withoutComments(words.data(), words.size());
    const std::vector<uint32_t> ours = withoutComments(tokens.data(), tokens.size());
    std::size_t known = 0, unknown = 0;
    for (std::size_t i = 0; i < std::max(ours.size(), theirs.size()); ++i) {
      const uint32_t o = i < ours.size() ? ours[i] : 0, t = i < theirs.size() ? theirs[i] : 0;
      if (i < ours.size() && i < theirs.size() && o == t) continue;
      const auto diff = kTokenDifferences.find({s.name, std::to_string(i)});
      const bool listed = diff != kTokenDifferences.end() && diff->second == std::pair{o, t};
      (listed ? known : unknown)++;
      if (listed) seenDiffs.insert(diff->first);
      EXPECT_TRUE(listed) << s.name << ": DWORD " << i << " (comments stripped): ours "
                          << (i < ours.size() ? hex(o) : "(end)") << ", MojoShader "
                          << (i < theirs.size() ? hex(t) : "(end)") << "\n" << text;
    }
    line += unknown ? std::to_string(unknown) + " DWORDs DIFFER" : "equal (" + std::to_string(ours.size()) + " DWORDs";
    if (!unknown) line += known ? ", " + std::to_string(known) + " known scalar-mask difference)" : ")";
    std::printf("[peer asm] %s: %s\n", s.name.c_str(), line.c_str());
  }
  expectAllSeen(kAssembleFailures, seen);
  expectAllSeen(kTokenDifferences, seenDiffs);
}

}  // namespace
