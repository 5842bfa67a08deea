#include "tests/vs11/random_program.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <optional>
#include <string_view>

#include "vs11/opcodes.hpp"

namespace vs11::testing {

float generalValue(std::mt19937& rng) {
  std::uniform_real_distribution<float> mag(static_cast<float>(kGeneralMin), static_cast<float>(kGeneralMax));
  const float m = mag(rng);
  return std::bernoulli_distribution(0.5)(rng) ? -m : m;
}

float indexValue(std::mt19937& rng) {
  const int k = std::uniform_int_distribution<int>(-3, 8)(rng);
  const int q = std::uniform_int_distribution<int>(1, 3)(rng);
  return static_cast<float>(k) + 0.25f * static_cast<float>(q);
}

const char* opClassName(OpClass c) {
  switch (c) {
    case OpClass::Exact: return "exact (add/mul/mad/dp/min/max/mov/sge/slt/frc/dst/m*x*)";
    case OpClass::Reciprocal: return "with rcp/rsq";
    case OpClass::ExpLog: return "with exp/expp/log/logp";
    case OpClass::Pow: return "with lit (pow)";
  }
  return "?";
}

OpClass opClassOf(uint8_t opcode) {
  const auto o = static_cast<Opcode>(opcode);
  if (o == Opcode::Rcp || o == Opcode::Rsq) return OpClass::Reciprocal;
  if (o == Opcode::Exp || o == Opcode::Expp || o == Opcode::Log || o == Opcode::Logp) return OpClass::ExpLog;
  if (o == Opcode::Lit) return OpClass::Pow;
  return OpClass::Exact;
}

namespace {

struct Range {
  double hi = 0.0;  // upper bound on |value|
  double lo = 0.0;  // lower bound on |value|
};

struct Comp {
  bool written = false;
  Range r;
};

enum class Kind { Temp, Input, Const, Rel };

struct Src {
  Kind kind = Kind::Temp;
  int reg = 0;  // temp / input number, constant index, or relative base
  std::array<int, 4> swz{0, 1, 2, 3};
  int letters = 0;  // swizzle letters written in the text; 0: none
  std::array<int, 4> text{0, 1, 2, 3};
  bool neg = false;
  bool rgba = false;
  int form = 0;  // textual variant of a constant reference
};

// Registers an instruction has already used (one distinct c, one distinct v).
struct Ctx {
  std::optional<int> v;
  std::optional<std::pair<bool, int>> c;  // (relative, index)
};

struct Dst {
  bool temp = true;
  int reg = 0;
  std::string name;
  uint8_t mask = 0xF;
  bool explicitMask = false;
};

constexpr std::string_view kUsages[] = {"position", "blendweight", "blendindices", "normal", "psize",
                                        "color", "color1", "texcoord", "texcoord1", "texcoord2",
                                        "texcoord3", "texcoord4", "texcoord5", "texcoord6", "texcoord7",
                                        "position1", "normal1", "tangent", "binormal"};

std::string maskString(uint8_t m) {
  std::string s = ".";
  for (int i = 0; i < 4; ++i)
    if (m & (1u << i)) s += "xyzw"[i];
  return s;
}

class Generator {
 public:
  Generator(std::mt19937& rng, const GeneratorOptions& o) : rng_(rng), o_(o) {}

  RandomProgram run() {
    out_.opcodeCounts.assign(static_cast<size_t>(Opcode::Nop) + 1, 0);
    n_ = static_cast<int>(o_.constantCount);
    useRelative_ = chance(0.7);
    setUpInputs();
    setUpDefs();
    std::string body;
    const uint32_t target = static_cast<uint32_t>(uni(static_cast<int>(o_.minInstructions), static_cast<int>(o_.maxInstructions)));
    // Room for the final output moves (at most 11 + oFog + oPts + oPos fallback).
    constexpr uint32_t kReserve = 14;
    for (int attempts = 0; out_.instructions < target && attempts < 4000; ++attempts) {
      std::string line;
      uint32_t cost = 0;
      if (!instruction(line, cost)) continue;
      if (out_.slots + cost + kReserve > kMaxInstructionSlots) break;
      body += line + "\n";
      out_.slots += cost;
      ++out_.instructions;
      commit();
    }
    body_ = body;
    body += finalMoves();
    out_.source = header_ + body;
    return out_;
  }

