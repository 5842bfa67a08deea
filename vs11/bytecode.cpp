#include "vs11/bytecode.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#include <optional>

#include "vs11/disassembler.hpp"
#include "vs11/validator.hpp"

namespace vs11 {
namespace {

// D3DSHADER_PARAM_REGISTER_TYPE values vs_1_1 has.
constexpr uint32_t kTypeTemp = 0, kTypeInput = 1, kTypeConst = 2, kTypeAddr = 3, kTypeRastOut = 4, kTypeAttrOut = 5,
                   kTypeTexCrdOut = 6;
constexpr uint32_t kOpDcl = 31, kOpDef = 81;
constexpr uint32_t kParamBit = 0x80000000u;
constexpr uint32_t kRelativeBit = 1u << 13;
constexpr uint32_t kNegate = 1u << 24;

const char* typeName(uint32_t type) {
  static constexpr const char* kNames[] = {"temp",      "input",     "const",    "addr/texture", "rastout",
                                           "attrout",   "texcrdout", "constint", "colorout",     "depthout",
                                           "sampler",   "const2",    "const3",   "const4",       "constbool",
                                           "loop",      "tempfloat16", "misctype", "label",      "predicate"};
  return type < std::size(kNames) ? kNames[type] : "unknown";
}

uint32_t registerType(uint32_t token) { return ((token >> 28) & 0x7u) | ((token >> 8) & 0x18u); }
uint32_t registerTypeBits(uint32_t type) { return ((type & 0x7u) << 28) | ((type & 0x18u) << 8); }

struct OpcodeNumber {
  Opcode op;
  uint32_t number;
};
constexpr OpcodeNumber kOpcodes[] = {
    {Opcode::Nop, 0},   {Opcode::Mov, 1},   {Opcode::Add, 2},   {Opcode::Sub, 3},   {Opcode::Mad, 4},
    {Opcode::Mul, 5},   {Opcode::Rcp, 6},   {Opcode::Rsq, 7},   {Opcode::Dp3, 8},   {Opcode::Dp4, 9},
    {Opcode::Min, 10},  {Opcode::Max, 11},  {Opcode::Slt, 12},  {Opcode::Sge, 13},  {Opcode::Exp, 14},
    {Opcode::Log, 15},  {Opcode::Lit, 16},  {Opcode::Dst, 17},  {Opcode::Frc, 19},  {Opcode::M4x4, 20},
    {Opcode::M4x3, 21}, {Opcode::M3x4, 22}, {Opcode::M3x3, 23}, {Opcode::M3x2, 24}, {Opcode::Expp, 78},
    {Opcode::Logp, 79},
};

std::optional<Opcode> opcodeOf(uint32_t number) {
  for (const OpcodeNumber& o : kOpcodes) {
    if (o.number == number) return o.op;
  }
  return std::nullopt;
}

// The register files of the D3D register types, for sources and destinations.
std::optional<RegisterFile> fileOf(uint32_t type, uint32_t number, bool destination) {
  switch (type) {
    case kTypeTemp: return RegisterFile::Temp;
    case kTypeInput: return destination ? std::nullopt : std::optional(RegisterFile::Input);
    case kTypeConst: return RegisterFile::Const;  // as a destination only for def (checked by the caller)
    case kTypeAddr: return RegisterFile::Address;
    case kTypeRastOut:
      if (!destination) return std::nullopt;
      if (number == 0) return RegisterFile::OutPos;
      if (number == 1) return RegisterFile::OutFog;
      if (number == 2) return RegisterFile::OutPointSize;
      return std::nullopt;
    case kTypeAttrOut: return destination ? std::optional(RegisterFile::OutColor) : std::nullopt;
    case kTypeTexCrdOut: return destination ? std::optional(RegisterFile::OutTexcoord) : std::nullopt;
    default: return std::nullopt;
  }
}

uint32_t typeOf(RegisterFile f) {
  switch (f) {
    case RegisterFile::Temp: return kTypeTemp;
    case RegisterFile::Input: return kTypeInput;
    case RegisterFile::Const: return kTypeConst;
    case RegisterFile::Address: return kTypeAddr;
    case RegisterFile::OutPos:
    case RegisterFile::OutFog:
    case RegisterFile::OutPointSize: return kTypeRastOut;
    case RegisterFile::OutColor: return kTypeAttrOut;
    case RegisterFile::OutTexcoord: return kTypeTexCrdOut;
  }
  return kTypeTemp;
}

uint32_t numberOf(RegisterFile f, int32_t index) {
  if (f == RegisterFile::OutPos) return 0;
  if (f == RegisterFile::OutFog) return 1;
  if (f == RegisterFile::OutPointSize) return 2;
  return static_cast<uint32_t>(index) & 0x7FFu;
}

class Decoder {
 public:
  Decoder(std::span<const uint32_t> tokens, const DecodeOptions& options) : t_(tokens), o_(options) {}

