#pragma once
// Helpers for the glTF loader tests, independent of the loader: a small
// reader of glTF accessors (to take expected values straight from the files),
// base64, a builder of small glTF documents with one binary buffer, and
// writers of .gltf (buffer embedded as a data URI) and .glb files.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <nlohmann/json.hpp>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "engine/scene/skinned_model.hpp"

namespace skinview::testing::gltf {

using Json = nlohmann::json;

#ifndef EXPECT_CONTAINS
#define EXPECT_CONTAINS(haystack, needle) \
  EXPECT_NE((haystack).find(needle), std::string::npos) << "expected \"" << (needle) << "\" in:\n" << (haystack)
#endif

inline const std::filesystem::path kModels = std::filesystem::path(SKINVIEW_SOURCE_DIR "/../shared/models");

// An empty folder SKINVIEW_TEST_OUTPUT_DIR/<suite>/<test>, wiped first.
inline std::filesystem::path freshDir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string leaf = info->name();
  std::string suite = info->test_suite_name();
  for (std::string* s : {&leaf, &suite}) {
    for (char& c : *s) {
      if (c == '/') c = '_';  // parameterised test names contain slashes
    }
  }
  const std::filesystem::path dir = std::filesystem::path(SKINVIEW_TEST_OUTPUT_DIR) / suite / leaf;
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::vector<uint8_t> readBytes(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline void writeBytes(const std::filesystem::path& path, std::span<const uint8_t> bytes) {
  std::ofstream out(path, std::ios::binary);
  out.write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
}

inline void writeText(const std::filesystem::path& path, std::string_view text) {
  std::ofstream out(path, std::ios::binary);
  out.write(text.data(), static_cast<std::streamsize>(text.size()));
}

// ---- base64 (RFC 4648, with padding) ----

inline constexpr std::string_view kBase64Alphabet = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";

inline std::string base64Encode(std::span<const uint8_t> bytes) {
  std::string out;
  size_t i = 0;
  for (; i + 3 <= bytes.size(); i += 3) {
    const uint32_t v = (uint32_t{bytes[i]} << 16) | (uint32_t{bytes[i + 1]} << 8) | uint32_t{bytes[i + 2]};
    for (int s = 18; s >= 0; s -= 6) out += kBase64Alphabet[(v >> s) & 63u];
  }
  const size_t rest = bytes.size() - i;
  if (rest == 1) {
    const uint32_t v = uint32_t{bytes[i]} << 16;
    out += kBase64Alphabet[(v >> 18) & 63u];
    out += kBase64Alphabet[(v >> 12) & 63u];
    out += "==";
  } else if (rest == 2) {
    const uint32_t v = (uint32_t{bytes[i]} << 16) | (uint32_t{bytes[i + 1]} << 8);
    out += kBase64Alphabet[(v >> 18) & 63u];
    out += kBase64Alphabet[(v >> 12) & 63u];
    out += kBase64Alphabet[(v >> 6) & 63u];
    out += '=';
  }
  return out;
}

inline std::vector<uint8_t> base64Decode(std::string_view text) {
  std::vector<uint8_t> out;
  uint32_t acc = 0;
  int bits = 0;
  for (char c : text) {
    const size_t pos = kBase64Alphabet.find(c);
    if (pos == std::string_view::npos) continue;  // '=' and whitespace
    acc = (acc << 6) | static_cast<uint32_t>(pos);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<uint8_t>((acc >> bits) & 0xffu));
    }
  }
  return out;
}

// ---- a minimal accessor reader (float and unsigned integer components) ----

struct Document {
  Json json;
  std::vector<std::vector<uint8_t>> buffers;
};

// Reads a .gltf whose buffers are data URIs or files beside it.
inline Document readDocument(const std::filesystem::path& path) {
  Document doc;
  std::ifstream in(path, std::ios::binary);
  doc.json = Json::parse(in);
  for (const Json& b : doc.json.at("buffers")) {
    const std::string uri = b.at("uri").get<std::string>();
    if (uri.rfind("data:", 0) == 0) {
      doc.buffers.push_back(base64Decode(std::string_view(uri).substr(uri.find(',') + 1)));
    } else {
      doc.buffers.push_back(readBytes(path.parent_path() / uri));
    }
  }
  return doc;
}

