// skinview shader run: evaluates a vs_1_1 program for one vertex (or one per --cases entry)
// on the CPU interpreter or on the GPU (the SPIR-V translation through VertexCapture) and
// prints the outputs as JSON.
#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <map>
#include <optional>
#include <span>

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include "app/exit_codes.hpp"
#include "app/shader_common.hpp"
#include "engine/render/vertex_capture.hpp"
#include "engine/util/text_file.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/interpreter.hpp"
#include "vs11/spirv_backend.hpp"

namespace skinview::app {
namespace {

using Registers = std::map<uint32_t, vs11::Vec4>;  // register number -> value

struct Case {
  Registers constants;
  Registers inputs;
};

using Layout = std::array<vs11::Vec4, vs11::kCaptureVec4sPerVertex>;

std::string trim(std::string_view s) {
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.front()))) s.remove_prefix(1);
  while (!s.empty() && std::isspace(static_cast<unsigned char>(s.back()))) s.remove_suffix(1);
  return std::string(s);
}

std::optional<float> parseNumber(const std::string& text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  char* end = nullptr;
  const float v = std::strtof(t.c_str(), &end);
  if (end != t.c_str() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

// "c12" / "v3": the number when `name` is `prefix` followed by decimal digits.
std::optional<uint32_t> registerNumber(const std::string& name, char prefix) {
  if (name.size() < 2 || name.size() > 7 || std::tolower(static_cast<unsigned char>(name[0])) != prefix)
    return std::nullopt;
  uint32_t n = 0;
  for (size_t i = 1; i < name.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(name[i]))) return std::nullopt;
    n = n * 10 + static_cast<uint32_t>(name[i] - '0');
  }
  return n;
}

// The range check of a register name; empty when valid.
std::string rangeError(char prefix, uint32_t n, uint32_t constantCount) {
  if (prefix == 'c' && n >= constantCount)
    return fmt::format("c{} is out of range: the constant file is c0..c{} (--constants {})", n, constantCount - 1,
                       constantCount);
  if (prefix == 'v' && n >= vs11::kInputRegisters)
    return fmt::format("v{} is out of range: the input registers are v0..v{}", n, vs11::kInputRegisters - 1);
  return {};
}