  DecodeResult run() {
    decode();
    DecodeResult r = std::move(result_);
    if (!error_.empty()) {
      Diagnostic d;
      d.file = o_.fileName;
      d.message = error_;
      r.compiled.diagnostics.push_back(std::move(d));
      return r;
    }
    validate(r);
    return r;
  }

 private:
  // The first structural error ends decoding: without instruction lengths a
  // vs_1_x stream cannot be resynchronised.
  bool fail(size_t at, const std::string& message) {
    if (error_.empty()) error_ = where(at) + ": " + message;
    return false;
  }

  // "at DWORD 12 (byte 48)", or "at DWORD 12 (line 3, column 17)" for a C array.
  std::string where(size_t at) const {
    std::string w = "at DWORD " + std::to_string(at);
    if (at < o_.wordPositions.size()) {
      return w + " (line " + std::to_string(o_.wordPositions[at].first) + ", column " +
             std::to_string(o_.wordPositions[at].second) + ")";
    }
    if (!o_.wordPositions.empty()) return w + " (past the array's last value)";
    return w + " (byte " + std::to_string(at * 4) + ")";
  }

  bool need(size_t at, size_t count, const char* what) {
    if (at + count <= t_.size()) return true;
    return fail(at, std::string("the stream ends inside ") + what + " (" + std::to_string(count) + " DWORDs needed, " +
                        std::to_string(t_.size() - std::min(at, t_.size())) + " left)");
  }

  SourceLocation nextLine(size_t offset) {
    lineOffsets_.push_back(static_cast<uint32_t>(offset));
    return SourceLocation{0, static_cast<uint32_t>(lineOffsets_.size()), 1};
  }

  void decode() {
    if (t_.empty()) {
      fail(0, "the file is empty: a vs_1_1 bytecode stream starts with its version token 0xfffe0101");
      return;
    }
    if (t_.size() > kMaxBytecodeDwords) {
      fail(0, std::to_string(t_.size()) + " DWORDs is over the limit of " + std::to_string(kMaxBytecodeDwords));
      return;
    }
    const uint32_t version = t_[0];
    result_.version = version;
    if (version != kVersionVs10 && version != kVersionVs11) {
      const uint32_t swapped = byteSwapped(version);
      if (swapped == kVersionVs10 || swapped == kVersionVs11) {
        fail(0, "version token " + dwordHex(version) + " is byte-swapped (big-endian): bytecode is little-endian DWORDs");
      } else if ((version & 0xFFFF0000u) == 0xFFFE0000u) {
        fail(0, "version token " + dwordHex(version) + " is vs_" + std::to_string((version >> 8) & 0xFF) + "_" +
                    std::to_string(version & 0xFF) + ": only vs_1_0 and vs_1_1 (0xfffe0100, 0xfffe0101) are read");
      } else if ((version & 0xFFFF0000u) == 0xFFFF0000u) {
        fail(0, "version token " + dwordHex(version) + " is a pixel shader: only vertex shaders vs_1_0 and vs_1_1 are read");
      } else {
        fail(0, "version token " + dwordHex(version) + " is not a vertex shader version (0xfffe0100 or 0xfffe0101)");
      }
      return;
    }
    Program& p = result_.compiled.program;
    p.dialect = Dialect::Dx8;
    p.constantCount = o_.constantCount;
    bool sawInstruction = false;
    size_t at = 1;
    while (true) {
      if (at >= t_.size()) {
        fail(at, "the stream ends without its end token 0x0000ffff");
        return;
      }
      const uint32_t token = t_[at];
      if (token == kEndToken) {
        if (at + 1 != t_.size()) fail(at + 1, std::to_string(t_.size() - at - 1) + " DWORDs follow the end token");
        return;
      }
      if (token & kParamBit) {
        fail(at, "a parameter token (" + dwordHex(token) + ") where an instruction token must be");
        return;
      }
      const uint32_t opcode = token & 0xFFFFu;
      if (opcode == kCommentOpcode) {
        if (!comment(at)) return;
        continue;
      }
      if (opcode == kOpDcl) {
        if (sawInstruction) {
          fail(at, "dcl after the first instruction: declarations come first");
          return;
        }
        if (!dcl(at)) return;
        continue;
      }
      if (opcode == kOpDef) {
        if (!def(at)) return;
        continue;
      }
      if (!instruction(at)) return;
      sawInstruction = true;
    }
  }

