#include "vs11/interpreter.hpp"

#include <algorithm>
#include <array>
#include <cfloat>
#include <cmath>
#include <limits>

namespace vs11 {

int32_t addressFromFloat(float value) {
  float f = std::floor(value);
  if (!(f >= -2147483648.0f)) return std::numeric_limits<int32_t>::min();  // also NaN
  if (f >= 2147483648.0f) return std::numeric_limits<int32_t>::max();
  return static_cast<int32_t>(f);
}

Vec4 attributeValue(std::span<const float> components) {
  Vec4 v{0.0f, 0.0f, 0.0f, 1.0f};
  for (unsigned i = 0; i < 4 && i < components.size(); ++i) v[i] = components[i];
  return v;
}

float reciprocal(float x) { return x == 0.0f ? FLT_MAX : 1.0f / x; }

float reciprocalSqrt(float x) {
  x = std::fabs(x);
  return x == 0.0f ? FLT_MAX : 1.0f / std::sqrt(x);
}

float log2Abs(float x) {
  x = std::fabs(x);
  return x == 0.0f ? -FLT_MAX : std::log2(x);
}

Vec4 expPartial(float x) {
  float f = std::floor(x);
  return {std::exp2(f), x - f, std::exp2(x), 1.0f};
}

Vec4 lighting(const Vec4& s) {
  constexpr float kPowerLimit = 127.9961f;
  Vec4 d{1.0f, 0.0f, 0.0f, 1.0f};
  float power = std::fmax(-kPowerLimit, std::fmin(kPowerLimit, s.w));
  if (s.x > 0.0f) {
    d.y = s.x;
    if (s.y > 0.0f) d.z = std::pow(s.y, power);  // s.y > 0: never pow(0, 0)
  }
  return d;
}

Vec4 distanceVector(const Vec4& a, const Vec4& b) { return {1.0f, a.y * b.y, a.z, b.w}; }

namespace {

float dot3(const Vec4& a, const Vec4& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
float dot4(const Vec4& a, const Vec4& b) { return a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w; }
Vec4 splat(float v) { return {v, v, v, v}; }

template <typename F>
Vec4 zip(const Vec4& a, const Vec4& b, F f) {
  return {f(a.x, b.x), f(a.y, b.y), f(a.z, b.z), f(a.w, b.w)};
}

class Machine {
 public:
  Machine(const Program& p, const InterpreterInputs& in, const std::array<int16_t, kMaxConstants>& defSlot)
      : p_(p), in_(in), defSlot_(defSlot) {}

  VertexOutputs run() {
    for (const auto& ins : p_.instructions) execute(ins);
    return out_;
  }

 private:
  Vec4 constant(int64_t index) const {
    if (index < 0 || index >= static_cast<int64_t>(p_.constantCount) || index >= static_cast<int64_t>(kMaxConstants))
      return {};
    auto i = static_cast<std::size_t>(index);
    if (defSlot_[i] >= 0) {
      const auto& v = p_.defs[static_cast<std::size_t>(defSlot_[i])].value;
      return {v[0], v[1], v[2], v[3]};
    }
    return i < in_.constants.size() ? in_.constants[i] : Vec4{};
  }

  // Unswizzled register value; `row` steps the register for matrix macros.
  Vec4 fetch(const SourceOperand& s, int32_t row) const {
    int64_t index = int64_t{s.index} + row;
    switch (s.file) {
      case RegisterFile::Const:
        return constant(s.relative.present ? index + a0_ : index);
      case RegisterFile::Input:
        if (index >= 0 && static_cast<uint64_t>(index) < in_.inputs.size() && index < static_cast<int64_t>(kInputRegisters))
          return in_.inputs[static_cast<std::size_t>(index)];
        return {0.0f, 0.0f, 0.0f, 1.0f};
      case RegisterFile::Temp:
        if (index >= 0 && index < static_cast<int64_t>(kTempRegisters)) return r_[static_cast<std::size_t>(index)];
        return {};
      default:
        return {};
    }
  }

  Vec4 read(const SourceOperand& s, int32_t row = 0) const {
    Vec4 v = fetch(s, row);
    Vec4 r{v[s.swizzle[0]], v[s.swizzle[1]], v[s.swizzle[2]], v[s.swizzle[3]]};
    if (s.negate) r = {-r.x, -r.y, -r.z, -r.w};
    return r;
  }

  void write(const DestOperand& d, const Vec4& v) {
    auto masked = [&](Vec4& target) {
      for (unsigned i = 0; i < 4; ++i)
        if ((d.mask & (1u << i)) != 0) target[i] = v[i];
    };
    auto idx = static_cast<std::size_t>(d.index);
    switch (d.file) {
      case RegisterFile::Temp:
        if (d.index >= 0 && idx < kTempRegisters) masked(r_[idx]);
        break;
      case RegisterFile::Address:
        if ((d.mask & kMaskX) != 0) a0_ = addressFromFloat(v.x);
        break;
      case RegisterFile::OutPos:
        masked(out_.pos);
        out_.written |= kWrotePos;
        break;
      case RegisterFile::OutColor:
        if (d.index == 0) {
          masked(out_.d0);
          out_.written |= kWroteD0;
        } else if (d.index == 1) {
          masked(out_.d1);
          out_.written |= kWroteD1;
        }
        break;
      case RegisterFile::OutTexcoord:
        if (d.index >= 0 && idx < kTexcoordOutputs) {
          masked(out_.t[idx]);
          out_.written |= static_cast<uint32_t>(kWroteT0) << idx;
        }
        break;
      case RegisterFile::OutFog:
        out_.fog = v.x;
        out_.written |= kWroteFog;
        break;
      case RegisterFile::OutPointSize:
        out_.pts = v.x;
        out_.written |= kWrotePts;
        break;
      default:
        break;  // inputs and constants are read-only (rejected by the validator)
    }
  }

  void execute(const Instruction& ins) {
    const OpcodeInfo& info = opcodeInfo(ins.opcode);
    if (ins.opcode == Opcode::Nop) return;
    if (info.matrixRows != 0) {
      Vec4 a = read(ins.src[0]);
      Vec4 r{};
      for (uint8_t row = 0; row < info.matrixRows; ++row) {
        Vec4 m = read(ins.src[1], row);
        r[row] = info.matrixColumns == 4 ? dot4(a, m) : dot3(a, m);
      }
      write(ins.dst, r);
      return;
    }
    Vec4 a = ins.sourceCount > 0 ? read(ins.src[0]) : Vec4{};
    Vec4 b = ins.sourceCount > 1 ? read(ins.src[1]) : Vec4{};
    Vec4 c = ins.sourceCount > 2 ? read(ins.src[2]) : Vec4{};
    Vec4 r{};
    switch (ins.opcode) {
      case Opcode::Add: r = zip(a, b, [](float x, float y) { return x + y; }); break;
      case Opcode::Sub: r = zip(a, b, [](float x, float y) { return x - y; }); break;
      case Opcode::Mul: r = zip(a, b, [](float x, float y) { return x * y; }); break;
      case Opcode::Mad: r = {a.x * b.x + c.x, a.y * b.y + c.y, a.z * b.z + c.z, a.w * b.w + c.w}; break;
      case Opcode::Min: r = zip(a, b, [](float x, float y) { return x < y ? x : y; }); break;
      case Opcode::Max: r = zip(a, b, [](float x, float y) { return x >= y ? x : y; }); break;
      case Opcode::Mov: r = a; break;
      case Opcode::Dp3: r = splat(dot3(a, b)); break;
      case Opcode::Dp4: r = splat(dot4(a, b)); break;
      case Opcode::Sge: r = zip(a, b, [](float x, float y) { return x >= y ? 1.0f : 0.0f; }); break;
      case Opcode::Slt: r = zip(a, b, [](float x, float y) { return x < y ? 1.0f : 0.0f; }); break;
      case Opcode::Rcp: r = splat(reciprocal(a.x)); break;
      case Opcode::Rsq: r = splat(reciprocalSqrt(a.x)); break;
      case Opcode::Exp: r = splat(std::exp2(a.x)); break;
      case Opcode::Expp: r = expPartial(a.x); break;
      case Opcode::Log:
      case Opcode::Logp: r = splat(log2Abs(a.x)); break;
      case Opcode::Frc: r = {a.x - std::floor(a.x), a.y - std::floor(a.y), a.z - std::floor(a.z), a.w - std::floor(a.w)}; break;
      case Opcode::Lit: r = lighting(a); break;
      case Opcode::Dst: r = distanceVector(a, b); break;
      default: return;
    }
    write(ins.dst, r);
  }

  const Program& p_;
  const InterpreterInputs& in_;
  const std::array<int16_t, kMaxConstants>& defSlot_;
  std::array<Vec4, kTempRegisters> r_{};  // temps start at 0 (reading them unwritten is invalid)
  int32_t a0_ = 0;
  VertexOutputs out_{};
};

std::array<int16_t, kMaxConstants> defSlots(const Program& p) {
  std::array<int16_t, kMaxConstants> slots;
  slots.fill(-1);
  for (std::size_t i = 0; i < p.defs.size() && i < 32768; ++i) {
    int32_t reg = p.defs[i].reg;
    if (reg >= 0 && reg < static_cast<int32_t>(kMaxConstants)) slots[static_cast<std::size_t>(reg)] = static_cast<int16_t>(i);
  }
  return slots;
}

}  // namespace

VertexOutputs runVertex(const Program& program, const InterpreterInputs& in) {
  auto slots = defSlots(program);
  return Machine(program, in, slots).run();
}

void runVertices(const Program& program, std::span<const Vec4> inputs, std::span<const Vec4> constants,
                 std::span<VertexOutputs> outputs) {
  auto slots = defSlots(program);
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    // A short input span gives the missing registers their (0, 0, 0, 1) default.
    std::size_t offset = i * kInputRegisters;
    std::size_t count = offset < inputs.size() ? std::min<std::size_t>(kInputRegisters, inputs.size() - offset) : 0;
    InterpreterInputs in{count != 0 ? inputs.subspan(offset, count) : std::span<const Vec4>(), constants};
    outputs[i] = Machine(program, in, slots).run();
  }
}

}  // namespace vs11
