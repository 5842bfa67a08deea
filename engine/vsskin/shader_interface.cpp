#include "engine/vsskin/shader_interface.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <map>
#include <sstream>

#include "engine/util/text_file.hpp"

namespace skinview::vsskin {
namespace {

constexpr uint32_t kMaxConstantRegisters = 256;
constexpr uint32_t kInputRegisters = 16;

std::vector<std::string> words(std::string_view line) {
  std::vector<std::string> out;
  std::istringstream in{std::string(line)};
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

struct LineError {
  std::string message;
};

uint32_t registerNumber(const std::string& word, char file, uint32_t limit) {
  const std::string w = lower(word);
  uint32_t n = 0;
  if (w.size() < 2 || w[0] != file) throw LineError{"'" + word + "' is not a " + std::string(1, file) + " register"};
  auto [end, ec] = std::from_chars(w.data() + 1, w.data() + w.size(), n);
  if (ec != std::errc() || end != w.data() + w.size() || n >= limit) {
    throw LineError{"'" + word + "' is not a " + std::string(1, file) + " register (" + std::string(1, file) + "0.." +
                    std::string(1, file) + std::to_string(limit - 1) + ")"};
  }
  return n;
}

uint32_t constantRegister(const std::string& w) { return registerNumber(w, 'c', kMaxConstantRegisters); }
uint32_t inputRegister(const std::string& w) { return registerNumber(w, 'v', kInputRegisters); }

float number(const std::string& w) {
  float v = 0.0f;
  auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), v);
  if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(v)) throw LineError{"'" + w + "' is not a number"};
  return v;
}

