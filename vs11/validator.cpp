#include "vs11/validator.hpp"

#include <array>
#include <vector>

#include "vs11/input_mapping.hpp"

namespace vs11 {

namespace {

bool isOutput(RegisterFile f) {
  return f == RegisterFile::OutPos || f == RegisterFile::OutColor || f == RegisterFile::OutTexcoord ||
         f == RegisterFile::OutFog || f == RegisterFile::OutPointSize;
}

// Number of registers of a file; 1 for the single-register files.
int32_t registerCount(RegisterFile f, uint32_t constants) {
  switch (f) {
    case RegisterFile::Input: return static_cast<int32_t>(kInputRegisters);
    case RegisterFile::Temp: return static_cast<int32_t>(kTempRegisters);
    case RegisterFile::Const: return static_cast<int32_t>(constants);
    case RegisterFile::OutColor: return static_cast<int32_t>(kColorOutputs);
    case RegisterFile::OutTexcoord: return static_cast<int32_t>(kTexcoordOutputs);
    default: return 1;
  }
}

std::string rangeText(RegisterFile f, uint32_t constants) {
  int32_t n = registerCount(f, constants);
  if (n == 1) return registerName(f, 0) + " only";
  return registerName(f, 0) + ".." + registerName(f, n - 1);
}

std::string componentsText(uint8_t mask) {
  std::string s = ".";
  for (unsigned i = 0; i < 4; ++i)
    if ((mask & (1u << i)) != 0) s += "xyzw"[i];
  return s;
}

class Validator {
 public:
  Validator(const Program& p, DiagnosticEngine& d)
      : p_(p), d_(d), strict_(p.dialect == Dialect::Dx9 ? Severity::Error : Severity::Warning) {}

  bool run() {
    std::size_t before = d_.errorCount();
    checkDeclarations();
    checkDefs();
    uint32_t slots = 0;
    bool slotsReported = false;
    for (const auto& ins : p_.instructions) {
      checkInstruction(ins);
      slots += opcodeInfo(ins.opcode).slots;
      if (slots > kMaxInstructionSlots && !slotsReported) {
        slotsReported = true;
        d_.error(ins.location, "program uses " + std::to_string(p_.slotCount) + " instruction slots; vs_1_1 allows at most " +
                                   std::to_string(kMaxInstructionSlots) + " (the limit is exceeded here)");
      }
    }
    if (oPosMask_ != kMaskAll && !p_.instructions.empty()) {
      uint8_t missing = static_cast<uint8_t>(kMaskAll & ~oPosMask_);
      std::string what = missing == kMaskAll ? "oPos is never written" : "oPos" + componentsText(missing) + " is never written";
      d_.warning(p_.instructions.back().location, what + "; unwritten components default to (0, 0, 0, 1)");
    }
    return d_.errorCount() == before;
  }

 private:
  void checkDeclarations() {
    for (std::size_t i = 0; i < p_.declarations.size(); ++i) {
      const auto& dc = p_.declarations[i];
      std::string dclName = "dcl_" + std::string(usageName(dc.usage)) + std::to_string(dc.usageIndex);
      if (dc.reg < 0 || dc.reg >= static_cast<int32_t>(kInputRegisters)) {
        d_.error(dc.location, "input register v" + std::to_string(dc.reg) + " is out of range (v0..v15)");
        continue;
      }
      if (declared_[static_cast<std::size_t>(dc.reg)]) {
        d_.error(dc.location, "v" + std::to_string(dc.reg) + " is declared twice");
        continue;
      }
      for (std::size_t j = 0; j < i; ++j) {
        const auto& o = p_.declarations[j];
        if (o.usage == dc.usage && o.usageIndex == dc.usageIndex)
          d_.error(dc.location, dclName + " is already declared for v" + std::to_string(o.reg));
      }
      if (!attributeLocation(dc.usage, dc.usageIndex))
        d_.error(dc.location, dclName + " has no vertex attribute location (see the table in docs/vs11.md)");
      declared_[static_cast<std::size_t>(dc.reg)] = true;
    }
  }

  void checkDefs() {
    std::vector<bool> seen(p_.constantCount, false);
    for (const auto& df : p_.defs) {
      if (df.reg < 0 || df.reg >= static_cast<int32_t>(p_.constantCount)) {
        d_.error(df.location, "register " + registerName(RegisterFile::Const, df.reg) + " is out of range (" +
                                  rangeText(RegisterFile::Const, p_.constantCount) + ")");
        continue;
      }
      if (seen[static_cast<std::size_t>(df.reg)])
        d_.error(df.location, registerName(RegisterFile::Const, df.reg) + " is defined twice");
      seen[static_cast<std::size_t>(df.reg)] = true;
    }
  }