 private:
  int uni(int lo, int hi) { return std::uniform_int_distribution<int>(lo, hi)(rng_); }
  bool chance(double p) { return std::bernoulli_distribution(p)(rng_); }
  template <typename T>
  const T& pick(const std::vector<T>& v) { return v[static_cast<size_t>(uni(0, static_cast<int>(v.size()) - 1))]; }

  void setUpInputs() {
    std::vector<int> regs(16);
    for (int i = 0; i < 16; ++i) regs[static_cast<size_t>(i)] = i;
    std::shuffle(regs.begin(), regs.end(), rng_);
    std::vector<size_t> usages(std::size(kUsages));
    for (size_t i = 0; i < usages.size(); ++i) usages[i] = i;
    std::shuffle(usages.begin(), usages.end(), rng_);
    const int count = uni(1, 4);
    const bool index = useRelative_ && chance(0.7);
    header_ = "vs_1_1\n";
    for (int i = 0; i < count + (index ? 1 : 0); ++i) {
      RandomInput in;
      in.reg = static_cast<uint32_t>(regs[static_cast<size_t>(i)]);
      in.indexLike = index && i == count;
      out_.inputs.push_back(in);
      header_ += "dcl_" + std::string(kUsages[usages[static_cast<size_t>(i)]]) + " v" + std::to_string(in.reg) + "\n";
    }
  }

  static std::string number(float v) {
    if (v == 0.0f) return std::signbit(v) ? "-0.0" : "0";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.9g", static_cast<double>(v));
    return buf;
  }

  void addDef(int reg, std::array<float, 4> value) {
    defs_[static_cast<size_t>(reg)] = value;
    header_ += "def c" + std::to_string(reg) + ", " + number(value[0]) + ", " + number(value[1]) + ", " +
               number(value[2]) + ", " + number(value[3]) + "\n";
  }

  void setUpDefs() {
    defs_.assign(static_cast<size_t>(n_), std::nullopt);
    std::vector<int> regs(static_cast<size_t>(n_));
    for (int i = 0; i < n_; ++i) regs[static_cast<size_t>(i)] = i;
    std::shuffle(regs.begin(), regs.end(), rng_);
    size_t next = 0;
    indexDef_ = regs[next++];
    addDef(indexDef_, {indexValue(rng_), indexValue(rng_), indexValue(rng_), indexValue(rng_)});
    zeroDef_ = regs[next++];
    addDef(zeroDef_, {0.0f, -0.0f, generalValue(rng_), generalValue(rng_)});
    litDef_ = regs[next++];
    std::uniform_real_distribution<float> y(0.9f, 1.0f);
    const float powers[] = {0.0f, -0.0f, 200.0f, -200.0f, 127.99f};
    float w = useRelative_ ? 0.0f : powers[uni(0, 4)];
    addDef(litDef_, {chance(0.8) ? std::abs(generalValue(rng_)) : generalValue(rng_), chance(0.9) ? y(rng_) : -y(rng_),
                     generalValue(rng_), w});
    const int general = uni(0, 3);
    for (int i = 0; i < general; ++i)
      addDef(regs[next++], {generalValue(rng_), generalValue(rng_), generalValue(rng_), generalValue(rng_)});
    relRange_ = {kGeneralMax, 0.0};
    for (const auto& d : defs_)
      if (d)
        for (float f : *d) relRange_.hi = std::max(relRange_.hi, static_cast<double>(std::abs(f)));
  }

  Range constRange(int index, int comp) const {
    if (index < 0 || index >= n_) return {0.0, 0.0};
    if (const auto& d = defs_[static_cast<size_t>(index)]) {
      double v = std::abs(static_cast<double>((*d)[static_cast<size_t>(comp)]));
      return {v, v};
    }
    return {kGeneralMax, kGeneralMin};
  }

  Range inputRange(int reg) const {
    for (const RandomInput& in : out_.inputs)
      if (static_cast<int>(in.reg) == reg) return in.indexLike ? Range{kIndexMax, 0.25} : Range{kGeneralMax, kGeneralMin};
    return {1.0, 0.0};
  }

  Range rangeOf(const Src& s, int lane) const {
    const int comp = s.swz[static_cast<size_t>(lane)];
    switch (s.kind) {
      case Kind::Temp: return temps_[static_cast<size_t>(s.reg)][static_cast<size_t>(comp)].r;
      case Kind::Input: return inputRange(s.reg);
      case Kind::Const: return constRange(s.reg, comp);
      case Kind::Rel: return relRange_;
    }
    return {};
  }

