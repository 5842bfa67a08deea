#include "engine/model/native_format.hpp"

#include <algorithm>
#include <bit>
#include <cfloat>
#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <span>
#include <system_error>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "engine/model/json_read.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/text_file.hpp"

namespace skinview::model {
namespace {

using Json = nlohmann::json;

using json_read::describe;
using json_read::fail;
using json_read::field;
using json_read::FieldError;
using json_read::optionalField;
using json_read::Path;
using json_read::readFloat;
using json_read::readInteger;
using json_read::readNonNegative;
using json_read::readQuat;
using json_read::readVec;
using json_read::requireArray;
using json_read::requireObject;

std::string readName(const Json& j, const Path& at, const NativeLimits& limits) {
  return json_read::readName(j, at, limits.maxNameBytes);
}

void readBones(const Json& root, const Path& rootPath, const NativeLimits& limits, anim::RawSkeleton& skeleton) {
  const Path at = rootPath.dot("bones");
  const Json& bones = requireArray(field(root, rootPath, "bones"), at, limits.maxBones, "bones");
  const auto count = static_cast<int64_t>(bones.size());
  std::vector<glm::vec3> offsets(bones.size());
  std::vector<bool> hasOffset(bones.size(), false);
  skeleton.bones.resize(bones.size());
  for (size_t i = 0; i < bones.size(); ++i) {
    const Path b = at[i];
    const Json& j = bones[i];
    requireObject(j, b, {"name", "parent", "length", "offset", "translation", "rotation"});
    anim::RawBone& bone = skeleton.bones[i];
    bone.name = readName(field(j, b, "name"), b.dot("name"), limits);
    bone.parent = static_cast<int32_t>(readInteger(field(j, b, "parent"), b.dot("parent"), -1, count - 1));
    bone.length = readNonNegative(field(j, b, "length"), b.dot("length"));
    bone.bind.rotation = readQuat(field(j, b, "rotation"), b.dot("rotation"));
    const Json* offset = optionalField(j, "offset");
    const Json* translation = optionalField(j, "translation");
    if ((offset == nullptr) == (translation == nullptr)) {
      fail(b, offset ? "has both offset and translation (give one)" : "missing field offset (or translation)");
    }
    if (offset) {
      offsets[i] = readVec<3>(*offset, b.dot("offset"));
      hasOffset[i] = true;
    } else {
      bone.bind.translation = readVec<3>(*translation, b.dot("translation"));
    }
  }
  // Offsets become translations once every length is known (a parent listed
  // after its child is reported by the skeleton validation afterwards).
  for (size_t i = 0; i < bones.size(); ++i) {
    if (!hasOffset[i]) continue;
    const int32_t parent = skeleton.bones[i].parent;
    const float parentLength = parent >= 0 ? skeleton.bones[static_cast<size_t>(parent)].length : 0.0f;
    skeleton.bones[i].bind.translation = anim::nativeChildTranslation(parentLength, offsets[i]);
  }
}

void readVertices(const Json& root, const Path& rootPath, const NativeLimits& limits, size_t boneCount,
                  scene::SkinnedMesh& mesh) {
  const Path at = rootPath.dot("vertices");
  const Json& vertices = requireArray(field(root, rootPath, "vertices"), at, limits.maxVertices, "vertices");
  mesh.vertices.resize(vertices.size());
  // Four influence slots per vertex, or as many as the longest list (checked below).
  uint32_t slots = 4;
  for (const Json& j : vertices) {
    if (j.is_object() && j.contains("joints") && j["joints"].is_array() && j["joints"].size() <= scene::kMaxInfluences) {
      slots = std::max(slots, static_cast<uint32_t>(j["joints"].size()));
    }
  }
  mesh.influences = slots;
  mesh.joints.assign(vertices.size() * slots, 0);
  mesh.weights.assign(vertices.size() * slots, 0.0f);
  for (size_t i = 0; i < vertices.size(); ++i) {
    const Path v = at[i];
    const Json& j = vertices[i];
    requireObject(j, v, {"position", "normal", "texcoord", "joints", "weights"});
    scene::SkinnedVertex& vertex = mesh.vertices[i];
    vertex.position = readVec<3>(field(j, v, "position"), v.dot("position"));
    vertex.normal = readVec<3>(field(j, v, "normal"), v.dot("normal"));
    vertex.texcoord = readVec<2>(field(j, v, "texcoord"), v.dot("texcoord"));
    const Path jp = v.dot("joints");
    const Path wp = v.dot("weights");
    const Json& joints = field(j, v, "joints");
    const Json& weights = field(j, v, "weights");
    if (!joints.is_array()) fail(jp, "expected an array, got " + describe(joints));
    if (!weights.is_array()) fail(wp, "expected an array, got " + describe(weights));
    if (joints.size() > scene::kMaxInfluences) {
      fail(jp, fmt::format("{} influences, more than {}", joints.size(), scene::kMaxInfluences));
    }
    if (weights.size() != joints.size()) {
      fail(wp, fmt::format("{} weights for {} joints (they pair up)", weights.size(), joints.size()));
    }
    for (size_t k = 0; k < joints.size(); ++k) {
      if (boneCount == 0) fail(jp[k], "a joint, but the model has no bones");
      mesh.jointsOf(i)[k] = static_cast<uint16_t>(readInteger(joints[k], jp[k], 0, static_cast<int64_t>(boneCount) - 1));
      mesh.weightsOf(i)[k] = readNonNegative(weights[k], wp[k]);
    }
  }
}

void readTriangles(const Json& root, const Path& rootPath, const NativeLimits& limits, scene::SkinnedMesh& mesh) {
  const Path at = rootPath.dot("triangles");
  const Json& triangles = requireArray(field(root, rootPath, "triangles"), at, limits.maxTriangles, "triangles");
  const auto last = static_cast<int64_t>(mesh.vertices.size()) - 1;
  mesh.indices.resize(triangles.size() * 3);
  for (size_t t = 0; t < triangles.size(); ++t) {
    const Path tp = at[t];
    const Json& j = triangles[t];
    if (!j.is_array() || j.size() != 3) {
      fail(tp, "expected an array of 3 vertex indices, got " +
                   (j.is_array() ? fmt::format("{} elements", j.size()) : describe(j)));
    }
    for (size_t c = 0; c < 3; ++c) {
      if (last < 0) fail(tp[c], "a vertex index, but the model has no vertices");
      mesh.indices[t * 3 + c] = static_cast<uint32_t>(readInteger(j[c], tp[c], 0, last));
    }
  }
}

anim::Interpolation readInterpolation(const Json* j, const Path& at) {
  if (!j) return anim::Interpolation::Linear;
  if (!j->is_string()) fail(at, "expected a string, got " + describe(*j));
  const std::string& s = j->get_ref<const std::string&>();
  if (s == "linear") return anim::Interpolation::Linear;
  if (s == "step") return anim::Interpolation::Step;
  if (s == "cubicspline") fail(at, "cubicspline is not part of the native format (use linear or step)");
  fail(at, "'" + s + "' is not an interpolation (linear or step)");
}

anim::RawTrack readTrack(const Json& j, const Path& at, const NativeLimits& limits) {
  requireObject(j, at, {"bone", "interpolation", "times", "rotations", "translations"});
  anim::RawTrack track;
  track.bone = readName(field(j, at, "bone"), at.dot("bone"), limits);
  const anim::Interpolation interpolation =
      readInterpolation(optionalField(j, "interpolation"), at.dot("interpolation"));
  const Path tp = at.dot("times");
  const Json& times = requireArray(field(j, at, "times"), tp, limits.maxKeysPerTrack, "keys");
  std::vector<float> keyTimes(times.size());
  for (size_t k = 0; k < times.size(); ++k) keyTimes[k] = readFloat(times[k], tp[k]);

  auto values = [&](std::string_view key) -> const Json* {
    const Json* v = optionalField(j, key);
    if (!v) return nullptr;
    const Path vp = at.dot(key);
    if (!v->is_array()) fail(vp, "expected an array, got " + describe(*v));
    if (v->size() != times.size()) fail(vp, fmt::format("{} values for {} times", v->size(), times.size()));
    return v;
  };
  if (const Json* rotations = values("rotations")) {
    track.rotation.interpolation = interpolation;
    track.rotation.times = keyTimes;
    track.rotation.values.resize(keyTimes.size());
    for (size_t k = 0; k < keyTimes.size(); ++k) {
      track.rotation.values[k] = readQuat((*rotations)[k], at.dot("rotations")[k]);
    }
  }
  if (const Json* translations = values("translations")) {
    track.translation.interpolation = interpolation;
    track.translation.times = keyTimes;
    track.translation.values.resize(keyTimes.size());
    for (size_t k = 0; k < keyTimes.size(); ++k) {
      track.translation.values[k] = readVec<3>((*translations)[k], at.dot("translations")[k]);
    }
  }
  return track;
}

void readAnimations(const Json& root, const Path& rootPath, const NativeLimits& limits,
                    std::vector<anim::RawAnimation>& animations) {
  const Json* list = optionalField(root, "animations");
  if (!list) return;
  const Path at = rootPath.dot("animations");
  requireArray(*list, at, limits.maxAnimations, "animations");
  animations.resize(list->size());
  for (size_t a = 0; a < list->size(); ++a) {
    const Path ap = at[a];
    const Json& j = (*list)[a];
    requireObject(j, ap, {"name", "duration", "tracks"});
    anim::RawAnimation& animation = animations[a];
    animation.name = readName(field(j, ap, "name"), ap.dot("name"), limits);
    animation.duration = readNonNegative(field(j, ap, "duration"), ap.dot("duration"));
    const Path tp = ap.dot("tracks");
    const Json& tracks = requireArray(field(j, ap, "tracks"), tp, limits.maxTracksPerAnimation, "tracks");
    animation.tracks.reserve(tracks.size());
    for (size_t t = 0; t < tracks.size(); ++t) animation.tracks.push_back(readTrack(tracks[t], tp[t], limits));
  }
}

scene::SkinnedModel readModel(const Json& root, const NativeLimits& limits) {
  const Path top;
  if (!root.is_object()) fail(top, "expected a JSON object at the top, got " + describe(root));
  const Json* format = optionalField(root, "format");
  if (!format) fail(top, "missing field format (not a skinview model?)");
  if (!format->is_string() || format->get_ref<const std::string&>() != kNativeFormatName) {
    fail(top.dot("format"), fmt::format("is {}, expected \"{}\"", format->dump(), kNativeFormatName));
  }
  const Json& version = field(root, top, "version");
  if (!version.is_number_integer()) fail(top.dot("version"), "expected an integer, got " + describe(version));
  if (version != kNativeFormatVersion) {
    fail(top.dot("version"), fmt::format("version {} is not supported (this skinview reads version {})", version.dump(),
                                         kNativeFormatVersion));
  }
  requireObject(root, top, {"format", "version", "name", "bones", "vertices", "triangles", "animations"});
  scene::SkinnedModel model;
  if (const Json* name = optionalField(root, "name")) model.name = readName(*name, top.dot("name"), limits);
  readBones(root, top, limits, model.skeleton);
  readVertices(root, top, limits, model.skeleton.bones.size(), model.mesh);
  readTriangles(root, top, limits, model.mesh);
  readAnimations(root, top, limits, model.animations);
  return model;
}

// ---------------------------------------------------------------------------
// Writing. Hand-formatted rather than nlohmann's dump: one line per bone,
// vertex, triangle and key list keeps files readable and diffable, and floats
// are printed with the shortest text that reads back to the same float.

// Errors name the field ("position is not finite"); each element's loop adds
// the element ("vertex 12: ") by catching and rethrowing, so that the
// no-error path builds no message strings.
struct Writer {
  std::string out;