  bool comment(size_t& at) {
    const uint32_t token = t_[at];
    if (token & 0x80000000u) return fail(at, "comment token " + dwordHex(token) + " has bit 31 set");
    const uint32_t length = (token >> 16) & 0x7FFFu;
    if (at + 1 + length > t_.size()) {
      return fail(at, "a comment of " + std::to_string(length) + " DWORDs runs past the end of the stream (" +
                          std::to_string(t_.size() - at - 1) + " DWORDs left)");
    }
    const std::span<const uint32_t> body = t_.subspan(at + 1, length);
    if (!body.empty() && body[0] == kFourCcCtab) constantTable(body.subspan(1));
    if (!body.empty() && body[0] == kFourCcAnnotations) annotations(body.subspan(1));
    at += 1 + length;
    return true;
  }

  // D3DXSHADER_CONSTANTTABLE: Size, Creator, Version, Constants, ConstantInfo,
  // Flags, Target; each D3DXSHADER_CONSTANTINFO: Name, RegisterSet (16 bits),
  // RegisterIndex (16), RegisterCount (16), Reserved (16), TypeInfo,
  // DefaultValue. Offsets count bytes from the table's start. Names only: a
  // malformed table is skipped, never required.
  void constantTable(std::span<const uint32_t> table) {
    std::vector<uint8_t> bytes(table.size() * 4);
    if (!bytes.empty()) std::memcpy(bytes.data(), table.data(), bytes.size());
    auto u32 = [&](size_t off, uint32_t& out) {
      if (off + 4 > bytes.size()) return false;
      std::memcpy(&out, bytes.data() + off, 4);
      return true;
    };
    uint32_t count = 0, info = 0;
    if (!u32(12, count) || !u32(16, info) || count > 4096) return;
    for (uint32_t i = 0; i < count; ++i) {
      const size_t entry = size_t{info} + size_t{i} * 20;
      uint32_t nameOffset = 0, setAndIndex = 0, countAndReserved = 0;
      if (!u32(entry, nameOffset) || !u32(entry + 4, setAndIndex) || !u32(entry + 8, countAndReserved)) return;
      if (nameOffset >= bytes.size()) continue;
      const auto* begin = reinterpret_cast<const char*>(bytes.data() + nameOffset);
      const size_t length = strnlen(begin, bytes.size() - nameOffset);
      if ((setAndIndex & 0xFFFFu) != 2u) continue;  // D3DXRS_FLOAT4 registers only
      result_.constantNames.push_back({std::string(begin, length), setAndIndex >> 16, countAndReserved & 0xFFFFu});
    }
  }

  void annotations(std::span<const uint32_t> body) {
    std::string text(body.size() * 4, '\0');
    if (!text.empty()) std::memcpy(text.data(), body.data(), text.size());
    text.resize(strnlen(text.c_str(), text.size()));
    size_t start = 0;
    while (start < text.size()) {
      size_t end = text.find('\n', start);
      if (end == std::string::npos) end = text.size();
      if (end > start) result_.annotations += "; @" + text.substr(start, end - start) + "\n";
      start = end + 1;
    }
  }