  uint8_t written(int temp) const {
    uint8_t m = 0;
    for (int c = 0; c < 4; ++c)
      if (temps_[static_cast<size_t>(temp)][static_cast<size_t>(c)].written) m = static_cast<uint8_t>(m | (1u << c));
    return m;
  }

  void randomSwizzle(Src& s, uint8_t pool) {
    std::vector<int> letters;
    for (int c = 0; c < 4; ++c)
      if (pool & (1u << c)) letters.push_back(c);
    const int r = uni(0, 99);
    s.letters = r < 35 ? 0 : r < 55 ? 1 : r < 70 ? 2 : r < 85 ? 3 : 4;
    if (s.letters == 0 && pool != 0xF) s.letters = uni(1, 4);
    for (int i = 0; i < s.letters; ++i) s.text[static_cast<size_t>(i)] = pick(letters);
    if (s.letters > 0)
      for (int i = 0; i < 4; ++i) s.swz[static_cast<size_t>(i)] = s.text[static_cast<size_t>(std::min(i, s.letters - 1))];
    s.rgba = chance(0.1);
  }

  // A random source the instruction may add given what it already reads.
  std::optional<Src> source(Ctx& ctx, bool temps = true, bool inputs = true, bool consts = true, bool relative = true) {
    for (int attempt = 0; attempt < 8; ++attempt) {
      Src s;
      const int r = uni(0, 99);
      s.kind = r < 45 ? Kind::Temp : r < 70 ? Kind::Input : r < 88 ? Kind::Const : Kind::Rel;
      uint8_t pool = 0xF;
      if (s.kind == Kind::Temp) {
        if (!temps) continue;
        std::vector<int> candidates;
        for (int t = 0; t < 12; ++t)
          if (written(t) != 0) candidates.push_back(t);
        if (candidates.empty()) continue;
        s.reg = pick(candidates);
        pool = written(s.reg);
      } else if (s.kind == Kind::Input) {
        if (!inputs) continue;
        s.reg = ctx.v ? *ctx.v : static_cast<int>(pick(out_.inputs).reg);
        ctx.v = s.reg;
      } else if (s.kind == Kind::Const) {
        if (!consts) continue;
        if (ctx.c && ctx.c->first) continue;
        if (ctx.c) {
          s.reg = ctx.c->second;
        } else {
          const int which = uni(0, 9);
          s.reg = which == 0 ? indexDef_ : which == 1 ? zeroDef_ : which == 2 ? litDef_ : uni(0, n_ - 1);
        }
        ctx.c = std::pair{false, s.reg};
        s.form = uni(0, 5);
      } else {
        if (!relative || !a0Set_) continue;
        if (ctx.c && !ctx.c->first) continue;
        s.reg = ctx.c ? ctx.c->second : uni(0, n_ - 1);
        ctx.c = std::pair{true, s.reg};
        s.form = uni(0, 4);
      }
      randomSwizzle(s, pool);
      s.neg = chance(0.3);
      return s;
    }
    return std::nullopt;
  }

  static std::string constText(const Src& s) {
    const std::string n = std::to_string(s.reg);
    if (s.kind == Kind::Const) {
      if (s.form == 4) return "c[" + n + "]";
      if (s.form == 5 && s.reg >= 2) return "c" + std::to_string(s.reg / 2) + "[" + std::to_string(s.reg - s.reg / 2) + "]";
      return "c" + n;
    }
    switch (s.form) {
      case 0: return "c[a0.x + " + n + "]";
      case 1: return "c[" + n + " + a0.x]";
      case 2: return "c" + n + "[a0.x]";
      case 3: return "c[a0 + " + n + "]";
      default: return s.reg == 0 ? "c[a0.x]" : "c[a0.x + " + n + "]";
    }
  }

  static std::string text(const Src& s, bool modifiers = true) {
    std::string t = modifiers && s.neg ? "-" : "";
    switch (s.kind) {
      case Kind::Temp: t += "r" + std::to_string(s.reg); break;
      case Kind::Input: t += "v" + std::to_string(s.reg); break;
      default: t += constText(s); break;
    }
    if (modifiers && s.letters > 0) {
      t += ".";
      for (int i = 0; i < s.letters; ++i) t += (s.rgba ? "rgba" : "xyzw")[s.text[static_cast<size_t>(i)]];
    }
    return t;
  }

