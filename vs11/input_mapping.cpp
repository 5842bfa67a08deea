#include "vs11/input_mapping.hpp"

#include <cctype>
#include <charconv>

namespace vs11 {

namespace {
constexpr std::array<std::string_view, 14> kUsageNames = {
    "position", "blendweight", "blendindices", "normal", "psize", "texcoord", "tangent",
    "binormal", "tessfactor", "positiont", "color", "fog", "depth", "sample"};

struct TableRow {
  InputUsage usage;
  uint32_t index;
  uint32_t location;
};
using U = InputUsage;
constexpr std::array<TableRow, 30> kLocations = {{
    {U::Position, 0, 0}, {U::BlendWeight, 0, 1}, {U::BlendIndices, 0, 2}, {U::Normal, 0, 3},
    {U::PSize, 0, 4}, {U::Color, 0, 5}, {U::Color, 1, 6}, {U::TexCoord, 0, 7},
    {U::TexCoord, 1, 8}, {U::TexCoord, 2, 9}, {U::TexCoord, 3, 10}, {U::TexCoord, 4, 11},
    {U::TexCoord, 5, 12}, {U::TexCoord, 6, 13}, {U::TexCoord, 7, 14}, {U::Position, 1, 15},
    {U::Normal, 1, 16}, {U::Tangent, 0, 17}, {U::Binormal, 0, 18}, {U::TessFactor, 0, 19},
    {U::PositionT, 0, 20}, {U::Fog, 0, 21}, {U::Depth, 0, 22}, {U::Sample, 0, 23},
    {U::BlendWeight, 1, 24}, {U::BlendIndices, 1, 25}, {U::Color, 2, 26}, {U::Color, 3, 27},
    {U::Tangent, 1, 28}, {U::Binormal, 1, 29},
}};

std::string lower(std::string_view s) {
  std::string r(s);
  for (auto& c : r) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return r;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front())) != 0) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back())) != 0) s.remove_suffix(1);
  return s;
}

std::optional<uint32_t> parseSmall(std::string_view s) {
  uint32_t v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || s.empty()) return std::nullopt;
  return v;
}
}  // namespace

std::optional<InputUsage> findUsage(std::string_view name) {
  std::string l = lower(name);
  for (std::size_t i = 0; i < kUsageNames.size(); ++i)
    if (kUsageNames[i] == l) return static_cast<InputUsage>(i);
  return std::nullopt;
}

std::string_view usageName(InputUsage u) { return kUsageNames[static_cast<std::size_t>(u)]; }

std::optional<uint32_t> attributeLocation(InputUsage usage, uint32_t usageIndex) {
  for (const auto& row : kLocations)
    if (row.usage == usage && row.index == usageIndex) return row.location;
  return std::nullopt;
}

InputSemantic dx8ConventionSemantic(uint32_t reg) {
  switch (reg) {
    case 0: return {U::Position, 0};
    case 1: return {U::BlendWeight, 0};
    case 2: return {U::BlendIndices, 0};
    case 3: return {U::Normal, 0};
    case 4: return {U::PSize, 0};
    case 5: return {U::Color, 0};
    case 6: return {U::Color, 1};
    case 15: return {U::Position, 1};
    default: return {U::TexCoord, reg - 7};  // v7..v14
  }
}

InputOverrideParse parseInputOverrides(std::string_view text) {
  InputOverrideParse r;
  std::array<bool, kInputRegisters> seen{};
  while (!trim(text).empty()) {
    std::size_t comma = text.find(',');
    std::string_view item = trim(text.substr(0, comma));
    text = comma == std::string_view::npos ? std::string_view() : text.substr(comma + 1);
    std::size_t eq = item.find('=');
    if (eq == std::string_view::npos) {
      r.error = "expected vN=usage[index], got '" + std::string(item) + "'";
      return r;
    }
    std::string reg = lower(trim(item.substr(0, eq)));
    std::string sem = lower(trim(item.substr(eq + 1)));
    auto regNo = reg.size() > 1 && reg[0] == 'v' ? parseSmall(std::string_view(reg).substr(1)) : std::nullopt;
    if (!regNo || *regNo >= kInputRegisters) {
      r.error = "'" + reg + "' is not an input register v0..v15";
      return r;
    }
    std::size_t digits = sem.find_first_of("0123456789");
    auto usage = findUsage(std::string_view(sem).substr(0, digits));
    uint32_t index = 0;
    if (digits != std::string::npos) {
      auto idx = parseSmall(std::string_view(sem).substr(digits));
      if (!idx || *idx > kMaxUsageIndex) usage.reset();
      else index = *idx;
    }
    if (!usage) {
      r.error = "unknown input usage '" + sem + "'";
      return r;
    }
    if (seen[*regNo]) {
      r.error = "v" + std::to_string(*regNo) + " is mapped twice";
      return r;
    }
    seen[*regNo] = true;
    r.overrides.push_back({*regNo, {*usage, index}});
  }
  return r;
}

namespace {
void markReads(const Program& p, std::array<bool, kInputRegisters>& read) {
  for (const auto& ins : p.instructions)
    for (uint8_t s = 0; s < ins.sourceCount; ++s) {
      const auto& op = ins.src[s];
      if (op.file == RegisterFile::Input && op.index >= 0 && op.index < static_cast<int32_t>(kInputRegisters))
        read[static_cast<std::size_t>(op.index)] = true;
    }
}
}  // namespace

std::array<InputBinding, kInputRegisters> resolveInputBindings(const Program& program,
                                                               const std::vector<InputOverride>& overrides) {
  std::array<InputBinding, kInputRegisters> b{};
  if (program.dialect == Dialect::Dx8 && program.declarations.empty()) {
    std::array<bool, kInputRegisters> read{};
    markReads(program, read);
    for (uint32_t r = 0; r < kInputRegisters; ++r)
      if (read[r]) b[r] = {true, dx8ConventionSemantic(r), std::nullopt};
  } else {
    for (const auto& d : program.declarations)
      if (d.reg >= 0 && d.reg < static_cast<int32_t>(kInputRegisters))
        b[static_cast<std::size_t>(d.reg)] = {true, {d.usage, d.usageIndex}, std::nullopt};
  }
  for (const auto& o : overrides)
    if (o.reg < kInputRegisters) b[o.reg] = {true, o.semantic, std::nullopt};
  for (auto& x : b)
    if (x.used) x.location = attributeLocation(x.semantic.usage, x.semantic.usageIndex);
  return b;
}

}  // namespace vs11
