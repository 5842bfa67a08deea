// Peer check of vs11's bytecode against MojoShader (Debian libmojoshader-dev,
// a test-time dependency of this executable only; never of vs11 or skinview).
//   a) MOJOSHADER_parse must accept the stream vs11::encodeBytecode writes for
//      each repository shader (no annotations: the plain Microsoft layout);
//   b) MOJOSHADER_assemble of vs11::programText must give the same tokens as
//      our encoder, comment tokens aside.
// A refusal of MojoShader's own (a peer limitation, not our error) is listed
// in a table below with the exact message expected, so a change on either
// side fails the test instead of being skipped. Each shader prints one line.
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

// Known MojoShader limitations: file name -> the text every error it reports
// must contain, and why that is MojoShader's limitation rather than our bug.
struct KnownRefusal {
  const char* message;
  const char* reason;
};
const std::map<std::string, KnownRefusal> kParseRefusals = {};
const std::map<std::string, KnownRefusal> kAssembleRefusals = {};

struct Shader {
  std::string name;  // file name, the key of the tables
  vs11::Program program;
  std::vector<uint32_t> tokens;  // ours
};

std::string readFile(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The shaders under test, sorted by path; files vs11::compile refuses (not
// vs_1_1 programs on their own, e.g. fragments) are counted, not checked.
std::vector<Shader> loadShaders(std::size_t& refused) {
  const fs::path root = SKINVIEW_SOURCE_DIR;
  std::vector<fs::path> files = {root / "tests/app/data/compare/sdk_skinmesh4.vsh"};
  for (const char* dir : {"shaders/skin", "tests/vs11/data"}) {
    for (const auto& e : fs::directory_iterator(root / dir))
      if (e.path().extension() == ".vsh") files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  std::vector<Shader> out;
  refused = 0;
  for (const fs::path& f : files) {
    vs11::CompileOptions options;
    options.fileName = f.string();  // #include "..." resolves beside the file
    vs11::CompileResult r = vs11::compile(readFile(f), options);
    if (!r.ok()) {
      ++refused;
      std::printf("[peer] %s: not compiled by vs11, not checked\n", f.filename().c_str());
      continue;
    }
    out.push_back({f.parent_path().filename().string() + "/" + f.filename().string(), r.program,
                   vs11::encodeBytecode(r.program)});
  }
  return out;
}

const std::vector<Shader>& shaders() {
  static std::size_t refused = 0;
  static const std::vector<Shader> all = loadShaders(refused);
  return all;
}

// Owns a MOJOSHADER_parseData (parse and assemble both return one, never null).
struct ParseData {
  const MOJOSHADER_parseData* d;
  ~ParseData() { MOJOSHADER_freeParseData(d); }
  // Every error message, "; "-separated; empty when there is none.
  std::string errors() const {
    std::string t;
    for (int i = 0; i < d->error_count; ++i) {
      if (!t.empty()) t += "; ";
      t += d->errors[i].error ? d->errors[i].error : "(null)";
      t += " @" + std::to_string(d->errors[i].error_position);
    }
    return t;
  }
  bool allErrorsContain(const char* text) const {
    if (d->error_count == 0) return false;
    for (int i = 0; i < d->error_count; ++i)
      if (!d->errors[i].error || !std::strstr(d->errors[i].error, text)) return false;
    return true;
  }
};

// A vs_1_x stream without its comment tokens (opcode 0xFFFE, DWORD length in
// bits 16-30): MojoShader's assembler may add one (e.g. a CTAB) where the
// Microsoft layout we write has none, which is no difference in the program.
// Walked per instruction, since a def's floats may look like a comment token:
// parameter tokens have bit 31 set, instruction tokens (vs_1_x: no length
// field) have it clear, and def carries its register and four raw floats.
std::vector<uint32_t> withoutComments(const std::vector<uint32_t>& t) {
  std::vector<uint32_t> out;
  std::size_t i = 0;
  if (i < t.size()) out.push_back(t[i++]);  // version
  while (i < t.size()) {
    const uint32_t token = t[i];
    if ((token & 0xFFFFu) == vs11::kCommentOpcode && (token & 0x80000000u) == 0) {
      i += 1 + ((token >> 16) & 0x7FFFu);
      continue;
    }
    out.push_back(t[i++]);
    if ((token & 0xFFFFu) == 81) {  // def: c register, four floats
      for (int k = 0; k < 5 && i < t.size(); ++k) out.push_back(t[i++]);
      continue;
    }
    while (i < t.size() && (t[i] & 0x80000000u) != 0) out.push_back(t[i++]);
  }
  return out;
}

std::string hex(uint32_t v) {
  char b[16];
  std::snprintf(b, sizeof b, "0x%08x", v);
  return b;
}

TEST(MojoShaderPeer, EnoughShaders) { EXPECT_GE(shaders().size(), 8u); }

// a) MojoShader's bytecode parser (with its GLSL profile, which translates
// every instruction and so checks every token) accepts our streams.
TEST(MojoShaderPeer, ParsesOurBytecode) {
  std::set<std::string> seen;
  for (const Shader& s : shaders()) {
    const ParseData p{MOJOSHADER_parse(MOJOSHADER_PROFILE_GLSL, "main",
                                       reinterpret_cast<const unsigned char*>(s.tokens.data()),
                                       static_cast<unsigned>(s.tokens.size() * 4), nullptr, 0, nullptr, 0,
                                       nullptr, nullptr, nullptr)};
    const auto known = kParseRefusals.find(s.name);
    if (known == kParseRefusals.end()) {
      EXPECT_EQ(p.d->error_count, 0) << s.name << ": " << p.errors();
      std::printf("[peer parse] %s: %s\n", s.name.c_str(),
                  p.d->error_count == 0 ? "accepted" : ("REFUSED: " + p.errors()).c_str());
    } else {
      seen.insert(s.name);
      EXPECT_TRUE(p.allErrorsContain(known->second.message))
          << s.name << ": expected the known refusal \"" << known->second.message << "\", got: \""
          << p.errors() << "\"";
      std::printf("[peer parse] %s: refused (known: %s): %s\n", s.name.c_str(), known->second.reason,
                  p.errors().c_str());
    }
  }
  for (const auto& [name, _] : kParseRefusals) EXPECT_TRUE(seen.count(name)) << "stale entry " << name;
}

// b) MojoShader's assembler, given our canonical text, writes our tokens.
TEST(MojoShaderPeer, AssemblesOurTextToOurTokens) {
  std::set<std::string> seen;
  for (const Shader& s : shaders()) {
    const std::string text = vs11::programText(s.program);
    const ParseData a{MOJOSHADER_assemble(s.name.c_str(), text.data(), static_cast<unsigned>(text.size()),
                                          nullptr, 0, nullptr, 0, nullptr, 0, nullptr, nullptr, nullptr,
                                          nullptr, nullptr)};
    const auto known = kAssembleRefusals.find(s.name);
    if (known != kAssembleRefusals.end()) {
      seen.insert(s.name);
      EXPECT_TRUE(a.allErrorsContain(known->second.message))
          << s.name << ": expected the known assembler failure \"" << known->second.message << "\", got: \""
          << a.errors() << "\"";
      std::printf("[peer asm] %s: failed (known: %s): %s\n", s.name.c_str(), known->second.reason,
                  a.errors().c_str());
      continue;
    }
    if (a.d->error_count != 0 || a.d->output_len % 4 != 0) {
      ADD_FAILURE() << s.name << ": MojoShader's assembler failed: " << a.errors() << "\n" << text;
      std::printf("[peer asm] %s: FAILED: %s\n", s.name.c_str(), a.errors().c_str());
      continue;
    }
    std::vector<uint32_t> theirs(static_cast<std::size_t>(a.d->output_len) / 4);
    std::memcpy(theirs.data(), a.d->output, theirs.size() * 4);
    const std::vector<uint32_t> t = withoutComments(theirs);
    const std::vector<uint32_t> o = withoutComments(s.tokens);
    std::size_t diff = 0;
    while (diff < t.size() && diff < o.size() && t[diff] == o[diff]) ++diff;
    if (diff == t.size() && diff == o.size()) {
      std::printf("[peer asm] %s: equal (%zu DWORDs)\n", s.name.c_str(), o.size());
      continue;
    }
    const std::string ours = diff < o.size() ? hex(o[diff]) : "(end)";
    const std::string their = diff < t.size() ? hex(t[diff]) : "(end)";
    ADD_FAILURE() << s.name << ": first difference at DWORD " << diff << " (comments stripped): ours " << ours
                  << ", MojoShader " << their << "\n" << text;
    std::printf("[peer asm] %s: DIFFERS at DWORD %zu: ours %s, MojoShader %s\n", s.name.c_str(), diff,
                ours.c_str(), their.c_str());
  }
  for (const auto& [name, _] : kAssembleRefusals) EXPECT_TRUE(seen.count(name)) << "stale entry " << name;
}

}  // namespace