  Dst destination(MaskRule rule, int forbiddenTemp, bool allowOutput = true) {
    Dst d;
    d.temp = !allowOutput || chance(0.8);
    if (d.temp) {
      do d.reg = uni(0, 11);
      while (d.reg == forbiddenTemp);
      d.name = "r" + std::to_string(d.reg);
    } else {
      const int o = uni(0, 10);
      d.name = o == 0 ? "oPos" : o <= 2 ? "oD" + std::to_string(o - 1) : "oT" + std::to_string(o - 3);
    }
    switch (rule) {
      case MaskRule::Any:
        if (chance(0.4)) break;
        d.mask = static_cast<uint8_t>(uni(1, 15));
        d.explicitMask = true;
        break;
      case MaskRule::FixedXyzw: d.explicitMask = chance(0.5); break;
      case MaskRule::FixedXyz: d.mask = 0x7; d.explicitMask = chance(0.5); break;
      case MaskRule::FixedXy: d.mask = 0x3; d.explicitMask = chance(0.5); break;
      case MaskRule::FrcYorXy: d.mask = chance(0.5) ? 0x2 : 0x3; d.explicitMask = true; break;
    }
    return d;
  }

  static std::string text(const Dst& d) { return d.name + (d.explicitMask ? maskString(d.mask) : ""); }

  void count(Opcode op) {
    ++out_.opcodeCounts[static_cast<size_t>(op)];
    const Opcode o = op;
    out_.opClass = std::max(out_.opClass, opClassOf(static_cast<uint8_t>(op)));
    if (o == Opcode::Sge || o == Opcode::Slt || o == Opcode::Frc || o == Opcode::Expp || o == Opcode::Lit)
      out_.discontinuous = true;
  }

  // The special values: rcp(0), rsq(-0), log(0), lit with power 0 or clamped; output only.
  bool special(std::string& line, uint32_t& cost) {
    Dst d = destination(MaskRule::Any, -1);
    if (d.temp) d.name = "oT" + std::to_string(uni(0, 7));
    d.temp = false;
    Opcode op;
    Src s;
    s.kind = Kind::Const;
    s.form = uni(0, 5);
    if (o_.maxClass < OpClass::Reciprocal) return false;
    if (o_.maxClass == OpClass::Pow && chance(0.3)) {
      op = Opcode::Lit;
      s.reg = litDef_;
    } else {
      const Opcode ops[] = {Opcode::Rcp, Opcode::Rsq, Opcode::Log, Opcode::Logp};
      op = ops[uni(0, o_.maxClass >= OpClass::ExpLog ? 3 : 1)];
      s.reg = zeroDef_;
      s.letters = 1;
      s.text[0] = uni(0, 1);
      s.swz.fill(s.text[0]);
      s.neg = chance(0.3);
    }
    count(op);
    line = std::string(opcodeInfo(op).name) + " " + text(d) + ", " + text(s);
    cost = opcodeInfo(op).slots;
    pending_ = {};
    return true;
  }

  bool addressLoad(std::string& line, uint32_t& cost) {
    Src s;
    const int r = uni(0, 9);
    const RandomInput* index = nullptr;
    for (const RandomInput& in : out_.inputs)
      if (in.indexLike) index = &in;
    if (r < 6 && index) {
      s.kind = Kind::Input;
      s.reg = static_cast<int>(index->reg);
    } else if (r < 9) {
      s.kind = Kind::Const;
      s.reg = indexDef_;
      s.form = uni(0, 5);
    } else {
      s.kind = Kind::Input;
      s.reg = static_cast<int>(pick(out_.inputs).reg);
    }
    randomSwizzle(s, 0xF);
    s.neg = chance(0.3);
    line = "mov a0.x, " + text(s);
    cost = 1;
    a0Set_ = true;
    count(Opcode::Mov);
    pending_ = {};
    return true;
  }