  [[noreturn]] static void error(const std::string& what) { throw FieldError{what}; }

  void number(float v, std::string_view field) {
    if (!std::isfinite(v)) error(std::string(field) + " is not finite (JSON has no NaN or infinity)");
    if (v == 0.0f && std::signbit(v)) {
      out += "-0.0";  // "-0" would read back as the integer 0
    } else {
      fmt::format_to(std::back_inserter(out), "{}", v);
    }
  }
  template <int N>
  void vec(const glm::vec<N, float>& v, std::string_view field) {
    out += '[';
    for (int i = 0; i < N; ++i) {
      if (i) out += ", ";
      number(v[i], field);
    }
    out += ']';
  }
  void quat(const glm::quat& q, std::string_view field) { vec<4>(glm::vec4(q.x, q.y, q.z, q.w), field); }
  void string(const std::string& s, std::string_view field) {
    try {
      out += Json(s).dump(-1, ' ', false, Json::error_handler_t::strict);
    } catch (const Json::exception&) {
      error(std::string(field) + " is not valid UTF-8");
    }
  }
  template <typename List, typename Item>
  void list(const List& items, Item item) {
    for (size_t k = 0; k < items.size(); ++k) {
      if (k) out += ", ";
      item(items[k]);
    }
  }
};

// Runs `body`, prefixing an error it throws with `prefix()` (called only then).
template <typename Body, typename Prefix>
void within(Prefix prefix, Body body) {
  try {
    body();
  } catch (const FieldError& e) {
    throw FieldError{prefix() + " " + e.message};
  }
}

bool sameBits(const glm::vec3& a, const glm::vec3& b) {
  return std::bit_cast<uint32_t>(a.x) == std::bit_cast<uint32_t>(b.x) &&
         std::bit_cast<uint32_t>(a.y) == std::bit_cast<uint32_t>(b.y) &&
         std::bit_cast<uint32_t>(a.z) == std::bit_cast<uint32_t>(b.z);
}

void writeBones(Writer& w, const anim::RawSkeleton& skeleton) {
  if (!skeleton.inverseBind.empty()) {
    Writer::error("the skeleton has imported inverse bind matrices, which the native format does not hold");
  }
  w.out += "  \"bones\": [";
  for (size_t i = 0; i < skeleton.bones.size(); ++i) {
    const anim::RawBone& bone = skeleton.bones[i];
    within([&] { return fmt::format("bone {} ('{}')", i, bone.name); },
           [&] {
             if (bone.bind.scale != glm::vec3(1.0f)) Writer::error("has a bind scale; the native format has none");
             if (!(bone.length >= 0.0f)) Writer::error("has a negative length");
             w.out += i ? ",\n    {\"name\": " : "\n    {\"name\": ";
             w.string(bone.name, "name");
             fmt::format_to(std::back_inserter(w.out), ", \"parent\": {}, \"length\": ", bone.parent);
             w.number(bone.length, "length");
             // offset when it gives back exactly this translation, else the translation.
             const bool parentInRange = bone.parent >= 0 && static_cast<size_t>(bone.parent) < skeleton.bones.size();
             const float parentLength = parentInRange ? skeleton.bones[static_cast<size_t>(bone.parent)].length : 0.0f;
             const glm::vec3 offset = bone.bind.translation - glm::vec3(0.0f, parentLength, 0.0f);
             const bool exact = sameBits(anim::nativeChildTranslation(parentLength, offset), bone.bind.translation);
             w.out += exact ? ", \"offset\": " : ", \"translation\": ";
             w.vec<3>(exact ? offset : bone.bind.translation, "translation");
             w.out += ", \"rotation\": ";
             w.quat(bone.bind.rotation, "rotation");
             w.out += '}';
           });
  }
  w.out += skeleton.bones.empty() ? "],\n" : "\n  ],\n";
}

void writeMesh(Writer& w, const scene::SkinnedMesh& mesh) {
  w.out += "  \"vertices\": [";
  for (size_t i = 0; i < mesh.vertices.size(); ++i) {
    const scene::SkinnedVertex& v = mesh.vertices[i];
    within([&] { return fmt::format("vertex {}", i); },
           [&] {
             w.out += i ? ",\n    {\"position\": " : "\n    {\"position\": ";
             w.vec<3>(v.position, "position");
             w.out += ", \"normal\": ";
             w.vec<3>(v.normal, "normal");
             w.out += ", \"texcoord\": ";
             w.vec<2>(v.texcoord, "texcoord");
             // Slots up to the last one holding anything, so that the file keeps the
             // data exactly (a zero-weight slot with a joint included).
             const std::span<const uint16_t> joints = mesh.jointsOf(i);
             const std::span<const float> weights = mesh.weightsOf(i);
             size_t used = joints.size();
             while (used > 0 && joints[used - 1] == 0 && std::bit_cast<uint32_t>(weights[used - 1]) == 0) --used;
             w.out += ", \"joints\": [";
             w.list(joints.first(used), [&](uint16_t j) { fmt::format_to(std::back_inserter(w.out), "{}", j); });
             w.out += "], \"weights\": [";
             w.list(weights.first(used), [&](float x) { w.number(x, "weight"); });
             w.out += "]}";
           });
  }
  w.out += mesh.vertices.empty() ? "],\n" : "\n  ],\n";
  if (mesh.indices.size() % 3 != 0) {
    Writer::error(fmt::format("{} indices is not a whole number of triangles", mesh.indices.size()));
  }
  w.out += "  \"triangles\": [";
  for (size_t t = 0; t < mesh.indices.size(); t += 3) {
    fmt::format_to(std::back_inserter(w.out), "{}[{}, {}, {}]", t ? ",\n    " : "\n    ", mesh.indices[t],
                   mesh.indices[t + 1], mesh.indices[t + 2]);
  }
  w.out += mesh.indices.empty() ? "],\n" : "\n  ],\n";
}

// Checks that the track fits the format (one time list and interpolation for
// both channels, no scale, no cubic spline), then writes it.
void writeTrack(Writer& w, const anim::RawTrack& track) {
  const auto& r = track.rotation;
  const auto& t = track.translation;
  if (!track.scale.empty()) Writer::error("has scale keys; the native format has none");
  if ((!r.empty() && r.interpolation == anim::Interpolation::CubicSpline) ||
      (!t.empty() && t.interpolation == anim::Interpolation::CubicSpline)) {
    Writer::error("has cubic-spline keys; the native format keeps to linear and step");
  }
  if (!r.empty() && !t.empty()) {
    if (r.interpolation != t.interpolation) Writer::error("interpolates rotation and translation differently");
    bool same = r.times.size() == t.times.size();
    for (size_t k = 0; same && k < r.times.size(); ++k) {
      same = std::bit_cast<uint32_t>(r.times[k]) == std::bit_cast<uint32_t>(t.times[k]);
    }
    if (!same) Writer::error("has rotation and translation keys at different times (the native format shares one)");
  }
  if (r.values.size() != r.times.size() || t.values.size() != t.times.size()) {
    Writer::error("has key values and times differing in count");
  }
  const auto& times = r.empty() ? t.times : r.times;
  const anim::Interpolation interpolation = r.empty() ? t.interpolation : r.interpolation;
  w.out += "        {\"bone\": ";
  w.string(track.bone, "bone name");
  w.out +=
      interpolation == anim::Interpolation::Step ? ", \"interpolation\": \"step\"" : ", \"interpolation\": \"linear\"";
  w.out += ",\n         \"times\": [";
  w.list(times, [&](float time) { w.number(time, "time"); });
  w.out += ']';
  if (!r.empty()) {
    w.out += ",\n         \"rotations\": [";
    w.list(r.values, [&](const glm::quat& q) { w.quat(q, "rotation"); });
    w.out += ']';
  }
  if (!t.empty()) {
    w.out += ",\n         \"translations\": [";
    w.list(t.values, [&](const glm::vec3& v) { w.vec<3>(v, "translation"); });
    w.out += ']';
  }
  w.out += '}';
}

void writeAnimations(Writer& w, const std::vector<anim::RawAnimation>& animations) {
  w.out += "  \"animations\": [";
  for (size_t a = 0; a < animations.size(); ++a) {
    const anim::RawAnimation& animation = animations[a];
    within([&] { return fmt::format("animation {} ('{}')", a, animation.name); },
           [&] {
             w.out += a ? ",\n    {\"name\": " : "\n    {\"name\": ";
             w.string(animation.name, "name");
             w.out += ", \"duration\": ";
             w.number(animation.duration, "duration");
             w.out += ", \"tracks\": [";
             for (size_t t = 0; t < animation.tracks.size(); ++t) {
               w.out += t ? ",\n" : "\n";
               within([&] { return fmt::format("track {} ('{}')", t, animation.tracks[t].bone); },
                      [&] { writeTrack(w, animation.tracks[t]); });
             }
             w.out += animation.tracks.empty() ? "]}" : "\n      ]}";
           });
  }
  w.out += animations.empty() ? "]\n" : "\n  ]\n";
}

// The deepest nesting of arrays and objects in `text` exceeds `limit`: a byte
// scan (strings skipped) before nlohmann builds a document, which takes
// about 50 bytes per level of "[[[[...", 25 times the text.
bool nestsDeeperThan(std::string_view text, uint32_t limit) {
  uint32_t depth = 0;
  bool inString = false;
  for (size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (inString) {
      if (c == '\\') {
        ++i;
      } else if (c == '"') {
        inString = false;
      }
    } else if (c == '"') {
      inString = true;
    } else if (c == '[' || c == '{') {
      if (++depth > limit) return true;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return false;
}

}  // namespace

Result<scene::SkinnedModel> parseNativeModel(std::string_view text, std::string_view sourceName,
                                             const NativeLimits& limits) {
  const std::string source(sourceName);
  if (text.size() > limits.maxFileBytes) {
    return makeError(
        fmt::format("{}: {} bytes, more than the limit of {} bytes", source, text.size(), limits.maxFileBytes));
  }
  if (nestsDeeperThan(text, limits.maxJsonDepth)) {
    return makeError(fmt::format("{}: the JSON nests deeper than {} levels, the limit", source, limits.maxJsonDepth));
  }
  scene::SkinnedModel model;
  try {
    Json root;
    try {
      root = Json::parse(text.begin(), text.end());
    } catch (const Json::parse_error& e) {
      // e.what() is "[json.exception.parse_error.101] parse error at line L, column C: ..."
      std::string what = e.what();
      if (const size_t p = what.find("] "); p != std::string::npos) what.erase(0, p + 2);
      return makeError(fmt::format("{}: not JSON (byte {}): {}", source, e.byte, what));
    } catch (const Json::exception& e) {
      std::string what = e.what();
      if (const size_t p = what.find("] "); p != std::string::npos) what.erase(0, p + 2);
      return makeError(fmt::format("{}: not JSON: {}", source, what));
    }
    model = readModel(root, limits);
  } catch (const FieldError& e) {
    return makeError(source + ": " + e.message);
  } catch (const std::exception& e) {  // bad_alloc, or a JSON access this reader failed to guard
    return makeError(source + ": cannot read the model: " + e.what());
  }
  Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(model);
  if (!runtime) return makeError(source + ": " + runtime.error());
  return model;
}

Result<scene::SkinnedModel> loadNativeModel(const std::filesystem::path& path, const NativeLimits& limits) {
  const std::string name = path.string();
  std::error_code ec;
  const auto status = std::filesystem::status(path, ec);
  if (ec || !std::filesystem::exists(status)) return makeError(name + ": file not found");
  if (std::filesystem::is_directory(status)) return makeError(name + ": is a folder, not a model file");
  const uintmax_t size = std::filesystem::file_size(path, ec);
  if (ec) return makeError(name + ": cannot read: " + ec.message());
  if (size > limits.maxFileBytes) {
    return makeError(fmt::format("{}: {} bytes, more than the limit of {} bytes", name, size, limits.maxFileBytes));
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) return makeError(name + ": cannot open for reading");
  std::string text(static_cast<size_t>(size), '\0');
  file.read(text.data(), static_cast<std::streamsize>(size));
  if (file.gcount() != static_cast<std::streamsize>(size)) return makeError(name + ": read failed");
  return parseNativeModel(text, name, limits);
}

Result<std::string> formatNativeModel(const scene::SkinnedModel& model) {
  if (Result<scene::SkinnedRuntime> runtime = scene::buildSkinnedRuntime(model); !runtime) {
    return makeError("model '" + model.name + "' is not valid: " + runtime.error());
  }
  Writer w;
  try {
    w.out.reserve(256 + model.mesh.vertices.size() * 160 + model.mesh.indices.size() * 8);
    fmt::format_to(std::back_inserter(w.out),
                   "{{\n  \"format\": \"{}\",\n  \"version\": {},\n  \"name\": ", kNativeFormatName,
                   kNativeFormatVersion);
    w.string(model.name, "the model name");
    w.out += ",\n";
    if (!model.palette.empty()) {
      Writer::error("has an imported joint palette (glTF skins and mesh nodes), which the native format does not hold");
    }
    if (!model.materials.empty()) Writer::error("has materials, which the native format does not hold");
    for (size_t v = 0; v < model.mesh.vertices.size(); ++v) {
      if (model.mesh.vertices[v].color != glm::vec4(1.0f)) {
        Writer::error(fmt::format("vertex {} has a colour, which the native format does not hold", v));
      }
    }
    writeBones(w, model.skeleton);
    writeMesh(w, model.mesh);
    writeAnimations(w, model.animations);
    w.out += "}\n";
  } catch (const FieldError& e) {
    return makeError("model '" + model.name + "': " + e.message);
  }
  return std::move(w.out);
}

Result<void> saveNativeModel(const scene::SkinnedModel& model, const std::filesystem::path& path) {
  Result<std::string> text = formatNativeModel(model);
  if (!text) return makeError(path.string() + ": " + text.error());
  return writeTextFile(path, *text);
}

}  // namespace skinview::model