  bool dcl(size_t& at) {
    if (!need(at, 3, "a dcl instruction")) return false;
    if (t_[at] != kOpDcl) return fail(at, "dcl token " + dwordHex(t_[at]) + " has reserved bits set");
    if (o_.dx8Only) return fail(at, "a dcl token in a DX8 stream (one given with a D3DVSD declaration)");
    const uint32_t usage = t_[at + 1];
    if (!(usage & kParamBit) || (usage & 0x7FF0FFE0u) != 0) {
      return fail(at + 1, "dcl usage token " + dwordHex(usage) + " has reserved bits set (or bit 31 clear)");
    }
    if ((usage & 0x1Fu) > static_cast<uint32_t>(InputUsage::Sample)) {
      return fail(at + 1, "dcl usage " + std::to_string(usage & 0x1Fu) + " is not a D3DDECLUSAGE (0..13)");
    }
    const uint32_t reg = t_[at + 2];
    if (!(reg & kParamBit) || registerType(reg) != kTypeInput || (reg & 0x0000E000u) != 0 || (reg & 0x0FF00000u) != 0) {
      return fail(at + 2, "dcl register token " + dwordHex(reg) + " is not an input register v0..v15");
    }
    Program& p = result_.compiled.program;
    p.dialect = Dialect::Dx9;
    Declaration d;
    d.usage = static_cast<InputUsage>(usage & 0x1Fu);
    d.usageIndex = (usage >> 16) & 0xFu;
    d.reg = static_cast<int32_t>(reg & 0x7FFu);
    d.location = nextLine(at);
    lines_.push_back("dcl_" + std::string(usageName(d.usage)) + std::to_string(d.usageIndex) + " v" + std::to_string(d.reg));
    p.declarations.push_back(d);
    at += 3;
    return true;
  }

  bool def(size_t& at) {
    if (!need(at, 6, "a def instruction")) return false;
    if (t_[at] != kOpDef) return fail(at, "def token " + dwordHex(t_[at]) + " has reserved bits set");
    const uint32_t reg = t_[at + 1];
    if (!(reg & kParamBit) || registerType(reg) != kTypeConst || (reg & 0x0FF0E000u) != 0 ||
        ((reg >> 16) & 0xFu) != 0xFu) {
      return fail(at + 1, "def register token " + dwordHex(reg) + " is not a constant register with mask .xyzw");
    }
    DefConstant d;
    d.reg = static_cast<int32_t>(reg & 0x7FFu);
    for (int i = 0; i < 4; ++i) d.value[static_cast<size_t>(i)] = std::bit_cast<float>(t_[at + 2 + static_cast<size_t>(i)]);
    d.location = nextLine(at);
    lines_.push_back("def c" + std::to_string(d.reg));
    result_.compiled.program.defs.push_back(d);
    at += 6;
    return true;
  }

  bool instruction(size_t& at) {
    const uint32_t token = t_[at];
    const std::optional<Opcode> op = opcodeOf(token & 0xFFFFu);
    if (!op) return fail(at, "unknown opcode " + std::to_string(token & 0xFFFFu) + " (token " + dwordHex(token) + ") for vs_1_1");
    const OpcodeInfo& info = opcodeInfo(*op);
    const uint32_t operands = (info.hasDest ? 1u : 0u) + info.sourceCount;
    const uint32_t length = (token >> 24) & 0xFu;
    if ((token & 0x00FF0000u) != 0 || (token & 0x70000000u) != 0 || (length != 0 && length != operands)) {
      return fail(at, std::string(info.name) + " token " + dwordHex(token) + " has reserved bits set");
    }
    if (!need(at, 1 + operands, (std::string("'") + std::string(info.name) + "'").c_str())) return false;
    Instruction ins;
    ins.opcode = *op;
    ins.sourceCount = info.sourceCount;
    ins.location = nextLine(at);
    size_t k = at + 1;
    if (info.hasDest) {
      if (!dest(k, *op, ins)) return false;
      ++k;
    }
    for (uint8_t s = 0; s < info.sourceCount; ++s, ++k) {
      if (!source(k, ins.location, ins.src[s])) return false;
    }
    result_.instructionOffsets.push_back(static_cast<uint32_t>(at));
    Program& p = result_.compiled.program;
    p.slotCount += info.slots;
    lines_.push_back(instructionText(ins));
    p.instructions.push_back(ins);
    at = k;
    return true;
  }