  // One random instruction; false when the choice is refused (magnitudes, missing operands).
  bool instruction(std::string& line, uint32_t& cost) {
    const int r = uni(0, 99);
    if (r < 4) return special(line, cost);
    if (r < 12 && useRelative_) return addressLoad(line, cost);
    const Opcode op = static_cast<Opcode>(uni(0, static_cast<int>(Opcode::Nop)));
    if (opClassOf(static_cast<uint8_t>(op)) > o_.maxClass) return false;
    const OpcodeInfo& info = opcodeInfo(op);
    cost = info.slots;
    if (op == Opcode::Nop) {
      line = "nop";
      pending_ = {};
      count(op);
      return true;
    }
    Ctx ctx;
    std::array<Src, 3> src;
    std::array<Range, 4> res{};
    int forbidden = -1;
    if (info.matrixRows != 0) {
      auto a = source(ctx, true, true, false, false);
      if (!a) return false;
      src[0] = *a;
      if (src[0].kind == Kind::Temp) forbidden = src[0].reg;
      Src m;
      m.kind = useRelative_ && a0Set_ && chance(0.5) ? Kind::Rel : Kind::Const;
      m.reg = uni(0, n_ - info.matrixRows);
      m.form = uni(0, m.kind == Kind::Rel ? 4 : 5);
      src[1] = m;
      for (int row = 0; row < info.matrixRows; ++row) {
        double hi = 0.0;
        for (int j = 0; j < info.matrixColumns; ++j) {
          Range rr = m.kind == Kind::Rel ? relRange_ : constRange(m.reg + row, j);
          hi += rangeOf(src[0], j).hi * rr.hi;
        }
        res[static_cast<size_t>(row)] = {hi, 0.0};
      }
    } else {
      const bool fresh = op == Opcode::Exp || op == Opcode::Expp || op == Opcode::Lit;
      for (int i = 0; i < info.sourceCount; ++i) {
        // exp/expp/lit read loaded values most of the time (bounded, exact floor/> 0 tests).
        auto s = source(ctx, !fresh || chance(0.3));
        if (!s) return false;
        src[static_cast<size_t>(i)] = *s;
      }
      if (!result(op, src, res)) return false;
    }
    Dst d = destination(info.maskRule, forbidden);
    for (int lane = 0; lane < 4; ++lane) {
      if (!(d.mask & (1u << lane))) continue;
      const Range& x = res[static_cast<size_t>(lane)];
      if (!(x.hi <= kMagnitudeCap) || !std::isfinite(x.lo)) return false;
    }
    line = std::string(info.name) + " " + text(d);
    for (int i = 0; i < info.sourceCount; ++i)
      line += ", " + text(src[static_cast<size_t>(i)], !(info.matrixRows != 0 && i == 1));
    count(op);
    pending_ = {d, res};
    return true;
  }

  bool result(Opcode op, const std::array<Src, 3>& s, std::array<Range, 4>& res) {
    auto a = [&](int lane) { return rangeOf(s[0], lane); };
    auto b = [&](int lane) { return rangeOf(s[1], lane); };
    auto c = [&](int lane) { return rangeOf(s[2], lane); };
    auto all = [&](Range r) { res.fill(r); };
    switch (op) {
      case Opcode::Add:
      case Opcode::Sub:
        for (int l = 0; l < 4; ++l) res[static_cast<size_t>(l)] = {a(l).hi + b(l).hi, 0.0};
        return true;
      case Opcode::Mul:
        for (int l = 0; l < 4; ++l) res[static_cast<size_t>(l)] = {a(l).hi * b(l).hi, a(l).lo * b(l).lo};
        return true;
      case Opcode::Mad:
        for (int l = 0; l < 4; ++l) res[static_cast<size_t>(l)] = {a(l).hi * b(l).hi + c(l).hi, 0.0};
        return true;
      case Opcode::Min:
      case Opcode::Max:
        for (int l = 0; l < 4; ++l)
          res[static_cast<size_t>(l)] = {std::max(a(l).hi, b(l).hi), std::min(a(l).lo, b(l).lo)};
        return true;
      case Opcode::Mov:
        for (int l = 0; l < 4; ++l) res[static_cast<size_t>(l)] = a(l);
        return true;
      case Opcode::Dp3:
      case Opcode::Dp4: {
        double hi = 0.0;
        for (int l = 0; l < (op == Opcode::Dp3 ? 3 : 4); ++l) hi += a(l).hi * b(l).hi;
        all({hi, 0.0});
        return true;
      }
      case Opcode::Sge:
      case Opcode::Slt:
      case Opcode::Frc: all({1.0, 0.0}); return true;
      case Opcode::Rcp:
        if (!(a(0).lo > 1e-3)) return false;
        all({1.0 / a(0).lo, 1.0 / a(0).hi});
        return true;
      case Opcode::Rsq:
        if (!(a(0).lo > 1e-3)) return false;
        all({1.0 / std::sqrt(a(0).lo), 1.0 / std::sqrt(a(0).hi)});
        return true;
      case Opcode::Log:
      case Opcode::Logp:
        if (!(a(0).lo > 1e-3)) return false;
        all({std::max(std::abs(std::log2(a(0).lo)), std::abs(std::log2(a(0).hi))), 0.0});
        return true;
      case Opcode::Exp:
        if (!(a(0).hi <= 4.0)) return false;
        all({std::exp2(a(0).hi), std::exp2(-a(0).hi)});
        return true;
      case Opcode::Expp:
        if (!(a(0).hi <= 4.0)) return false;
        res = {Range{std::exp2(a(0).hi), std::exp2(-a(0).hi - 1.0)}, Range{1.0, 0.0},
               Range{std::exp2(a(0).hi), std::exp2(-a(0).hi)}, Range{1.0, 1.0}};
        return true;
      case Opcode::Lit: {
        const Range y = a(1), w = a(3);
        if (!(y.lo >= 1.0 / 16.0) || !(w.hi <= 4.0)) return false;
        const double base = std::max({y.hi, 1.0 / y.lo, 1.0});
        res = {Range{1.0, 1.0}, Range{a(0).hi, 0.0}, Range{std::pow(base, w.hi), 0.0}, Range{1.0, 1.0}};
        return true;
      }
      case Opcode::Dst:
        res = {Range{1.0, 1.0}, Range{a(1).hi * b(1).hi, a(1).lo * b(1).lo}, a(2), b(3)};
        return true;
      default: return false;
    }
  }