inline size_t componentCount(const std::string& type) {
  if (type == "SCALAR") return 1;
  if (type == "VEC2") return 2;
  if (type == "VEC3") return 3;
  if (type == "VEC4") return 4;
  if (type == "MAT4") return 16;
  ADD_FAILURE() << "accessor type " << type << " is not handled by the test reader";
  return 1;
}

inline size_t componentSize(int componentType) {
  switch (componentType) {
    case 5121:
      return 1;
    case 5123:
      return 2;
    case 5125:
      return 4;
    case 5126:
      return 4;
    default:
      ADD_FAILURE() << "component type " << componentType << " is not handled by the test reader";
      return 1;
  }
}

// All components of accessor `index`, element after element, as doubles
// (float or unsigned integer components, not normalised).
inline std::vector<double> readAccessor(const Document& doc, size_t index) {
  const Json& a = doc.json.at("accessors").at(index);
  const Json& view = doc.json.at("bufferViews").at(a.at("bufferView").get<size_t>());
  const std::vector<uint8_t>& buffer = doc.buffers.at(view.at("buffer").get<size_t>());
  const int type = a.at("componentType").get<int>();
  const size_t n = componentCount(a.at("type").get<std::string>());
  const size_t size = componentSize(type);
  const size_t stride = view.value("byteStride", size_t{0}) != 0 ? view.at("byteStride").get<size_t>() : n * size;
  const size_t base = view.value("byteOffset", size_t{0}) + a.value("byteOffset", size_t{0});
  const size_t count = a.at("count").get<size_t>();
  std::vector<double> out;
  out.reserve(count * n);
  for (size_t e = 0; e < count; ++e) {
    for (size_t c = 0; c < n; ++c) {
      const size_t at = base + e * stride + c * size;
      if (at + size > buffer.size()) {
        ADD_FAILURE() << "accessor " << index << " reads past its buffer";
        return out;
      }
      const uint8_t* p = buffer.data() + at;
      switch (type) {
        case 5121:
          out.push_back(static_cast<double>(p[0]));
          break;
        case 5123: {
          uint16_t v;
          std::memcpy(&v, p, 2);
          out.push_back(static_cast<double>(v));
          break;
        }
        case 5125: {
          uint32_t v;
          std::memcpy(&v, p, 4);
          out.push_back(static_cast<double>(v));
          break;
        }
        default: {
          float v;
          std::memcpy(&v, p, 4);
          out.push_back(double{v});
          break;
        }
      }
    }
  }
  return out;
}

// ---- building small documents ----

// A glTF document with one binary buffer (buffers[0]), assembled by appending
// data: each add* call makes a bufferView and an accessor over it.
struct Builder {
  Json doc = Json{{"asset", {{"version", "2.0"}, {"generator", "skinview gltf tests"}}},
                  {"buffers", Json::array({Json::object()})},
                  {"bufferViews", Json::array()},
                  {"accessors", Json::array()}};
  std::vector<uint8_t> bin;