  bool inRange(RegisterFile f, int32_t index) const { return index >= 0 && index < registerCount(f, p_.constantCount); }

  void checkInstruction(const Instruction& ins) {
    const OpcodeInfo& info = opcodeInfo(ins.opcode);
    std::string op(info.name);
    const SourceOperand* firstConst = nullptr;
    const SourceOperand* firstInput = nullptr;
    for (unsigned s = 0; s < ins.sourceCount; ++s) {
      const SourceOperand& src = ins.src[s];
      bool matrixTable = info.matrixRows != 0 && s == 1;
      if (!checkSource(ins, src, matrixTable ? info.matrixRows : 1u)) continue;
      if (src.file == RegisterFile::Const) {
        if (firstConst == nullptr) firstConst = &src;
        else if (firstConst->index != src.index || firstConst->relative.present != src.relative.present)
          d_.error(src.location, "an instruction can read only one constant register; '" + op + "' reads " +
                                     describe(*firstConst) + " and " + describe(src));
      }
      if (src.file == RegisterFile::Input) {
        if (firstInput == nullptr) firstInput = &src;
        else if (firstInput->index != src.index)
          d_.error(src.location, "an instruction can read only one input register; '" + op + "' reads " +
                                     describe(*firstInput) + " and " + describe(src));
      }
      checkInitialized(ins, s, matrixTable ? info.matrixRows : 1u);
    }
    if (info.scalar && !ins.src[0].replicateSwizzle())
      d_.warning(ins.src[0].location, "'" + op + "' reads one component; without a replicate swizzle (.x, .y, .z or .w) it uses ." +
                                          std::string(1, "xyzw"[ins.src[0].swizzle[0]]));
    if (info.matrixRows != 0) {
      const SourceOperand& s1 = ins.src[1];
      if (!s1.identitySwizzle() || s1.negate)
        d_.error(s1.location, "src1 of '" + op + "' takes no swizzle or negation");
      if (ins.dst.file == ins.src[0].file && ins.dst.index == ins.src[0].index)
        d_.error(ins.dst.location, "the destination of '" + op + "' must not be its first source (" +
                                       registerName(ins.dst.file, ins.dst.index) + ")");
    }
    if (info.hasDest) checkDest(ins, info);
  }

  static std::string describe(const SourceOperand& s) {
    if (s.relative.present) return "c[a0.x + " + std::to_string(s.index) + "]";
    return registerName(s.file, s.index);
  }

  // Access, range and relative-addressing rules for one source; false when unusable.
  bool checkSource(const Instruction&, const SourceOperand& s, unsigned rows) {
    if (s.file == RegisterFile::Address) {
      d_.error(s.location, "a0 cannot be read directly; it is only usable as a relative index, as in c[a0.x + n]");
      return false;
    }
    if (isOutput(s.file)) {
      d_.error(s.location, "cannot read output register " + registerName(s.file, s.index) + ": outputs are write-only");
      return false;
    }
    bool ok = true;
    if (s.relative.present) {
      if (s.file != RegisterFile::Const) {
        d_.error(s.location, "relative addressing is only allowed on constant registers");
        ok = false;
      }
      if (s.relative.component != 0)
        d_.error(s.relative.location, "a0 has only an .x component in vs_1_1; use a0.x");
      if (!a0Written_)
        d_.report(strict_, s.relative.location, "a0.x is read before it is written (mov a0.x, ...)");
    }
    int32_t last = s.index + static_cast<int32_t>(rows) - 1;
    if (!inRange(s.file, s.index) || !inRange(s.file, last)) {
      std::string what = s.relative.present ? "relative base c[a0.x + " + std::to_string(s.index) + "]"
                                            : "register " + registerName(s.file, s.index);
      if (rows > 1) what += " (with the " + std::to_string(rows) + " rows it reads)";
      d_.error(s.location, what + " is out of range (" + rangeText(s.file, p_.constantCount) + ")");
      ok = false;
    }
    return ok;
  }