  void commit() {
    if (!pending_.dst || !pending_.dst->temp) return;
    for (int lane = 0; lane < 4; ++lane)
      if (pending_.dst->mask & (1u << lane))
        temps_[static_cast<size_t>(pending_.dst->reg)][static_cast<size_t>(lane)] = {true, pending_.res[static_cast<size_t>(lane)]};
    pending_ = {};
  }

  std::string finalMoves() {
    std::vector<std::string> outputs = {"oPos", "oD0", "oD1"};
    for (int t = 0; t < 8; ++t) outputs.push_back("oT" + std::to_string(t));
    std::shuffle(outputs.begin(), outputs.end(), rng_);
    // Outputs the body wrote go last, so that its direct output writes mostly survive.
    std::stable_partition(outputs.begin(), outputs.end(),
                          [&](const std::string& o) { return body_.find(" " + o) == std::string::npos; });
    std::vector<int> temps;
    for (int t = 0; t < 12; ++t)
      if (written(t)) temps.push_back(t);
    std::shuffle(temps.begin(), temps.end(), rng_);
    std::string s;
    bool pos = false;
    size_t next = 0;
    for (int t : temps) {
      if (next == outputs.size()) break;
      const uint8_t m = written(t);
      const std::string& o = outputs[next++];
      pos = pos || o == "oPos";
      s += "mov " + o + (m == 0xF ? "" : maskString(m)) + ", r" + std::to_string(t) + "\n";
    }
    if (!pos) s += "mov oPos, v" + std::to_string(out_.inputs.front().reg) + "\n";
    if (!temps.empty() && chance(0.5)) {
      const int t = pick(temps);
      const uint8_t m = written(t);
      int c = 0;
      while (!(m & (1u << c))) ++c;
      s += std::string(chance(0.5) ? "mov oFog, r" : "mov oPts, r") + std::to_string(t) + "." + "xyzw"[c] + "\n";
    }
    return s;
  }

  struct Pending {
    std::optional<Dst> dst;
    std::array<Range, 4> res{};
  };

  std::mt19937& rng_;
  const GeneratorOptions& o_;
  RandomProgram out_;
  std::string header_;
  std::string body_;
  int n_ = 96;
  bool useRelative_ = false;
  bool a0Set_ = false;
  int indexDef_ = 0, zeroDef_ = 0, litDef_ = 0;
  std::vector<std::optional<std::array<float, 4>>> defs_;
  Range relRange_;
  std::array<std::array<Comp, 4>, 12> temps_{};
  Pending pending_;
};

}  // namespace

RandomProgram generateProgram(std::mt19937& rng, const GeneratorOptions& options) {
  return Generator(rng, options).run();
}

}  // namespace vs11::testing
