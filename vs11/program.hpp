#pragma once
// The parsed program (IR) every back end consumes. Plain data; indices are already resolved
// (c4[2] -> c6, c9[a0.x] -> relative with base 9), swizzles expanded to four components and
// write masks to bits. Positions are kept for diagnostics.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "vs11/input_usage.hpp"
#include "vs11/opcodes.hpp"
#include "vs11/source.hpp"

namespace vs11 {

enum class Dialect : uint8_t {
  Dx9,  // "vs_1_1": dcl_* declarations, strict validation
  Dx8,  // "vs.1.1": no declarations, DX8 input register convention, lenient validation
};

enum class RegisterFile : uint8_t { Input, Temp, Const, Address, OutPos, OutColor, OutTexcoord, OutFog, OutPointSize };

constexpr unsigned kInputRegisters = 16;    // v0..v15
constexpr unsigned kTempRegisters = 12;     // r0..r11
constexpr unsigned kDefaultConstants = 96;  // c0..c95
constexpr unsigned kMaxConstants = 256;
constexpr unsigned kTexcoordOutputs = 8;    // oT0..oT7
constexpr unsigned kColorOutputs = 2;       // oD0, oD1

// Write-mask bits.
constexpr uint8_t kMaskX = 1, kMaskY = 2, kMaskZ = 4, kMaskW = 8, kMaskAll = 0xF;

struct RelativeAddress {
  bool present = false;
  uint8_t component = 0;  // component of a0 used (0 = x; anything else is a validation error)
  SourceLocation location;  // of the a0 term
};

struct SourceOperand {
  RegisterFile file = RegisterFile::Temp;
  int32_t index = 0;  // register number; with `relative` the constant base added to a0.x
  RelativeAddress relative;
  std::array<uint8_t, 4> swizzle{0, 1, 2, 3};  // component read for each of x, y, z, w
  bool negate = false;
  SourceLocation location;

  bool identitySwizzle() const { return swizzle == std::array<uint8_t, 4>{0, 1, 2, 3}; }
  bool replicateSwizzle() const {
    return swizzle[0] == swizzle[1] && swizzle[1] == swizzle[2] && swizzle[2] == swizzle[3];
  }
};

struct DestOperand {
  RegisterFile file = RegisterFile::Temp;
  int32_t index = 0;
  uint8_t mask = kMaskAll;     // effective mask (the opcode's default when none was written)
  bool explicitMask = false;   // a mask was written in the source
  SourceLocation location;
  SourceLocation maskLocation;  // of the '.' starting the mask when explicit
};

struct Instruction {
  Opcode opcode = Opcode::Nop;
  DestOperand dst;
  std::array<SourceOperand, 3> src{};
  uint8_t sourceCount = 0;
  SourceLocation location;  // of the mnemonic
};

struct Declaration {
  InputUsage usage = InputUsage::Position;
  uint32_t usageIndex = 0;
  int32_t reg = 0;  // input register number (v<reg>)
  SourceLocation location;
};

struct DefConstant {
  int32_t reg = 0;  // constant register number
  std::array<float, 4> value{};
  SourceLocation location;
};

struct Program {
  Dialect dialect = Dialect::Dx9;
  std::vector<Instruction> instructions;
  std::vector<Declaration> declarations;
  std::vector<DefConstant> defs;
  uint32_t slotCount = 0;                  // sum of opcode slot costs
  uint32_t constantCount = kDefaultConstants;  // size of the constant file the program targets
};

// Display name keeping D3D spelling: "v3", "r0", "c12", "a0", "oPos", "oD1", "oT7", "oFog", "oPts".
std::string registerName(RegisterFile file, int32_t index);
// ".xyz" style text of a mask ("" for the full mask).
std::string maskText(uint8_t mask);

}  // namespace vs11
