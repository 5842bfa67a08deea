// vs11 bytecode: token streams written by hand from the bit layouts of the
// Direct3D documentation ("Instruction Token", "Source/Destination Parameter
// Token", "Comment Token", "Version Token"; docs/vs11.md), never from our own
// writer, decoded to the expected Program; the writer's stability over every
// shader we have; and every malformed stream refused with its DWORD offset.
#include <gtest/gtest.h>

#include <bit>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "tests/vs11/test_util.hpp"
#include "vs11/bytecode.hpp"
#include "vs11/disassembler.hpp"
#include "vs11/shader_input.hpp"
#include "vs11/vs_declaration.hpp"

namespace vs11 {
namespace {

// Bit layouts, spelled out as the documentation gives them.
constexpr uint32_t kParam = 1u << 31;
constexpr uint32_t type(uint32_t t) { return ((t & 7u) << 28) | ((t & 0x18u) << 8); }  // bits 28-30 and 11-12
constexpr uint32_t kTemp = type(0), kInput = type(1), kConst = type(2), kAddr = type(3), kRastOut = type(4),
                   kAttrOut = type(5), kTexCrdOut = type(6);
constexpr uint32_t mask(uint32_t m) { return m << 16; }                  // D3DSP_WRITEMASK_*: bits 16-19
constexpr uint32_t swz(uint32_t x, uint32_t y, uint32_t z, uint32_t w) {  // D3DVS_SWIZZLE: bits 16-23
  return (x | y << 2 | z << 4 | w << 6) << 16;
}
constexpr uint32_t kXyzw = swz(0, 1, 2, 3);
constexpr uint32_t kNeg = 1u << 24;       // D3DSPSM_NEG
constexpr uint32_t kRelative = 1u << 13;  // D3DVS_ADDRMODE_RELATIVE
constexpr uint32_t kVs11 = 0xFFFE0101, kEnd = 0x0000FFFF;

DecodeOptions named(const std::string& file) {
  DecodeOptions o;
  o.fileName = file;
  return o;
}

CompileOptions compileNamed(const std::string& file) {
  CompileOptions o;
  o.fileName = file;
  return o;
}

DecodeResult decode(std::vector<uint32_t> t, DecodeOptions o = {}) {
  o.fileName = "hand.vso";
  return decodeBytecode(t, o);
}

std::string messages(const DecodeResult& r) { return r.compiled.formatted(); }

TEST(BytecodeDecode, MovFromAnInputToThePosition) {
  const DecodeResult r = decode({kVs11, 0x00000001, kParam | kRastOut | mask(0xF) | 0, kParam | kInput | kXyzw | 0, kEnd});
  ASSERT_TRUE(r.ok()) << messages(r);
  const Program& p = r.compiled.program;
  EXPECT_EQ(p.dialect, Dialect::Dx8);  // no dcl
  ASSERT_EQ(p.instructions.size(), 1u);
  const Instruction& i = p.instructions[0];
  EXPECT_EQ(i.opcode, Opcode::Mov);
  EXPECT_EQ(i.dst.file, RegisterFile::OutPos);
  EXPECT_EQ(i.dst.mask, kMaskAll);
  EXPECT_EQ(i.src[0].file, RegisterFile::Input);
  EXPECT_EQ(i.src[0].index, 0);
  EXPECT_TRUE(i.src[0].identitySwizzle());
  EXPECT_EQ(r.instructionOffsets, std::vector<uint32_t>{1});
  EXPECT_EQ(programText(p), "vs.1.1\nmov oPos, v0\n");
}

TEST(BytecodeDecode, EveryOpcodeNumber) {
  // D3DSIO_* numbers of the vs_1_1 instructions and macros.
  const std::pair<uint32_t, const char*> table[] = {
      {0, "nop"},   {1, "mov"},   {2, "add"},   {3, "sub"},   {4, "mad"},   {5, "mul"},   {6, "rcp"},
      {7, "rsq"},   {8, "dp3"},   {9, "dp4"},   {10, "min"},  {11, "max"},  {12, "slt"},  {13, "sge"},
      {14, "exp"},  {15, "log"},  {16, "lit"},  {17, "dst"},  {19, "frc"},  {20, "m4x4"}, {21, "m4x3"},
      {22, "m3x4"}, {23, "m3x3"}, {24, "m3x2"}, {78, "expp"}, {79, "logp"}};
  for (const auto& [number, name] : table) {
    const Opcode op = *findOpcode(name);
    const OpcodeInfo& info = opcodeInfo(op);
    EXPECT_EQ(d3dOpcode(op), number) << name;
    std::vector<uint32_t> t = {kVs11, 0x00000001, kParam | kTemp | mask(0xF) | 0, kParam | kConst | kXyzw | 0};
    if (info.hasDest) {
      const uint32_t m = op == Opcode::Frc ? 0x3 : defaultMask(op);
      t.insert(t.end(), {number, kParam | kTemp | mask(m) | 1});
      for (int s = 0; s < info.sourceCount; ++s) t.push_back(kParam | kTemp | kXyzw | 0);
    } else {
      t.push_back(number);
    }
    t.push_back(kEnd);
    const DecodeResult r = decode(t);
    ASSERT_EQ(r.compiled.program.instructions.size(), 2u) << name << messages(r);
    EXPECT_EQ(r.compiled.program.instructions[1].opcode, op) << name;
  }
}

TEST(BytecodeDecode, RegisterTypesSwizzlesMasksAndNegation) {
  // mad oT3.xz, -c7.yzxw, r2.wwww, v5   (DX8: no dcl)
  // mov oD1, a0 is not legal; a0 as a destination: mov a0.x, r0.x
  // mov oFog, r0.x ; mov oPts, r0.y ; mov oD0, r0
  const std::vector<uint32_t> t = {kVs11,
                                   0x00000001, kParam | kTemp | mask(0xF) | 0, kParam | kConst | kXyzw | 0,  // mov r0, c0
                                   0x00000004, kParam | kTexCrdOut | mask(0x5) | 3,
                                   kParam | kConst | kNeg | swz(1, 2, 0, 3) | 7, kParam | kTemp | swz(3, 3, 3, 3) | 0,
                                   kParam | kInput | kXyzw | 5,
                                   0x00000001, kParam | kAddr | mask(0x1) | 0, kParam | kTemp | swz(0, 0, 0, 0) | 0,
                                   0x00000001, kParam | kRastOut | mask(0xF) | 1, kParam | kTemp | swz(0, 0, 0, 0) | 0,
                                   0x00000001, kParam | kRastOut | mask(0xF) | 2, kParam | kTemp | swz(1, 1, 1, 1) | 0,
                                   0x00000001, kParam | kAttrOut | mask(0xF) | 0, kParam | kTemp | kXyzw | 0,
                                   0x00000001, kParam | kRastOut | mask(0xF) | 0, kParam | kTemp | kXyzw | 0,
                                   kEnd};
  const DecodeResult r = decode(t);
  ASSERT_TRUE(r.ok()) << messages(r);
  EXPECT_EQ(programText(r.compiled.program),
            "vs.1.1\nmov r0, c0\nmad oT3.xz, -c7.yzxw, r0.w, v5\nmov a0.x, r0.x\nmov oFog, r0.x\nmov oPts, r0.y\n"
            "mov oD0, r0\nmov oPos, r0\n");
}

TEST(BytecodeDecode, RelativeAddressingWithA0Implied) {
  // mov a0.x, v2.x ; m4x3 r1, v0, c[a0.x + 9] (bit 13, no extra token) ; mov oPos, r1
  const std::vector<uint32_t> t = {kVs11,
                                   0x00000001, kParam | kAddr | mask(0x1) | 0, kParam | kInput | swz(0, 0, 0, 0) | 2,
                                   21,         kParam | kTemp | mask(0x7) | 1, kParam | kInput | kXyzw | 0,
                                   kParam | kConst | kRelative | kXyzw | 9,
                                   0x00000001, kParam | kRastOut | mask(0xF) | 0, kParam | kTemp | swz(0, 1, 2, 2) | 1,
                                   kEnd};
  const DecodeResult r = decode(t);
  ASSERT_TRUE(r.ok()) << messages(r);
  const SourceOperand& c = r.compiled.program.instructions[1].src[1];
  EXPECT_TRUE(c.relative.present);
  EXPECT_EQ(c.index, 9);
  EXPECT_EQ(instructionText(r.compiled.program.instructions[1]), "m4x3 r1, v0, c[a0.x + 9]");
  EXPECT_EQ(r.instructionOffsets, (std::vector<uint32_t>{1, 4, 8}));
}

TEST(BytecodeDecode, DclWithUsageAndIndexMakesTheDx9Dialect) {
  const std::pair<uint32_t, const char*> usages[] = {
      {0, "position"}, {1, "blendweight"}, {2, "blendindices"}, {3, "normal"}, {4, "psize"},
      {5, "texcoord"}, {6, "tangent"},     {7, "binormal"},     {10, "color"}, {11, "fog"}};
  for (const auto& [usage, name] : usages) {
    // dcl_<usage>1 v4 ; mov oPos, v4
    const std::vector<uint32_t> t = {kVs11,      31,     kParam | usage | (1u << 16), kParam | kInput | mask(0xF) | 4,
                                     0x00000001, kParam | kRastOut | mask(0xF), kParam | kInput | kXyzw | 4, kEnd};
    const DecodeResult r = decode(t);
    const Program& p = r.compiled.program;
    ASSERT_EQ(p.declarations.size(), 1u) << name << messages(r);
    EXPECT_EQ(p.dialect, Dialect::Dx9);
    EXPECT_EQ(std::string(usageName(p.declarations[0].usage)), name);
    EXPECT_EQ(p.declarations[0].usageIndex, 1u);
    EXPECT_EQ(p.declarations[0].reg, 4);
  }
}

TEST(BytecodeDecode, DefCommentsAndTheConstantTable) {
  // A CTAB naming c4..c7 "World", then def c10, 0.5, -2, 0, 1, then mov oPos, c10.
  std::vector<uint32_t> ctab = {kFourCcCtab,
                                28, 0, 0xFFFE0101, 1, 28, 0, 0,  // header: size, creator, version, count, info offset
                                48, (4u << 16) | 2u, 4, 0, 0,    // one constant info at byte 28: name at 48, FLOAT4 c4, 4 registers
                                0x6C726F57, 0x00000064};         // "World\0"
  std::vector<uint32_t> t = {kVs11, 0xFFFE | (static_cast<uint32_t>(ctab.size()) << 16)};
  t.insert(t.end(), ctab.begin(), ctab.end());
  t.insert(t.end(), {0x0000FFFE | (2u << 16), 0x12345678, 0x9ABCDEF0});  // an opaque comment
  t.insert(t.end(), {81, kParam | kConst | mask(0xF) | 10, std::bit_cast<uint32_t>(0.5f), std::bit_cast<uint32_t>(-2.0f),
                     0, std::bit_cast<uint32_t>(1.0f)});
  t.insert(t.end(), {0x00000001, kParam | kRastOut | mask(0xF), kParam | kConst | kXyzw | 10, kEnd});
  const DecodeResult r = decode(t);
  ASSERT_TRUE(r.ok()) << messages(r);
  ASSERT_EQ(r.compiled.program.defs.size(), 1u);
  EXPECT_EQ(r.compiled.program.defs[0].reg, 10);
  EXPECT_EQ(r.compiled.program.defs[0].value[1], -2.0f);
  ASSERT_EQ(r.constantNames.size(), 1u);
  EXPECT_EQ(r.constantNames[0].name, "World");
  EXPECT_EQ(r.constantNames[0].first, 4u);
  EXPECT_EQ(r.constantNames[0].count, 4u);
}

// --- The writer over every shader we have ---------------------------------

std::string readFile(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// The Program as bytecode can hold it: a full mask is written as the
// default either way (only frc keeps its explicit mask), and the scalar oFog
// and oPts always with the full mask.
Program normalised(Program p) {
  for (Instruction& i : p.instructions) {
    if ((i.dst.file == RegisterFile::OutFog || i.dst.file == RegisterFile::OutPointSize) &&
        opcodeInfo(i.opcode).maskRule == MaskRule::Any) {
      i.dst.mask = kMaskAll;
      i.dst.explicitMask = false;
    }
    if (i.dst.explicitMask && i.dst.mask == defaultMask(i.opcode) && i.opcode != Opcode::Frc) i.dst.explicitMask = false;
  }
  if (p.declarations.empty()) p.dialect = Dialect::Dx8;
  return p;
}

std::vector<std::filesystem::path> ourShaders() {
  std::vector<std::filesystem::path> files;
  const std::filesystem::path root(SKINVIEW_SOURCE_DIR);
  for (const char* dir : {"shaders/skin", "tests/vs11/data", "tests/app/data/compare", "tests/vsskin/data"}) {
    for (const auto& e : std::filesystem::directory_iterator(root / dir)) {
      if (e.path().extension() == ".vsh") files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(BytecodeRoundTrip, EveryShaderOfOursTextToBytecodeToTextToBytecode) {
  size_t checked = 0;
  for (const std::filesystem::path& file : ourShaders()) {
    CompileOptions options;
    options.fileName = file.string();
    options.includePaths = {file.parent_path().string()};
    const CompileResult text = compile(readFile(file), options);
    if (!text.ok()) continue;  // the include-only fragments and deliberately bad inputs
    ++checked;
    const std::vector<uint32_t> tokens = encodeBytecode(text.program);
    const DecodeResult decoded = decodeBytecode(tokens, named(file.string()));
    ASSERT_TRUE(decoded.ok()) << file << "\n" << decoded.compiled.formatted();
    // text -> bytecode -> Program equals the text's Program ...
    EXPECT_EQ(programText(decoded.compiled.program), programText(normalised(text.program))) << file;
    EXPECT_EQ(decoded.compiled.program.slotCount, text.program.slotCount) << file;
    // ... and bytecode -> text -> bytecode is identical.
    const CompileResult again = compile(programText(decoded.compiled.program), options);
    ASSERT_TRUE(again.ok()) << file << "\n" << again.formatted();
    EXPECT_EQ(encodeBytecode(again.program), tokens) << file;
    // With the annotations carried along, they come back out.
    EncodeOptions withAnnotations;
    withAnnotations.annotations = annotationLines(readFile(file));
    const DecodeResult annotated = decodeBytecode(encodeBytecode(text.program, withAnnotations), named(file.string()));
    ASSERT_TRUE(annotated.ok()) << file;
    EXPECT_EQ(annotationLines(annotated.annotations), withAnnotations.annotations) << file;
  }
  EXPECT_GE(checked, 10u);
}

// Found by the bytecode fuzzer: a matrix macro writing the scalar oPts keeps
// its fixed mask (.xyz for m4x3), where mov's gets the full one.
TEST(BytecodeRoundTrip, ScalarOutputsOfMatrixMacrosKeepTheirMask) {
  const CompileResult text = compile("vs.1.1\nmov a0.x, v1.x\nm4x3 oPts, v0, c[a0.x + 9]\nmov oFog.x, v0.x\nmov oPos, v0\n");
  ASSERT_TRUE(text.ok()) << text.formatted();
  const std::vector<uint32_t> tokens = encodeBytecode(text.program);
  const DecodeResult decoded = decodeBytecode(tokens);
  ASSERT_TRUE(decoded.ok()) << decoded.compiled.formatted();
  EXPECT_EQ(encodeBytecode(decoded.compiled.program), tokens);
  EXPECT_EQ(instructionText(decoded.compiled.program.instructions[1]), "m4x3 oPts, v0, c[a0.x + 9]");
  EXPECT_EQ(instructionText(decoded.compiled.program.instructions[2]), "mov oFog, v0.x");
}

// --- Malformed streams: each refused, naming the DWORD offset ---------------

struct BadStream {
  const char* name;
  std::vector<uint32_t> tokens;
  const char* message;
};

TEST(BytecodeErrors, EachMalformedStreamNamesItsOffset) {
  const uint32_t movPos = 0x00000001, dPos = kParam | kRastOut | mask(0xF), sV0 = kParam | kInput | kXyzw;
  const BadStream cases[] = {
      {"empty", {}, "at DWORD 0 (byte 0): the file is empty"},
      {"not a version", {0x12345678, kEnd}, "at DWORD 0 (byte 0): version token 0x12345678 is not a vertex shader version"},
      {"byte-swapped", {0x0101FEFF, kEnd}, "is byte-swapped (big-endian)"},
      {"vs_2_0", {0xFFFE0200, kEnd}, "version token 0xfffe0200 is vs_2_0: only vs_1_0 and vs_1_1"},
      {"pixel shader", {0xFFFF0101, kEnd}, "is a pixel shader"},
      {"no end token", {kVs11, movPos, dPos, sV0}, "at DWORD 4 (byte 16): the stream ends without its end token"},
      {"truncated instruction", {kVs11, movPos, dPos}, "at DWORD 1 (byte 4): the stream ends inside 'mov' (3 DWORDs needed, 2 left)"},
      {"comment past the end", {kVs11, 0xFFFE | (9u << 16), 1, 2}, "at DWORD 1 (byte 4): a comment of 9 DWORDs runs past the end"},
      {"unknown opcode", {kVs11, 0x00000042, kEnd}, "at DWORD 1 (byte 4): unknown opcode 66 (token 0x00000042) for vs_1_1"},
      {"vs_2_0 opcode", {kVs11, 0x00000020, dPos, sV0, sV0, kEnd}, "unknown opcode 32"},
      {"instruction reserved bits", {kVs11, 0x00010001, dPos, sV0, kEnd}, "at DWORD 1 (byte 4): mov token 0x00010001 has reserved bits set"},
      {"predicated", {kVs11, 0x10000001, dPos, sV0, kEnd}, "has reserved bits set"},
      {"wrong length", {kVs11, 0x03000001, dPos, sV0, kEnd}, "has reserved bits set"},
      {"parameter for instruction", {kVs11, sV0, kEnd}, "at DWORD 1 (byte 4): a parameter token (0x90e40000) where an instruction token must be"},
      {"instruction for parameter", {kVs11, movPos, 0x00000001, sV0, kEnd}, "at DWORD 2 (byte 8): an instruction token (0x00000001) where a destination parameter must be"},
      {"source is an instruction", {kVs11, movPos, dPos, 0x00000002, kEnd}, "at DWORD 3 (byte 12): an instruction token (0x00000002) where a source parameter must be"},
      {"destination reserved bits", {kVs11, movPos, dPos | (1u << 14), sV0, kEnd}, "at DWORD 2 (byte 8): destination token"},
      {"saturate", {kVs11, movPos, dPos | (1u << 20), sV0, kEnd}, "result modifiers and shifts are not vs_1_1"},
      {"relative destination", {kVs11, movPos, dPos | kRelative, sV0, kEnd}, "relative addressing on a destination"},
      {"source reserved bits", {kVs11, movPos, dPos, sV0 | (1u << 15), kEnd}, "at DWORD 3 (byte 12): source token 0x90e48000 has reserved bits set"},
      {"source modifier abs", {kVs11, movPos, dPos, sV0 | (11u << 24), kEnd}, "source modifier 11"},
      {"register type sampler", {kVs11, movPos, dPos, kParam | type(10) | kXyzw, kEnd}, "register type 10 (sampler) cannot be read in vs_1_1"},
      {"write to an input", {kVs11, movPos, kParam | kInput | mask(0xF), sV0, kEnd}, "register type 1 (input) number 0 cannot be written"},
      {"rastout 3", {kVs11, movPos, kParam | kRastOut | mask(0xF) | 3, sV0, kEnd}, "register type 4 (rastout) number 3 cannot be written"},
      {"empty mask", {kVs11, movPos, kParam | kRastOut, sV0, kEnd}, "writes no component (mask 0)"},
      {"dcl after an instruction", {kVs11, movPos, dPos, sV0, 31, kParam, kParam | kInput | mask(0xF), kEnd}, "at DWORD 4 (byte 16): dcl after the first instruction"},
      {"dcl usage 14", {kVs11, 31, kParam | 14u, kParam | kInput | mask(0xF), kEnd}, "dcl usage 14 is not a D3DDECLUSAGE"},
      {"dcl of a temp", {kVs11, 31, kParam, kParam | kTemp | mask(0xF), kEnd}, "at DWORD 3 (byte 12): dcl register token"},
      {"def of a temp", {kVs11, 81, kParam | kTemp | mask(0xF), 0, 0, 0, 0, kEnd}, "def register token"},
      {"def cut short", {kVs11, 81, kParam | kConst | mask(0xF), 0, 0}, "the stream ends inside a def instruction"},
      {"data after the end", {kVs11, movPos, dPos, sV0, kEnd, 0}, "at DWORD 5 (byte 20): 1 DWORDs follow the end token"},
      {"validator: r12", {kVs11, movPos, dPos, kParam | kTemp | kXyzw | 12, kEnd}, "at DWORD 1 (byte 4), 'mov oPos, r12': register r12 is out of range"},
  };
  for (const BadStream& c : cases) {
    const DecodeResult r = decode(c.tokens);
    EXPECT_FALSE(r.ok()) << c.name;
    EXPECT_NE(messages(r).find(c.message), std::string::npos) << c.name << ": " << messages(r);
    EXPECT_NE(messages(r).find("hand.vso: error: "), std::string::npos) << c.name << ": " << messages(r);
  }
  // A dcl in a DX8 stream (one driven by a D3DVSD declaration).
  DecodeOptions dx8;
  dx8.dx8Only = true;
  const DecodeResult r = decode({kVs11, 31, kParam, kParam | kInput | mask(0xF), kEnd}, dx8);
  EXPECT_NE(messages(r).find("at DWORD 1 (byte 4): a dcl token in a DX8 stream"), std::string::npos) << messages(r);
}

}  // namespace
}  // namespace vs11

namespace vs11 {
namespace {

// --- C DWORD arrays and the detection of the form -------------------------

TEST(DwordArray, AsGameSourcesHoldThem) {
  const std::string text =
      "// skinning shader, dumped\n"
      "const DWORD g_vs11_skin[] = {\n"
      "    0xfffe0101, /* version */ 0x00000001, 0xc00f0000,\n"
      "    0x90e40000, 0x0000FFFFul, // end\n"
      "};\n";
  EXPECT_EQ(detectShaderFormat(text), ShaderFormat::CArray);
  const DwordArray a = parseDwordArray(text, "skin.h");
  ASSERT_TRUE(a.ok()) << formatDiagnostics(a.diagnostics);
  EXPECT_EQ(a.words, (std::vector<uint32_t>{0xFFFE0101, 1, 0xC00F0000, 0x90E40000, 0xFFFF}));
  EXPECT_EQ(a.positions[2], (std::pair<uint32_t, uint32_t>{3, 43}));
  // Without braces or a declaration, decimal too.
  const DwordArray bare = parseDwordArray("0xfffe0101, 1, 3222208512, 2430861312, 65535,", "bare.txt");
  ASSERT_TRUE(bare.ok()) << formatDiagnostics(bare.diagnostics);
  EXPECT_EQ(bare.words, a.words);
  const ShaderInput in = compileShaderInput(text, compileNamed("skin.h"));
  EXPECT_EQ(in.format, ShaderFormat::CArray);
  ASSERT_TRUE(in.ok()) << in.compiled.formatted();
  EXPECT_EQ(programText(in.compiled.program), "vs.1.1\nmov oPos, v0\n");
}

TEST(DwordArray, DetectionGoesByContentNotName) {
  const std::string binary("\x01\x01\xfe\xff\xff\xff\x00\x00", 8);
  EXPECT_EQ(detectShaderFormat(binary), ShaderFormat::Bytecode);
  EXPECT_EQ(detectShaderFormat(std::string("\xff\xfe\x01\x01", 4)), ShaderFormat::Bytecode);  // big-endian: refused later
  EXPECT_EQ(detectShaderFormat("; a comment\nvs_1_1\nmov oPos, c0\n"), ShaderFormat::Text);
  EXPECT_EQ(detectShaderFormat("vs.1.1\nmov oPos, c0\n"), ShaderFormat::Text);
  EXPECT_EQ(detectShaderFormat("static const unsigned long x[]={0xFFFE0100,0xffff};"), ShaderFormat::CArray);
  EXPECT_EQ(detectShaderFormat(""), ShaderFormat::Text);
}

TEST(DwordArray, ErrorsNameTheLineAndColumn) {
  const std::pair<const char*, const char*> cases[] = {
      {"{ 0xfffe0101, 0x100000000 }", "1:15: error: '0x100000000' is above 0xFFFFFFFF"},
      {"{ 0xfffe0101,\n  0x1 frob, 0xffff }", "2:7: error: stray word 'frob' in the DWORD list"},
      {"{ 0xfffe0101 0x1 }", "1:14: error: a ',' is missing before '0x1'"},
      {"const DWORD a[] = { 0xfffe0101, 0xffff", "1:19: error: the '{' is never closed"},
      {"{ 0xfffe0101, , 0xffff }", "1:15: error: a ',' with no value before it"},
      {"{ 0xfffe0101, -1 }", "1:15: error: stray '-' in the DWORD list"},
      {"{ 0xfffe0101 } }", "1:16: error: stray text after the array's closing brace"},
      {"{ 0xfffe0101, 0xzz }", "1:15: error: '0xzz' is not a number"},
      {"const DWORD a[] = { };", "error: no DWORD values found"},
      {"{ 0xfffe0101, /* open", "1:15: error: the comment opened at line 1, column 15 is never closed"},
  };
  for (const auto& [text, message] : cases) {
    const DwordArray a = parseDwordArray(text, "a.h");
    ASSERT_FALSE(a.ok()) << text;
    EXPECT_NE(formatDiagnostics(a.diagnostics).find(message), std::string::npos)
        << text << "\n" << formatDiagnostics(a.diagnostics);
  }
  // A stream error names the DWORD and where the array wrote it.
  const ShaderInput in = compileShaderInput("{ 0xfffe0101,\n  0x00000042, 0xffff }", compileNamed("a.h"));
  EXPECT_NE(in.compiled.formatted().find("a.h: error: at DWORD 1 (line 2, column 3): unknown opcode 66"),
            std::string::npos)
      << in.compiled.formatted();
}

}  // namespace
}  // namespace vs11

namespace vs11 {
namespace {

// --- DirectX 8 declarations (D3DVSD tokens, d3d8types.h) ------------------

constexpr uint32_t stream(uint32_t n) { return (1u << 29) | n; }
constexpr uint32_t reg(uint32_t v, uint32_t type) { return (2u << 29) | (type << 16) | v; }
constexpr uint32_t skip(uint32_t dwords) { return (2u << 29) | (1u << 28) | (dwords << 16); }
constexpr uint32_t constant(uint32_t first, uint32_t count) { return (4u << 29) | (count << 25) | first; }

TEST(VertexDeclaration, StreamsRegistersSkipsConstantsAndExtensions) {
  const std::vector<uint32_t> t = {stream(0),       reg(0, 2),  // v0 FLOAT3
                                   skip(2),         reg(2, 4),  // skip 8 bytes, v2 D3DCOLOR
                                   reg(3, 2),       stream(1),  reg(7, 1),  // stream 1: v7 FLOAT2
                                   0x00000000,                  // NOP
                                   constant(9, 2),  std::bit_cast<uint32_t>(1.0f), 0, 0, 0, 0, std::bit_cast<uint32_t>(2.0f), 0, 0,
                                   (5u << 29) | (2u << 24), 0xAAAA, 0xBBBB,  // EXT with two DWORDs
                                   0xFFFFFFFF};
  const DeclarationResult r = decodeDeclaration(t, "d.decl");
  ASSERT_TRUE(r.ok()) << formatDiagnostics(r.diagnostics);
  const VertexDeclaration& d = r.declaration;
  ASSERT_EQ(d.inputs.size(), 4u);
  EXPECT_EQ(d.input(2)->type, VertexDataType::D3dColor);
  EXPECT_EQ(d.input(2)->offset, 20u);  // 12 (FLOAT3) + 8 skipped
  EXPECT_EQ(d.input(3)->offset, 24u);
  EXPECT_EQ(d.input(7)->stream, 1u);
  EXPECT_EQ(d.input(7)->offset, 0u);
  EXPECT_EQ(d.streamStrides, (std::vector<std::pair<uint32_t, uint32_t>>{{0, 36}, {1, 8}}));
  ASSERT_EQ(d.constants.size(), 2u);
  EXPECT_EQ(d.constants[0].reg, 9u);
  EXPECT_EQ(d.constants[0].value[0], 1.0f);
  EXPECT_EQ(d.constants[1].value[1], 2.0f);
  // The same as a C array, from a header.
  const DeclarationResult text = readDeclaration("DWORD decl[] = { 0x20000000, 0x40020000, 0xffffffff };", "d.h");
  ASSERT_TRUE(text.ok()) << formatDiagnostics(text.diagnostics);
  EXPECT_EQ(text.declaration.input(0)->type, VertexDataType::Float3);
}

TEST(VertexDeclaration, ErrorsNameTheDword) {
  const std::pair<std::vector<uint32_t>, const char*> cases[] = {
      {{}, "declaration DWORD 0 (byte 0): the declaration is empty"},
      {{stream(0), reg(0, 2)}, "declaration DWORD 2 (byte 8): the declaration ends without D3DVSD_END()"},
      {{reg(0, 2), 0xFFFFFFFF}, "declaration DWORD 0 (byte 0): a REG or SKIP token before any D3DVSD_STREAM"},
      {{stream(0), reg(0, 8), 0xFFFFFFFF}, "data type 8 is not a D3DVSDT type"},
      {{stream(0), reg(16, 2), 0xFFFFFFFF}, "v16 is not v0..v15"},
      {{stream(0), reg(1, 2), reg(1, 3), 0xFFFFFFFF}, "declaration DWORD 2 (byte 8): v1 is declared twice"},
      {{stream(0), stream(0), 0xFFFFFFFF}, "stream 0 is declared twice"},
      {{stream(0) | (1u << 28), 0xFFFFFFFF}, "tessellator streams are not supported"},
      {{stream(0), (3u << 29), 0xFFFFFFFF}, "a TESSELLATOR token"},
      {{constant(94, 3), 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0xFFFFFFFF}, "loads c94..c96, past the 96-register constant file"},
      {{constant(0, 2), 0, 0, 0, 0, 0xFFFFFFFF}, "the CONST token's 8 values run past the end"},
      {{(6u << 29), 0xFFFFFFFF}, "is of no D3DVSD type (6)"},
      {{stream(0), 0xFFFFFFFF, 0}, "declaration DWORD 2 (byte 8): 1 DWORDs follow D3DVSD_END()"},
  };
  for (const auto& [tokens, message] : cases) {
    const DeclarationResult r = decodeDeclaration(tokens, "d.decl");
    ASSERT_FALSE(r.ok()) << message;
    EXPECT_NE(formatDiagnostics(r.diagnostics).find(message), std::string::npos) << formatDiagnostics(r.diagnostics);
    EXPECT_NE(formatDiagnostics(r.diagnostics).find("d.decl: error: "), std::string::npos);
  }
}

}  // namespace
}  // namespace vs11
