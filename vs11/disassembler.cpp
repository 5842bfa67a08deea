#include "vs11/disassembler.hpp"

#include <charconv>

namespace vs11 {

namespace {
std::string number(float v) {
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v);
  (void)ec;
  return std::string(buf, p);
}
}  // namespace

std::string sourceOperandText(const SourceOperand& s) {
  std::string t = s.negate ? "-" : "";
  if (s.relative.present) {
    t += "c[a0." + std::string(1, "xyzw"[s.relative.component & 3u]) + " + " + std::to_string(s.index) + "]";
  } else {
    t += registerName(s.file, s.index);
  }
  if (!s.identitySwizzle()) {
    // Shortest form that expands back to the same swizzle (trailing repeats dropped).
    std::size_t n = 4;
    while (n > 1 && s.swizzle[n - 1] == s.swizzle[n - 2]) --n;
    t += ".";
    for (std::size_t i = 0; i < n; ++i) t += "xyzw"[s.swizzle[i]];
  }
  return t;
}

std::string destOperandText(const DestOperand& d, Opcode op) {
  std::string t = registerName(d.file, d.index);
  if (d.explicitMask || d.mask != defaultMask(op)) {
    std::string m = maskText(d.mask);
    t += m.empty() ? ".xyzw" : m;
  }
  return t;
}

std::string instructionText(const Instruction& ins) {
  const OpcodeInfo& info = opcodeInfo(ins.opcode);
  std::string t(info.name);
  bool first = true;
  auto sep = [&] {
    t += first ? " " : ", ";
    first = false;
  };
  if (info.hasDest) {
    sep();
    t += destOperandText(ins.dst, ins.opcode);
  }
  for (uint8_t i = 0; i < ins.sourceCount; ++i) {
    sep();
    t += sourceOperandText(ins.src[i]);
  }
  return t;
}

std::string programText(const Program& p) {
  std::string t = p.dialect == Dialect::Dx9 ? "vs_1_1\n" : "vs.1.1\n";
  for (const auto& d : p.declarations)
    t += "dcl_" + std::string(usageName(d.usage)) + std::to_string(d.usageIndex) + " v" + std::to_string(d.reg) + "\n";
  for (const auto& d : p.defs)
    t += "def c" + std::to_string(d.reg) + ", " + number(d.value[0]) + ", " + number(d.value[1]) + ", " +
         number(d.value[2]) + ", " + number(d.value[3]) + "\n";
  for (const auto& ins : p.instructions) t += instructionText(ins) + "\n";
  return t;
}

}  // namespace vs11