// One --const / --input value: "cN=x,y,z,w" / "vN=x,y,z,w".
Result<std::pair<uint32_t, vs11::Vec4>> parseAssignment(const std::string& option, char prefix, const std::string& text,
                                                        uint32_t constantCount) {
  const std::string form = fmt::format("expected {}N=x,y,z,w (four numbers)", prefix);
  const size_t eq = text.find('=');
  if (eq == std::string::npos) return Error{fmt::format("{} '{}': {}", option, text, form)};
  std::optional<uint32_t> reg = registerNumber(trim(std::string_view(text).substr(0, eq)), prefix);
  if (!reg) return Error{fmt::format("{} '{}': {}", option, text, form)};
  if (std::string range = rangeError(prefix, *reg, constantCount); !range.empty())
    return Error{fmt::format("{} '{}': {}", option, text, range)};
  std::vector<std::string> parts;
  std::string rest = text.substr(eq + 1);
  for (size_t start = 0;;) {
    const size_t comma = rest.find(',', start);
    parts.push_back(rest.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  if (parts.size() != 4) return Error{fmt::format("{} '{}': {}", option, text, form)};
  vs11::Vec4 v;
  for (unsigned i = 0; i < 4; ++i) {
    std::optional<float> x = parseNumber(parts[i]);
    if (!x) return Error{fmt::format("{} '{}': '{}' is not a finite number; {}", option, text, parts[i], form)};
    v[i] = *x;
  }
  return std::pair{*reg, v};
}

Result<Registers> parseAssignments(const std::string& option, char prefix, const std::vector<std::string>& texts,
                                   uint32_t constantCount) {
  Registers out;
  for (const std::string& t : texts) {
    auto parsed = parseAssignment(option, prefix, t, constantCount);
    if (!parsed) return Error{parsed.error()};
    if (!out.emplace(parsed->first, parsed->second).second)
      return Error{fmt::format("{} '{}': {}{} is given twice", option, t, prefix, parsed->first)};
  }
  return out;
}

// The "const" or "input" member of a case: {"c4": [1, 2, 3, 4], ...}.
Result<void> parseCaseRegisters(const nlohmann::json& j, const std::string& path, char prefix,
                                uint32_t constantCount, Registers& out) {
  if (!j.is_object())
    return Error{fmt::format("{}: expected an object like {{\"{}0\": [x, y, z, w]}}", path, prefix)};
  for (const auto& [key, value] : j.items()) {
    const std::string at = path + "/" + key;
    std::optional<uint32_t> reg = registerNumber(key, prefix);
    if (!reg) return Error{fmt::format("{}: '{}' is not a register name like {}0", at, key, prefix)};
    if (std::string range = rangeError(prefix, *reg, constantCount); !range.empty())
      return Error{fmt::format("{}: {}", at, range)};
    if (!value.is_array() || value.size() != 4)
      return Error{fmt::format("{}: expected an array of four numbers", at)};
    vs11::Vec4 v;
    for (unsigned i = 0; i < 4; ++i) {
      const nlohmann::json& x = value[i];
      if (!x.is_number()) return Error{fmt::format("{}/{}: expected a number", at, i)};
      // Range-checked as a double first: a double -> float conversion out of
      // float's range is undefined behaviour, not infinity.
      const double d = x.get<double>();
      if (!std::isfinite(d) || std::fabs(d) > double(std::numeric_limits<float>::max()))
        return Error{fmt::format("{}/{}: the number does not fit a float", at, i)};
      v[i] = static_cast<float>(d);
    }
    out[*reg] = v;
  }
  return Result<void>{};
}

// --cases FILE: [{"const": {...}, "input": {...}}, ...]; each case starts from the
// --const / --input values. Messages start with the file name and the JSON pointer.
Result<std::vector<Case>> loadCases(const std::string& file, const Case& base, uint32_t constantCount) {
  Result<std::string> text = readFileBounded(file, kMaxShaderCasesFileBytes, "--cases files");
  if (!text) return Error{fmt::format("--cases {}", text.error())};
  nlohmann::json doc;
  try {
    doc = nlohmann::json::parse(*text);
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number no double holds ("1e400").
    return Error{fmt::format("--cases {}: not valid JSON: {}", file, e.what())};
  }
  if (!doc.is_array())
    return Error{fmt::format("--cases {}: (root): expected an array of cases like "
                             "[{{\"const\": {{\"c4\": [1, 2, 3, 4]}}, \"input\": {{\"v0\": [0, 0, 0, 1]}}}}]",
                             file)};
  std::vector<Case> cases;
  for (size_t i = 0; i < doc.size(); ++i) {
    const std::string path = "/" + std::to_string(i);
    const nlohmann::json& c = doc[i];
    if (!c.is_object())
      return Error{fmt::format("--cases {}: {}: expected an object with \"const\" and/or \"input\"", file, path)};
    Case parsed = base;
    for (const auto& [key, value] : c.items()) {
      Result<void> ok = Result<void>{};
      if (key == "const") {
        ok = parseCaseRegisters(value, path + "/const", 'c', constantCount, parsed.constants);
      } else if (key == "input") {
        ok = parseCaseRegisters(value, path + "/input", 'v', constantCount, parsed.inputs);
      } else {
        ok = Error{fmt::format("{}/{}: unknown member (a case has \"const\" and \"input\")", path, key)};
      }
      if (!ok) return Error{fmt::format("--cases {}: {}", file, ok.error())};
    }
    cases.push_back(std::move(parsed));
  }
  return cases;
}

std::vector<vs11::Vec4> constantFile(const Case& c, uint32_t count) {
  std::vector<vs11::Vec4> constants(count, vs11::Vec4{0, 0, 0, 0});
  for (const auto& [reg, v] : c.constants) constants[reg] = v;
  return constants;
}

std::array<vs11::Vec4, vs11::kInputRegisters> inputFile(const Case& c) {
  std::array<vs11::Vec4, vs11::kInputRegisters> inputs;
  inputs.fill(vs11::Vec4{0, 0, 0, 1});
  for (const auto& [reg, v] : c.inputs) inputs[reg] = v;
  return inputs;
}

std::vector<Layout> runOnCpu(const vs11::Program& program, const std::vector<Case>& cases) {
  std::vector<Layout> results;
  for (const Case& c : cases) {
    const std::vector<vs11::Vec4> constants = constantFile(c, program.constantCount);
    const auto inputs = inputFile(c);
    results.push_back(vs11::captureLayout(vs11::runVertex(program, {inputs, constants})));
  }
  return results;
}

// The cases grouped by identical constant files (compared bit for bit): one
// captureVertices call (one submission) per group, one vertex per case.
Result<std::vector<Layout>> runOnGpu(const gpu::Device& device, const CompiledShader& shader,
                                     const std::vector<Case>& cases) {
  const vs11::Program& program = shader.result.program;
  vs11::GlslOptions glsl;
  glsl.inputs = shader.bindings;
  glsl.constantBinding = 0;
  glsl.captureBinding = 1;
  vs11::SpirvResult spirv = vs11::emitSpirv(program, glsl);
  if (!spirv.ok()) return Error{spirv.error};

  std::map<std::vector<uint32_t>, std::vector<size_t>> groups;
  for (size_t i = 0; i < cases.size(); ++i) {
    std::vector<uint32_t> key;
    for (const auto& [reg, v] : cases[i].constants) {
      if (std::bit_cast<uint32_t>(v.x) == 0 && std::bit_cast<uint32_t>(v.y) == 0 &&
          std::bit_cast<uint32_t>(v.z) == 0 && std::bit_cast<uint32_t>(v.w) == 0)
        continue;  // the same as an unset register
      key.insert(key.end(), {reg, std::bit_cast<uint32_t>(v.x), std::bit_cast<uint32_t>(v.y),
                             std::bit_cast<uint32_t>(v.z), std::bit_cast<uint32_t>(v.w)});
    }
    groups[key].push_back(i);
  }

  std::vector<Layout> results(cases.size());
  for (const auto& [key, members] : groups) {
    const uint32_t count = static_cast<uint32_t>(members.size());
    std::vector<glm::vec4> constants;
    for (const vs11::Vec4& c : constantFile(cases[members.front()], program.constantCount))
      constants.emplace_back(c.x, c.y, c.z, c.w);
    std::vector<std::vector<vs11::Vec4>> streams;
    std::vector<uint32_t> locations;
    for (uint32_t r = 0; r < vs11::kInputRegisters; ++r) {
      if (!shader.bindings[r].used || !shader.bindings[r].location) continue;
      std::vector<vs11::Vec4>& stream = streams.emplace_back();
      for (size_t m : members) stream.push_back(inputFile(cases[m])[r]);
      locations.push_back(*shader.bindings[r].location);
    }
    render::VertexCaptureJob job;
    for (size_t s = 0; s < streams.size(); ++s)
      job.attributes.push_back(
          {locations[s], VK_FORMAT_R32G32B32A32_SFLOAT, 16, std::as_bytes(std::span<const vs11::Vec4>(streams[s]))});
    job.vertexSpirv = spirv.words;
    job.constants = constants;
    job.constantBinding = 0;
    job.captureBinding = 1;
    job.vertexCount = count;
    job.vec4sPerVertex = vs11::kCaptureVec4sPerVertex;
    Result<std::vector<glm::vec4>> captured = render::captureVertices(device, job);
    if (!captured) return Error{captured.error()};
    for (uint32_t v = 0; v < count; ++v) {
      for (uint32_t slot = 0; slot < vs11::kCaptureVec4sPerVertex; ++slot) {
        const glm::vec4& g = (*captured)[size_t{v} * vs11::kCaptureVec4sPerVertex + slot];
        results[members[v]][slot] = {g.x, g.y, g.z, g.w};
      }
    }
  }
  return results;
}

// OutputBit set of the registers the program writes (vs_1_1 has no flow control).
uint32_t writtenOutputs(const vs11::Program& program) {
  uint32_t written = 0;
  for (const vs11::Instruction& ins : program.instructions) {
    const vs11::DestOperand& d = ins.dst;
    switch (d.file) {
      case vs11::RegisterFile::OutPos: written |= vs11::kWrotePos; break;
      case vs11::RegisterFile::OutColor: written |= d.index == 0 ? vs11::kWroteD0 : vs11::kWroteD1; break;
      case vs11::RegisterFile::OutTexcoord:
        if (d.index >= 0 && d.index < static_cast<int32_t>(vs11::kTexcoordOutputs))
          written |= vs11::kWroteT0 << d.index;
        break;
      case vs11::RegisterFile::OutFog: written |= vs11::kWroteFog; break;
      case vs11::RegisterFile::OutPointSize: written |= vs11::kWrotePts; break;
      default: break;
    }
  }
  return written;
}

// %.9g reads back as the same float; a non-finite value (not JSON) prints as null.
std::string number(float v) {
  if (!std::isfinite(v)) return "null";
  return fmt::format("{:.9g}", static_cast<double>(v));
}

std::string vec(const vs11::Vec4& v) {
  return fmt::format("[{},{},{},{}]", number(v.x), number(v.y), number(v.z), number(v.w));
}

// oD0 and oD1 as the rasterizer receives them: each component clamped to
// [0, 1] (a NaN stays NaN, printed as null).
vs11::Vec4 saturated(const vs11::Vec4& v) {
  auto s = [](float x) { return std::isnan(x) ? x : std::clamp(x, 0.0f, 1.0f); };
  return {s(v.x), s(v.y), s(v.z), s(v.w)};
}

std::string toJson(const Layout& l, uint32_t written, bool raw) {
  std::string s = "{";
  auto add = [&s](const std::string& name, const std::string& value) {
    s += (s.size() > 1 ? ",\"" : "\"") + name + "\":" + value;
  };
  add("colors", raw ? "\"raw\"" : "\"saturated\"");
  if (written & vs11::kWrotePos) add("oPos", vec(l[0]));
  add("oD0", vec(raw ? l[1] : saturated(l[1])));
  add("oD1", vec(raw ? l[2] : saturated(l[2])));
  for (uint32_t n = 0; n < vs11::kTexcoordOutputs; ++n)
    if (written & (vs11::kWroteT0 << n)) add(fmt::format("oT{}", n), vec(l[3 + n]));
  if (written & vs11::kWroteFog) add("oFog", number(l[11].x));
  if (written & vs11::kWrotePts) add("oPts", number(l[11].y));
  return s + "}";
}

}  // namespace

void addRunOptions(CLI::App* run, ShaderArgs& a) {
  run->add_option("--backend", a.backend, "cpu: the vs11 interpreter; gpu: the SPIR-V translation on Vulkan")
      ->check(CLI::IsMember({"cpu", "gpu"}))
      ->capture_default_str();
  run->add_option("--const", a.consts, "Constant cN=x,y,z,w (repeatable; unset constants are 0,0,0,0)")
      ->allow_extra_args(false);
  run->add_option("--input", a.inputs, "Input vN=x,y,z,w (repeatable; unset inputs are 0,0,0,1)")
      ->allow_extra_args(false);
  run->add_flag("--raw", a.raw, "Print oD0 and oD1 as the registers hold them, not saturated");
  run->add_option("--cases", a.cases,
                  "JSON file [{\"const\":{\"c4\":[1,2,3,4]},\"input\":{\"v0\":[0,0,0,1]}}, ...]: prints an array, "
                  "one object per case; each case starts from the --const/--input values");
  run->footer(
      "Prints one JSON object with every output register the program writes, plus oD0 and oD1 always\n"
      "(unwritten ones at their defaults), saturated to [0, 1] as the rasterizer receives them (\"colors\":\n"
      "\"saturated\"; --raw: the register values, \"colors\": \"raw\"); oFog and oPts as numbers. Numbers are %.9g (they read back as\n"
      "the same float); a non-finite result prints as null.\n"
      "gpu with --cases: the cases are grouped by identical constants (compared bit for bit); each group\n"
      "is one GPU submission with one vertex per case, so cases sharing their constants run in one\n"
      "submission. Needs the device feature vertexPipelineStoresAndAtomics.");
}

Outcome runShader(const ShaderArgs& a, const GlobalOptions& global) {
  Case base;
  Result<Registers> constants = parseAssignments("--const", 'c', a.consts, a.constantCount);
  Result<Registers> inputs = parseAssignments("--input", 'v', a.inputs, a.constantCount);
  if (!constants || !inputs) {
    return Outcome::usage(!constants ? constants.error() : inputs.error());
  }
  base.constants = std::move(*constants);
  base.inputs = std::move(*inputs);
  Result<CompiledShader> shader = compileShader(a, a.overrides);
  if (!shader) return Outcome::failure(shader.error());
  const vs11::Program& program = shader->result.program;
  // The declaration's constants first; --const values win over them.
  for (const vs11::DeclaredConstant& c : shader->declaredConstants) {
    base.constants.emplace(c.reg, vs11::Vec4{c.value[0], c.value[1], c.value[2], c.value[3]});
  }

  std::vector<Case> cases{base};
  if (!a.cases.empty()) {
    Result<std::vector<Case>> loaded = loadCases(a.cases, base, program.constantCount);
    if (!loaded) {
      return Outcome::failure(loaded.error());
    }
    cases = std::move(*loaded);
  }

  std::vector<Layout> results;
  std::optional<gpu::GpuContext> context;
  if (a.backend == "gpu" && !cases.empty()) {
    gpu::FeatureRequirements features;
    features.vertexPipelineStoresAndAtomics = true;  // the capture buffer
    Result<gpu::GpuContext> opened = openGpu(global, features);
    if (!opened) return Outcome::failure(opened.error());
    context.emplace(std::move(opened).value());
    Result<std::vector<Layout>> gpuResults = runOnGpu(context->device, *shader, cases);
    if (!gpuResults) {
      return finish(*context, Outcome::failure(fmt::format("{}: {}", a.file, gpuResults.error())));
    }
    results = std::move(*gpuResults);
  } else {
    results = runOnCpu(program, cases);
  }

  const uint32_t written = writtenOutputs(program);
  if (a.cases.empty()) {
    fmt::print("{}\n", toJson(results.front(), written, a.raw));
  } else {
    std::string out = "[";
    for (size_t i = 0; i < results.size(); ++i) out += (i ? ",\n " : "\n ") + toJson(results[i], written, a.raw);
    fmt::print("{}\n", out + (results.empty() ? "]" : "\n]"));
  }
  return context ? finish(*context, kExitOk) : Outcome(kExitOk);
}

}  // namespace skinview::app