// "key=value" options after the positional words.
std::map<std::string, std::string> options(const std::vector<std::string>& w, size_t from,
                                           std::initializer_list<const char*> allowed) {
  std::map<std::string, std::string> out;
  for (size_t i = from; i < w.size(); ++i) {
    const size_t eq = w[i].find('=');
    if (eq == std::string::npos) throw LineError{"unexpected '" + w[i] + "' (options are key=value)"};
    const std::string key = lower(w[i].substr(0, eq));
    if (std::find_if(allowed.begin(), allowed.end(), [&](const char* a) { return key == a; }) == allowed.end()) {
      std::string list;
      for (const char* a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
      throw LineError{"unknown option '" + key + "' (allowed: " + list + ")"};
    }
    out[key] = lower(w[i].substr(eq + 1));
  }
  return out;
}

void expectCount(const std::vector<std::string>& w, size_t min, size_t max, const char* usage) {
  if (w.size() < min || w.size() > max) throw LineError{std::string("expected: ") + usage};
}

struct Seen {
  bool indices = false, palette = false, transform = false, influences = false, position = false;
  std::optional<IndexFormat> indices2Format;  // when 'input indices2' names one
};

IndexFormat indexFormat(const std::string& word) {
  const std::string f = lower(word);
  if (f == "d3dcolor") return IndexFormat::D3DColor;
  if (f == "ubyte4") return IndexFormat::UByte4;
  if (f == "float") return IndexFormat::Float;
  throw LineError{"index format '" + word + "' is not d3dcolor, ubyte4 or float"};
}

void applyLine(const std::vector<std::string>& w, ShaderInterface& s, Seen& seen) {
  const std::string key = lower(w[0]);
  if (key == "input") {
    expectCount(w, 3, 5,
                "input position|weights|indices|weights2|indices2|normal|texcoord vN [d3dcolor|ubyte4|float] "
                "[premultiplied]");
    const std::string what = lower(w[1]);
    const uint32_t reg = inputRegister(w[2]);
    if (what == "indices") {
      s.indicesInput = reg;
      seen.indices = true;
      if (w.size() >= 4) s.indexFormat = indexFormat(w[3]);
      if (w.size() == 5) {
        if (lower(w[4]) != "premultiplied") throw LineError{"unexpected '" + w[4] + "' (only 'premultiplied')"};
        if (s.indexFormat != IndexFormat::Float) throw LineError{"only float indices can be premultiplied"};
        s.indicesPremultiplied = true;
      }
      return;
    }
    if (what == "indices2") {
      // The second register's format is the first's (one vertex declaration
      // type for both); naming it is allowed, a different one is not.
      if (w.size() > 4) throw LineError{"unexpected '" + w[4] + "' (indices2 takes the first indices' options)"};
      s.indicesInput2 = reg;
      if (w.size() == 4) seen.indices2Format = indexFormat(w[3]);
      return;
    }
    if (w.size() != 3) throw LineError{"unexpected '" + w[3] + "' after the register"};
    if (what == "position") {
      s.positionInput = reg;
      seen.position = true;
    } else if (what == "weights") {
      s.weightsInput = reg;
    } else if (what == "weights2") {
      s.weightsInput2 = reg;
    } else if (what == "normal") {
      s.normalInput = reg;
    } else if (what == "texcoord") {
      s.texcoordInput = reg;
    } else {
      throw LineError{"unknown input '" + w[1] + "' (position, weights, indices, weights2, indices2, normal, texcoord)"};
    }
  } else if (key == "influences") {
    expectCount(w, 2, 2, "influences 1..8");
    const float n = number(w[1]);
    if (n < 1.0f || n > static_cast<float>(kMaxShaderInfluences) || n != std::floor(n)) {
      throw LineError{"influences must be a whole number from 1 to " + std::to_string(kMaxShaderInfluences)};
    }
    s.influences = static_cast<uint32_t>(n);
    seen.influences = true;
  } else if (key == "palette") {
    expectCount(w, 2, 4, "palette cN [rows=3|4] [space=world|view]");
    s.paletteFirst = constantRegister(w[1]);
    for (const auto& [k, v] : options(w, 2, {"rows", "space"})) {
      if (k == "rows") {
        if (v != "3" && v != "4") throw LineError{"rows must be 3 or 4"};
        s.registersPerBone = v == "3" ? 3 : 4;
      } else {
        if (v != "world" && v != "view" && v != "world-view") throw LineError{"space must be world or view"};
        s.paletteSpace = v == "world" ? PaletteSpace::World : PaletteSpace::View;
      }
    }
    seen.palette = true;
  } else if (key == "viewprojection" || key == "projection") {
    expectCount(w, 2, 3, "viewprojection|projection cN [layout=rows|columns]");
    s.transformFirst = constantRegister(w[1]);
    if (s.transformFirst + 4 > kMaxConstantRegisters) throw LineError{"the matrix needs four registers from " + w[1]};
    for (const auto& [k, v] : options(w, 2, {"layout"})) {
      if (v != "rows" && v != "columns") throw LineError{"layout must be rows or columns"};
      s.transformLayout = v == "rows" ? MatrixLayout::Rows : MatrixLayout::Columns;
    }
    seen.transform = true;
  } else if (key == "light-direction") {
    expectCount(w, 2, 3, "light-direction cN [space=world|view]");
    s.lightDirection = constantRegister(w[1]);
    (void)options(w, 2, {"space"});  // the palette's space decides; accepted for documentation
  } else if (key == "diffuse") {
    expectCount(w, 2, 2, "diffuse cN");
    s.diffuse = constantRegister(w[1]);
  } else if (key == "ambient") {
    expectCount(w, 2, 2, "ambient cN");
    s.ambient = constantRegister(w[1]);
  } else if (key == "literal") {
    expectCount(w, 6, 6, "literal cN x y z w");
    s.literals.push_back({constantRegister(w[1]), {number(w[2]), number(w[3]), number(w[4]), number(w[5])}});
  } else {
    throw LineError{"unknown entry '" + w[0] +
                    "' (input, influences, palette, viewprojection, projection, light-direction, diffuse, ambient, literal)"};
  }
}

Result<void> checkComplete(const ShaderInterface& s, const Seen& seen) {
  if (!seen.position) return makeError("no 'input position' entry");
  if (!seen.indices) return makeError("no 'input indices' entry");
  if (!seen.palette) return makeError("no 'palette' entry");
  if (!seen.transform) return makeError("no 'viewprojection' (or 'projection') entry");
  if (!seen.influences) return makeError("no 'influences' entry");
  if (s.influences > 1 && !s.weightsInput) return makeError("influences > 1 needs an 'input weights' entry");
  if (s.influences > 4 && !s.indicesInput2) return makeError("influences > 4 needs an 'input indices2' entry");
  if (s.influences > 5 && !s.weightsInput2) return makeError("influences > 5 needs an 'input weights2' entry");
  if (s.indicesInput2 && s.influences <= 4) return makeError("'input indices2' is for influences 5 to 8");
  if (s.weightsInput2 && s.influences <= 5) return makeError("'input weights2' is for influences 6 to 8");
  if (seen.indices2Format && *seen.indices2Format != s.indexFormat) {
    return makeError(std::string("indices2 are ") + indexFormatName(*seen.indices2Format) + " but indices " +
                     indexFormatName(s.indexFormat) + "; both registers have one format");
  }
  // Fixed registers must not overlap each other.
  std::map<uint32_t, std::string> owner;
  auto claim = [&](uint32_t reg, const std::string& what) -> Result<void> {
    auto [it, added] = owner.try_emplace(reg, what);
    if (!added) return makeError("c" + std::to_string(reg) + " is both " + it->second + " and " + what);
    return {};
  };
  for (uint32_t r = 0; r < 4; ++r) {
    if (auto ok = claim(s.transformFirst + r, "the transform matrix"); !ok) return ok;
  }
  if (s.lightDirection) {
    if (auto ok = claim(*s.lightDirection, "the light direction"); !ok) return ok;
  }
  if (s.diffuse) {
    if (auto ok = claim(*s.diffuse, "the diffuse colour"); !ok) return ok;
  }
  if (s.ambient) {
    if (auto ok = claim(*s.ambient, "the ambient colour"); !ok) return ok;
  }
  for (const Literal& l : s.literals) {
    if (auto ok = claim(l.reg, "a literal"); !ok) return ok;
  }
  if (owner.count(s.paletteFirst)) {
    return makeError("the palette's first register c" + std::to_string(s.paletteFirst) + " is also " + owner[s.paletteFirst]);
  }
  return {};
}

}  // namespace

