#pragma once
// A tiny Wavefront OBJ reader for tests: v, vt, vn and triangular f lines
// (v, v/vt, v//vn or v/vt/vn corners), comments and blank lines. Anything
// else is a failure, so that the writer cannot emit what it does not mean to.
#include <array>
#include <charconv>
#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace skinview::testing {

struct ObjCorner {
  int64_t v = 0, vt = 0, vn = 0;  // 1-based as in the file; 0 when absent
};

struct ParsedObj {
  std::vector<glm::vec3> positions;
  std::vector<glm::vec2> texcoords;
  std::vector<glm::vec3> normals;
  std::vector<std::array<ObjCorner, 3>> faces;
  std::vector<std::string> comments;
  std::string error;  // empty when the text parsed
};

inline bool parseCorner(const std::string& token, ObjCorner& c) {
  std::vector<std::string> parts;
  std::string part;
  std::istringstream in(token);
  while (std::getline(in, part, '/')) parts.push_back(part);
  if (token.ends_with('/')) parts.emplace_back();
  if (parts.empty() || parts.size() > 3 || parts[0].empty()) return false;
  auto number = [](const std::string& s, int64_t& out) {
    if (s.empty()) return true;
    size_t used = 0;
    out = std::stoll(s, &used);
    return used == s.size() && out > 0;
  };
  return number(parts[0], c.v) && (parts.size() < 2 || number(parts[1], c.vt)) &&
         (parts.size() < 3 || number(parts[2], c.vn));
}

// Floats by from_chars (streams reject subnormal values).
template <int N>
bool readFloats(std::istringstream& in, glm::vec<N, float>& v) {
  for (int i = 0; i < N; ++i) {
    std::string token;
    if (!(in >> token)) return false;
    auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), v[i]);
    if (ec != std::errc() || end != token.data() + token.size()) return false;
  }
  return true;
}

inline ParsedObj parseObj(const std::string& text) {
  ParsedObj obj;
  std::istringstream lines(text);
  std::string line;
  size_t lineNumber = 0;
  while (std::getline(lines, line)) {
    ++lineNumber;
    if (line.empty()) continue;
    if (line[0] == '#') {
      obj.comments.push_back(line.substr(line.size() > 1 ? 2 : 1));
      continue;
    }
    std::istringstream in(line);
    std::string tag;
    in >> tag;
    bool ok = true;
    if (tag == "v" || tag == "vn") {
      glm::vec3 p;
      ok = readFloats<3>(in, p);
      (tag == "v" ? obj.positions : obj.normals).push_back(p);
    } else if (tag == "vt") {
      glm::vec2 t;
      ok = readFloats<2>(in, t);
      obj.texcoords.push_back(t);
    } else if (tag == "f") {
      std::array<ObjCorner, 3> face{};
      std::string token;
      for (ObjCorner& c : face) ok = ok && (in >> token) && parseCorner(token, c);
      obj.faces.push_back(face);
    } else {
      ok = false;
    }
    std::string rest;
    if (ok && (in >> rest)) ok = false;  // trailing fields
    if (!ok) {
      obj.error = "line " + std::to_string(lineNumber) + ": cannot read '" + line + "'";
      return obj;
    }
  }
  return obj;
}

}  // namespace skinview::testing