  size_t addView(const void* data, size_t bytes) {
    while (bin.size() % 4 != 0) bin.push_back(0);
    const size_t offset = bin.size();
    bin.resize(offset + bytes);
    std::memcpy(bin.data() + offset, data, bytes);
    doc["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", offset}, {"byteLength", bytes}});
    return doc["bufferViews"].size() - 1;
  }

  size_t addAccessor(size_t view, int componentType, size_t count, const std::string& type) {
    doc["accessors"].push_back(
        {{"bufferView", view}, {"componentType", componentType}, {"count", count}, {"type", type}});
    return doc["accessors"].size() - 1;
  }

  size_t addFloats(const std::vector<float>& values, const std::string& type) {
    const size_t n = componentCount(type);
    const size_t view = addView(values.data(), values.size() * sizeof(float));
    const size_t a = addAccessor(view, 5126, values.size() / n, type);
    return a;
  }

  // A VEC3 position accessor, with the min and max glTF requires.
  size_t addPositions(const std::vector<glm::vec3>& positions) {
    std::vector<float> flat;
    glm::vec3 lo(std::numeric_limits<float>::infinity());
    glm::vec3 hi(-std::numeric_limits<float>::infinity());
    for (const glm::vec3& p : positions) {
      flat.insert(flat.end(), {p.x, p.y, p.z});
      lo = glm::min(lo, p);
      hi = glm::max(hi, p);
    }
    const size_t a = addFloats(flat, "VEC3");
    doc["accessors"][a]["min"] = {lo.x, lo.y, lo.z};
    doc["accessors"][a]["max"] = {hi.x, hi.y, hi.z};
    return a;
  }

  size_t addUint16(const std::vector<uint16_t>& values, const std::string& type) {
    const size_t view = addView(values.data(), values.size() * sizeof(uint16_t));
    return addAccessor(view, 5123, values.size() / componentCount(type), type);
  }

  size_t addUint8(const std::vector<uint8_t>& values, const std::string& type) {
    const size_t view = addView(values.data(), values.size());
    return addAccessor(view, 5121, values.size() / componentCount(type), type);
  }

  // Byte offset in `bin` of accessor `a`'s first element.
  size_t dataOffset(size_t a) const {
    const Json& acc = doc["accessors"][a];
    return doc["bufferViews"][acc["bufferView"].get<size_t>()]["byteOffset"].get<size_t>() +
           acc.value("byteOffset", size_t{0});
  }

  template <typename T>
  void poke(size_t byteOffset, T value) {
    std::memcpy(bin.data() + byteOffset, &value, sizeof(T));
  }
};

// The document as .gltf text, buffers[0] embedded as a base64 data URI.
inline std::string gltfText(Json doc, const std::vector<uint8_t>& bin) {
  doc["buffers"][0]["byteLength"] = bin.size();
  doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64Encode(bin);
  return doc.dump(1);
}

inline void appendU32(std::vector<uint8_t>& out, uint32_t v) {
  for (int i = 0; i < 4; ++i) out.push_back(static_cast<uint8_t>((v >> (8 * i)) & 0xffu));
}

// The document as a .glb: 12-byte header, a JSON chunk (padded with spaces)
// and a BIN chunk (padded with zeros) holding buffers[0], which has no uri.
inline std::vector<uint8_t> glbBytes(Json doc, const std::vector<uint8_t>& bin) {
  doc["buffers"][0].erase("uri");
  doc["buffers"][0]["byteLength"] = bin.size();
  std::string json = doc.dump();
  while (json.size() % 4 != 0) json += ' ';
  std::vector<uint8_t> chunk(bin);
  while (chunk.size() % 4 != 0) chunk.push_back(0);
  std::vector<uint8_t> out;
  appendU32(out, 0x46546C67u);  // "glTF"
  appendU32(out, 2);
  appendU32(out, static_cast<uint32_t>(12 + 8 + json.size() + 8 + chunk.size()));
  appendU32(out, static_cast<uint32_t>(json.size()));
  appendU32(out, 0x4E4F534Au);  // "JSON"
  out.insert(out.end(), json.begin(), json.end());
  appendU32(out, static_cast<uint32_t>(chunk.size()));
  appendU32(out, 0x004E4942u);  // "BIN\0"
  out.insert(out.end(), chunk.begin(), chunk.end());
  return out;
}

// A .glb taken apart: its JSON and its BIN chunk (empty when it has none).
struct GlbParts {
  Json json;
  std::vector<uint8_t> bin;
};

inline GlbParts splitGlb(std::span<const uint8_t> glb) {
  const auto u32 = [&](size_t at) {
    uint32_t v = 0;
    std::memcpy(&v, glb.data() + at, 4);
    return v;
  };
  GlbParts parts;
  const uint32_t jsonLength = u32(12);
  parts.json = Json::parse(glb.begin() + 20, glb.begin() + 20 + jsonLength);
  const size_t binAt = 20 + jsonLength;
  if (binAt + 8 <= glb.size()) {
    const uint32_t binLength = u32(binAt);
    parts.bin.assign(glb.begin() + static_cast<std::ptrdiff_t>(binAt + 8),
                     glb.begin() + static_cast<std::ptrdiff_t>(binAt + 8 + binLength));
  }
  return parts;
}