  bool dest(size_t at, Opcode op, Instruction& ins) {
    const uint32_t token = t_[at];
    if (!(token & kParamBit)) return fail(at, "an instruction token (" + dwordHex(token) + ") where a destination parameter must be");
    if (token & kRelativeBit) return fail(at, "relative addressing on a destination (" + dwordHex(token) + ") needs vs_3_0");
    if ((token & 0x0000C000u) != 0 || (token & 0x0FF00000u) != 0) {
      return fail(at, "destination token " + dwordHex(token) + " has reserved bits set (result modifiers and shifts are not vs_1_1)");
    }
    const uint32_t type = registerType(token), number = token & 0x7FFu;
    const std::optional<RegisterFile> file = fileOf(type, number, true);
    if (!file || *file == RegisterFile::Const) {
      return fail(at, "register type " + std::to_string(type) + " (" + typeName(type) + ") number " + std::to_string(number) +
                          " cannot be written by a vs_1_1 instruction");
    }
    DestOperand& d = ins.dst;
    d.file = *file;
    d.index = (*file == RegisterFile::OutPos || *file == RegisterFile::OutFog || *file == RegisterFile::OutPointSize)
                  ? 0
                  : static_cast<int32_t>(number);
    d.mask = static_cast<uint8_t>((token >> 16) & 0xFu);
    if (d.mask == 0) return fail(at, "destination token " + dwordHex(token) + " writes no component (mask 0)");
    d.explicitMask = d.mask != defaultMask(op) || opcodeInfo(op).maskRule == MaskRule::FrcYorXy;
    d.location = ins.location;
    d.maskLocation = ins.location;
    return true;
  }

  bool source(size_t at, SourceLocation where, SourceOperand& s) {
    const uint32_t token = t_[at];
    if (!(token & kParamBit)) return fail(at, "an instruction token (" + dwordHex(token) + ") where a source parameter must be");
    if ((token & 0x0000C000u) != 0) return fail(at, "source token " + dwordHex(token) + " has reserved bits set");
    const uint32_t modifier = (token >> 24) & 0xFu;
    if (modifier > 1) return fail(at, "source modifier " + std::to_string(modifier) + " (token " + dwordHex(token) + ") is not vs_1_1: only negation is");
    const uint32_t type = registerType(token), number = token & 0x7FFu;
    const std::optional<RegisterFile> file = fileOf(type, number, false);
    if (!file) {
      return fail(at, "register type " + std::to_string(type) + " (" + typeName(type) + ") cannot be read in vs_1_1");
    }
    s.file = *file;
    s.index = static_cast<int32_t>(number);
    for (unsigned c = 0; c < 4; ++c) s.swizzle[c] = static_cast<uint8_t>((token >> (16 + 2 * c)) & 3u);
    s.negate = modifier == 1;
    s.location = where;
    if (token & kRelativeBit) {
      s.relative.present = true;
      s.relative.component = 0;  // a0.x, implied before vs_2_0
      s.relative.location = where;
    }
    return true;
  }

  // Points every location at the listing and runs the validator; its
  // diagnostics name the DWORD offset and the instruction.
  void validate(DecodeResult& r) {
    SourceManager sources;
    std::string listing;
    for (const std::string& l : lines_) listing += l + "\n";
    const uint32_t file = sources.addFile(o_.fileName, listing);
    Program& p = r.compiled.program;
    for (Instruction& ins : p.instructions) {
      ins.location.file = ins.dst.location.file = ins.dst.maskLocation.file = file;
      for (SourceOperand& s : ins.src) s.location.file = s.relative.location.file = file;
    }
    for (Declaration& d : p.declarations) d.location.file = file;
    for (DefConstant& d : p.defs) d.location.file = file;
    DiagnosticEngine diags(sources, o_.errorLimit);
    if (o_.constantCount == 0 || o_.constantCount > kMaxConstants) {
      diags.error({}, "constant count " + std::to_string(o_.constantCount) + " is outside 1..256; using 96");
      p.constantCount = kDefaultConstants;
    }
    validateProgram(p, diags);
    diags.sortByPosition();
    for (Diagnostic& d : diags.take()) {
      if (d.line > 0 && d.line <= lineOffsets_.size()) {
        const uint32_t offset = lineOffsets_[d.line - 1];
        d.message = where(offset) + ", '" + lines_[d.line - 1] + "': " + d.message;
        d.line = 0;
        d.column = 0;
        d.sourceLine.clear();
      }
      d.file = o_.fileName;
      r.compiled.diagnostics.push_back(std::move(d));
    }
  }

  std::span<const uint32_t> t_;
  const DecodeOptions& o_;
  DecodeResult result_;
  std::string error_;
  std::vector<uint32_t> lineOffsets_;  // DWORD offset of each listing line
  std::vector<std::string> lines_;
};

}  // namespace

std::string dwordHex(uint32_t v) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string s = "0x";
  for (int shift = 28; shift >= 0; shift -= 4) s += kDigits[(v >> shift) & 0xF];
  return s;
}