std::vector<uint32_t> ShaderInterface::reservedRegisters() const {
  std::vector<uint32_t> r;
  for (uint32_t k = 0; k < 4; ++k) r.push_back(transformFirst + k);
  for (const std::optional<uint32_t>& c : {lightDirection, diffuse, ambient}) {
    if (c) r.push_back(*c);
  }
  for (const Literal& l : literals) r.push_back(l.reg);
  std::sort(r.begin(), r.end());
  return r;
}

uint32_t ShaderInterface::bonesPerBatch(uint32_t constantCount) const {
  uint32_t end = constantCount;
  for (uint32_t reg : reservedRegisters()) {
    if (reg > paletteFirst) {
      end = std::min(end, reg);
      break;
    }
  }
  return end > paletteFirst ? (end - paletteFirst) / registersPerBone : 0;
}

const char* indexFormatName(IndexFormat format) {
  switch (format) {
    case IndexFormat::D3DColor: return "D3DCOLOR";
    case IndexFormat::UByte4: return "UBYTE4";
    default: return "FLOAT";
  }
}

Result<ShaderInterface> parseShaderInterface(std::string_view text, std::string_view sourceName, bool sidecar) {
  ShaderInterface s;
  Seen seen;
  std::istringstream in{std::string(text)};
  std::string line;
  size_t lineNumber = 0;
  bool any = false;
  while (std::getline(in, line)) {
    ++lineNumber;
    std::string_view body = line;
    if (sidecar) {
      body = body.substr(0, body.find('#'));
    } else {
      // A comment line of the shader: "; @..." or "// @...".
      const size_t start = body.find_first_not_of(" \t");
      if (start == std::string_view::npos) continue;
      body.remove_prefix(start);
      if (body.starts_with(";")) {
        body.remove_prefix(1);
      } else if (body.starts_with("//")) {
        body.remove_prefix(2);
      } else {
        continue;
      }
      const size_t at = body.find_first_not_of(" \t");
      if (at == std::string_view::npos || body[at] != '@') continue;
      body.remove_prefix(at + 1);
    }
    const std::vector<std::string> w = words(body);
    if (w.empty()) continue;
    any = true;
    try {
      applyLine(w, s, seen);
    } catch (const LineError& e) {
      return makeError(std::string(sourceName) + ":" + std::to_string(lineNumber) + ": " + e.message);
    }
  }
  if (!any && sidecar) return makeError(std::string(sourceName) + ": the interface file is empty");
  if (!any) {
    return makeError(std::string(sourceName) +
                         ": the shader has no interface annotations ('; @palette ...' lines) and no interface file was given",
                     ErrorKind::MissingInput);
  }
  if (auto ok = checkComplete(s, seen); !ok) return makeError(std::string(sourceName) + ": " + ok.error());
  return s;
}

Result<ShaderInterface> loadShaderInterface(const std::filesystem::path& shader,
                                            const std::optional<std::filesystem::path>& sidecar) {
  const std::filesystem::path& path = sidecar ? *sidecar : shader;
  Result<std::string> text = readFileBounded(path, kMaxShaderFileBytes, "shader files");
  if (!text) return text.failure();
  return parseShaderInterface(*text, path.string(), sidecar.has_value());
}

}  // namespace skinview::vsskin