  void checkInitialized(const Instruction& ins, unsigned s, unsigned rows) {
    const SourceOperand& src = ins.src[s];
    uint8_t positions = sourcePositionsRead(ins, s);
    uint8_t comps = 0;
    for (unsigned i = 0; i < 4; ++i)
      if ((positions & (1u << i)) != 0) comps = static_cast<uint8_t>(comps | (1u << src.swizzle[i]));
    for (unsigned r = 0; r < rows; ++r) {
      auto idx = static_cast<std::size_t>(src.index + static_cast<int32_t>(r));
      if (src.file == RegisterFile::Temp) {
        uint8_t missing = static_cast<uint8_t>(comps & ~tempWritten_[idx]);
        if (missing != 0)
          d_.report(strict_, src.location, "reading uninitialized temporary register " +
                                               registerName(RegisterFile::Temp, static_cast<int32_t>(idx)) + componentsText(missing));
      } else if (src.file == RegisterFile::Input && !declared_[idx]) {
        if (p_.dialect == Dialect::Dx9)
          d_.error(src.location, "input register " + registerName(RegisterFile::Input, static_cast<int32_t>(idx)) +
                                     " is read but not declared with dcl_*");
        else if (!p_.declarations.empty())
          d_.warning(src.location, "input register " + registerName(RegisterFile::Input, static_cast<int32_t>(idx)) +
                                       " is read but not declared with dcl_*");
      }
    }
  }

  void checkDest(const Instruction& ins, const OpcodeInfo& info) {
    const DestOperand& d = ins.dst;
    std::string op(info.name);
    std::string name = registerName(d.file, d.index);
    if (d.file == RegisterFile::Input || d.file == RegisterFile::Const) {
      d_.error(d.location, "cannot write to " + std::string(d.file == RegisterFile::Input ? "input" : "constant") +
                               " register " + name + ": it is read-only");
      return;
    }
    if (!inRange(d.file, d.index)) {
      d_.error(d.location, "register " + name + " is out of range (" + rangeText(d.file, p_.constantCount) + ")");
      return;
    }
    switch (info.maskRule) {
      case MaskRule::Any: break;
      case MaskRule::FixedXyzw:
      case MaskRule::FixedXyz:
      case MaskRule::FixedXy:
        if (d.explicitMask && d.mask != defaultMask(ins.opcode))
          d_.error(d.maskLocation, "'" + op + "' writes " + componentsText(defaultMask(ins.opcode)) +
                                       ": its write mask must be " + componentsText(defaultMask(ins.opcode)) + " or omitted");
        break;
      case MaskRule::FrcYorXy:
        if (!d.explicitMask || (d.mask != kMaskY && d.mask != (kMaskX | kMaskY)))
          d_.error(d.explicitMask ? d.maskLocation : d.location, "frc in vs_1_1 needs a write mask of .y or .xy");
        break;
    }
    if (d.file == RegisterFile::Address) {
      if (ins.opcode != Opcode::Mov) d_.error(d.location, "only mov can write a0 in vs_1_1");
      if (d.mask != kMaskX) d_.error(d.explicitMask ? d.maskLocation : d.location, "a0 has only an .x component in vs_1_1; write a0.x");
      a0Written_ = true;
    }
    if (d.file == RegisterFile::OutFog || d.file == RegisterFile::OutPointSize) {
      if (p_.dialect == Dialect::Dx9 && d.explicitMask)
        d_.error(d.maskLocation, name + " is scalar and takes no write mask in vs_1_1");
      else if (d.explicitMask && d.mask != kMaskX)
        d_.error(d.maskLocation, name + " is scalar: only its .x component can be written");
    }
    if (d.file == RegisterFile::Temp)
      tempWritten_[static_cast<std::size_t>(d.index)] = static_cast<uint8_t>(tempWritten_[static_cast<std::size_t>(d.index)] | d.mask);
    if (d.file == RegisterFile::OutPos) oPosMask_ = static_cast<uint8_t>(oPosMask_ | d.mask);
  }

  const Program& p_;
  DiagnosticEngine& d_;
  Severity strict_;
  std::array<bool, kInputRegisters> declared_{};
  std::array<uint8_t, kTempRegisters> tempWritten_{};
  bool a0Written_ = false;
  uint8_t oPosMask_ = 0;
};

}  // namespace

uint8_t sourcePositionsRead(const Instruction& ins, unsigned s) {
  const OpcodeInfo& info = opcodeInfo(ins.opcode);
  if (info.scalar) return kMaskX;
  if (info.matrixColumns != 0) return info.matrixColumns == 4 ? kMaskAll : 0x7;
  switch (ins.opcode) {
    case Opcode::Dp3: return 0x7;
    case Opcode::Dp4: return kMaskAll;
    case Opcode::Lit: return kMaskX | kMaskY | kMaskW;
    case Opcode::Dst: return s == 0 ? (kMaskY | kMaskZ) : (kMaskY | kMaskW);
    default: return ins.dst.mask;
  }
}

bool validateProgram(const Program& program, DiagnosticEngine& diags) { return Validator(program, diags).run(); }

}  // namespace vs11