// ---- reading the loaded model ----

inline std::optional<uint32_t> boneIndex(const scene::SkinnedModel& model, const std::string& name) {
  for (size_t i = 0; i < model.skeleton.bones.size(); ++i) {
    if (model.skeleton.bones[i].name == name) return static_cast<uint32_t>(i);
  }
  return std::nullopt;
}

inline std::string paletteBoneName(const scene::SkinnedModel& model, uint32_t entry) {
  if (entry >= model.palette.size()) return "(palette entry out of range)";
  const uint32_t bone = model.palette[entry].bone;
  return bone < model.skeleton.bones.size() ? model.skeleton.bones[bone].name : "(bone out of range)";
}

inline size_t totalKeys(const anim::RawAnimation& a) {
  size_t keys = 0;
  for (const anim::RawTrack& t : a.tracks)
    keys += t.rotation.keyCount() + t.translation.keyCount() + t.scale.keyCount();
  return keys;
}

inline std::string allNotes(const scene::SkinnedModel& model) {
  std::string s;
  for (const std::string& n : model.importNotes) s += n + "\n";
  return s;
}

// ---- explicit double-precision math for expected values ----

struct DQuat {
  double x = 0, y = 0, z = 0, w = 1;
};

inline DQuat normalized(DQuat q) {
  const double n = std::sqrt(q.x * q.x + q.y * q.y + q.z * q.z + q.w * q.w);
  return {q.x / n, q.y / n, q.z / n, q.w / n};
}

// glTF 2.0 Appendix C: a = acos(|dot|), s = sign(dot),
// q(t) = sin(a (1 - t)) / sin(a) q0 + s sin(a t) / sin(a) q1 (inputs unit).
inline DQuat slerpSpec(DQuat a, DQuat b, double t) {
  const double d = a.x * b.x + a.y * b.y + a.z * b.z + a.w * b.w;
  const double s = d < 0.0 ? -1.0 : 1.0;
  const double angle = std::acos(std::min(1.0, std::fabs(d)));
  double ka = 1.0 - t;
  double kb = s * t;
  if (angle > 1e-9) {
    ka = std::sin(angle * (1.0 - t)) / std::sin(angle);
    kb = s * std::sin(angle * t) / std::sin(angle);
  }
  return normalized({ka * a.x + kb * b.x, ka * a.y + kb * b.y, ka * a.z + kb * b.z, ka * a.w + kb * b.w});
}

// Rotates p by the unit quaternion q: p + 2w (v x p) + 2 v x (v x p).
inline glm::dvec3 rotate(DQuat q, glm::dvec3 p) {
  const glm::dvec3 v(q.x, q.y, q.z);
  const glm::dvec3 c = glm::cross(v, p);
  return p + 2.0 * q.w * c + 2.0 * glm::cross(v, c);
}

// Quaternions are equal as rotations when q == e or q == -e.
inline double quatDistance(const glm::quat& q, DQuat e) {
  double same = 0, opposite = 0;
  const std::array<double, 4> a{q.x, q.y, q.z, q.w};
  const std::array<double, 4> b{e.x, e.y, e.z, e.w};
  for (size_t i = 0; i < 4; ++i) {
    same = std::max(same, std::fabs(a[i] - b[i]));
    opposite = std::max(opposite, std::fabs(a[i] + b[i]));
  }
  return std::min(same, opposite);
}

inline double maxDiff(const glm::vec3& got, const glm::dvec3& expected) {
  return std::max({std::fabs(double{got.x} - expected.x), std::fabs(double{got.y} - expected.y),
                   std::fabs(double{got.z} - expected.z)});
}

// A node's bone name, as the loader names it: its name, or "node N".
inline std::string nodeName(const Json& doc, size_t node) {
  const Json& n = doc.at("nodes").at(node);
  return n.contains("name") ? n["name"].get<std::string>() : "node " + std::to_string(node);
}