uint32_t d3dOpcode(Opcode op) {
  for (const OpcodeNumber& o : kOpcodes) {
    if (o.op == op) return o.number;
  }
  return 0;
}

DecodeResult decodeBytecode(std::span<const uint32_t> tokens, const DecodeOptions& options) {
  return Decoder(tokens, options).run();
}

std::vector<uint32_t> encodeBytecode(const Program& p, const EncodeOptions& options) {
  std::vector<uint32_t> t;
  t.push_back(kVersionVs11);
  if (!options.annotations.empty()) {
    std::string text;
    for (const std::string& a : options.annotations) text += a + "\n";
    std::vector<uint32_t> body((text.size() + 4) / 4, 0);  // NUL-terminated, padded
    std::memcpy(body.data(), text.data(), text.size());
    t.push_back(kCommentOpcode | static_cast<uint32_t>((body.size() + 1) << 16));
    t.push_back(kFourCcAnnotations);
    t.insert(t.end(), body.begin(), body.end());
  }
  if (p.dialect == Dialect::Dx9) {
    for (const Declaration& d : p.declarations) {
      t.push_back(kOpDcl);
      t.push_back(kParamBit | static_cast<uint32_t>(d.usage) | ((d.usageIndex & 0xFu) << 16));
      t.push_back(kParamBit | registerTypeBits(kTypeInput) | (0xFu << 16) | (static_cast<uint32_t>(d.reg) & 0x7FFu));
    }
  }
  for (const DefConstant& d : p.defs) {
    t.push_back(kOpDef);
    t.push_back(kParamBit | registerTypeBits(kTypeConst) | (0xFu << 16) | (static_cast<uint32_t>(d.reg) & 0x7FFu));
    for (float v : d.value) t.push_back(std::bit_cast<uint32_t>(v));
  }
  for (const Instruction& ins : p.instructions) {
    const OpcodeInfo& info = opcodeInfo(ins.opcode);
    t.push_back(d3dOpcode(ins.opcode));
    if (info.hasDest) {
      const DestOperand& d = ins.dst;
      // The scalar oFog and oPts are written with a full mask whatever the
      // text said (DX8 `oFog.x`), as Microsoft's tools and MojoShader write
      // them: only x is used. Not for the matrix macros, whose mask is fixed
      // (`m4x3 oPts` keeps .xyz, which is what it reads back as).
      const bool scalar = d.file == RegisterFile::OutFog || d.file == RegisterFile::OutPointSize;
      const bool anyMask = opcodeInfo(ins.opcode).maskRule == MaskRule::Any;
      const uint32_t m = scalar && anyMask ? 0xFu : d.mask & 0xFu;
      t.push_back(kParamBit | registerTypeBits(typeOf(d.file)) | (m << 16) | numberOf(d.file, d.index));
    }
    for (uint8_t i = 0; i < ins.sourceCount; ++i) {
      const SourceOperand& s = ins.src[i];
      uint32_t swizzle = 0;
      for (unsigned c = 0; c < 4; ++c) swizzle |= (s.swizzle[c] & 3u) << (2 * c);
      t.push_back(kParamBit | registerTypeBits(typeOf(s.file)) | (s.relative.present ? kRelativeBit : 0u) |
                  (swizzle << 16) | (s.negate ? kNegate : 0u) | numberOf(s.file, s.index));
    }
  }
  t.push_back(kEndToken);
  return t;
}

std::vector<std::string> annotationLines(std::string_view text) {
  std::vector<std::string> lines;
  size_t start = 0;
  while (start <= text.size()) {
    size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    const size_t first = line.find_first_not_of(" \t");
    if (first != std::string_view::npos) {
      line.remove_prefix(first);
      size_t marker = 0;
      if (line.substr(0, 1) == ";") marker = 1;
      if (line.substr(0, 2) == "//") marker = 2;
      if (marker != 0) {
        std::string_view rest = line.substr(marker);
        const size_t at = rest.find_first_not_of(" \t");
        if (at != std::string_view::npos && rest[at] == '@') {
          std::string_view a = rest.substr(at + 1);
          while (!a.empty() && (a.back() == '\r' || a.back() == ' ' || a.back() == '\t')) a.remove_suffix(1);
          if (!a.empty()) lines.emplace_back(a);
        }
      }
    }
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

}  // namespace vs11