// T * R * S with explicit columns: column i is R (s_i e_i), column 3 is T.
inline glm::dmat4 trsMatrix(const glm::dvec3& t, DQuat q, const glm::dvec3& s) {
  q = normalized(q);
  glm::dmat4 m(1.0);
  for (int i = 0; i < 3; ++i) {
    glm::dvec3 axis(0.0);
    axis[i] = s[i];
    m[i] = glm::dvec4(rotate(q, axis), 0.0);
  }
  m[3] = glm::dvec4(t, 1.0);
  return m;
}

// A node's local transform from its JSON: "matrix" (column-major) or TRS.
inline glm::dmat4 nodeMatrix(const Json& n) {
  if (n.contains("matrix")) {
    glm::dmat4 m;
    for (int c = 0; c < 4; ++c) {
      for (int r = 0; r < 4; ++r) m[c][r] = n["matrix"][static_cast<size_t>(4 * c + r)].get<double>();
    }
    return m;
  }
  glm::dvec3 t(0.0), s(1.0);
  DQuat q;
  if (n.contains("translation"))
    t = {n["translation"][0].get<double>(), n["translation"][1].get<double>(), n["translation"][2].get<double>()};
  if (n.contains("scale")) s = {n["scale"][0].get<double>(), n["scale"][1].get<double>(), n["scale"][2].get<double>()};
  if (n.contains("rotation")) {
    q = {n["rotation"][0].get<double>(), n["rotation"][1].get<double>(), n["rotation"][2].get<double>(),
         n["rotation"][3].get<double>()};
  }
  return trsMatrix(t, q, s);
}

inline glm::dmat4 transformMatrix(const anim::Transform& x) {
  return trsMatrix(glm::dvec3(x.translation), DQuat{x.rotation.x, x.rotation.y, x.rotation.z, x.rotation.w},
                   glm::dvec3(x.scale));
}

inline double maxDiff(const glm::dmat4& a, const glm::dmat4& b) {
  double d = 0.0;
  for (int c = 0; c < 4; ++c) {
    for (int r = 0; r < 4; ++r) d = std::max(d, std::fabs(a[c][r] - b[c][r]));
  }
  return d;
}

inline double maxDiff(const glm::mat4& a, const glm::dmat4& b) { return maxDiff(glm::dmat4(a), b); }

inline glm::dvec3 transformPoint(const glm::dmat4& m, const glm::dvec3& p) {
  return glm::dvec3(m * glm::dvec4(p, 1.0));
}

}  // namespace skinview::testing::gltf

namespace skinview::testing::gltf {

// One triangle (three positions, no indices, no material) on one mesh node:
// the smallest document the loader accepts. buffers[0] is not yet given a uri.
inline Builder triangleDocument() {
  Builder b;
  const size_t positions = b.addPositions({{0.0f, 0.0f, 0.0f}, {1.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}});
  b.doc["meshes"] = Json::array({{{"primitives", Json::array({{{"attributes", {{"POSITION", positions}}}}})}}});
  b.doc["nodes"] = Json::array({{{"name", "triangle"}, {"mesh", 0}}});
  return b;
}

// The document as .gltf text whose buffers[0] is the file `uri` (the caller
// writes b.bin there).
inline std::string gltfTextWithBufferUri(Json doc, const std::vector<uint8_t>& bin, const std::string& uri) {
  doc["buffers"][0]["byteLength"] = bin.size();
  doc["buffers"][0]["uri"] = uri;
  return doc.dump(1);
}

inline std::vector<std::byte> asBytes(std::string_view text) {
  std::vector<std::byte> out(text.size());
  if (!text.empty()) std::memcpy(out.data(), text.data(), text.size());  // memcpy from null is UB, even for 0 bytes
  return out;
}

inline std::vector<std::byte> asBytes(const std::vector<uint8_t>& bytes) {
  std::vector<std::byte> out(bytes.size());
  std::memcpy(out.data(), bytes.data(), bytes.size());
  return out;
}

}  // namespace skinview::testing::gltf
