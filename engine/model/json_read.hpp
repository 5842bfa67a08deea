#pragma once
// Internal to the native-format reader (native_format.cpp): checked access to
// a parsed nlohmann::json document. Every helper either returns the value or
// throws FieldError with "PATH: problem", where PATH is the JSON path of the
// value (e.g. "bones[3].parent"); the reader turns that into a Result. A path
// is a chain of stack frames, rendered only when an error names it, so that
// reading millions of vertices allocates no path strings.
//
// Not part of the engine's interface: it includes nlohmann/json.hpp, which the
// engine links privately.
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>

#include <fmt/format.h>
#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>
#include <nlohmann/json.hpp>

namespace skinview::model::json_read {

using Json = nlohmann::json;

// One step of a JSON path. It points at its parent, so a parent must outlive
// its children; paths live on the stack of the reading functions (or as
// temporaries within one expression), which guarantees that.
struct Path {
  const Path* parent = nullptr;
  std::string_view key;  // a member name; empty for an array element (or the root)
  size_t index = 0;
  bool isIndex = false;

  Path operator[](size_t i) const { return Path{this, {}, i, true}; }
  Path dot(std::string_view k) const { return Path{this, k, 0, false}; }

  std::string str() const {
    std::string head = parent ? parent->str() : std::string();
    if (isIndex) return head + "[" + std::to_string(index) + "]";
    if (head.empty()) return std::string(key);
    return key.empty() ? head : head + "." + std::string(key);
  }
};

// Thrown inside the reader only, caught by parseNativeModel: the message is
// "PATH: problem" (or just "problem" at the top).
struct FieldError {
  std::string message;
};

[[noreturn]] inline void fail(const Path& path, const std::string& problem) {
  const std::string where = path.str();
  throw FieldError{where.empty() ? problem : where + ": " + problem};
}

inline std::string describe(const Json& j) {
  if (j.is_number_float()) return "a number with a fraction";
  if (j.is_number()) return "an integer";
  if (j.is_string()) return "a string";
  if (j.is_boolean()) return "a boolean";
  if (j.is_null()) return "null";
  if (j.is_array()) return "an array";
  return "an object";
}

inline const Json& field(const Json& object, const Path& at, std::string_view key) {
  auto it = object.find(key);
  if (it == object.end()) fail(at.dot(key), "missing field");
  return *it;
}

inline const Json* optionalField(const Json& object, std::string_view key) {
  auto it = object.find(key);
  return it == object.end() ? nullptr : &*it;
}

inline void requireObject(const Json& j, const Path& at, std::initializer_list<std::string_view> allowed) {
  if (!j.is_object()) fail(at, "expected an object, got " + describe(j));
  for (const auto& item : j.items()) {
    bool known = false;
    for (std::string_view k : allowed) known = known || item.key() == k;
    if (!known) {
      std::string list;
      for (std::string_view k : allowed) list += (list.empty() ? "" : ", ") + std::string(k);
      fail(at.dot(item.key()), "unknown field (expected: " + list + ")");
    }
  }
}

// An array of at most `max` elements; `what` names the elements in the message.
inline const Json& requireArray(const Json& j, const Path& at, uint64_t max, std::string_view what) {
  if (!j.is_array()) fail(at, "expected an array, got " + describe(j));
  if (j.size() > max) fail(at, fmt::format("{} {}, more than the limit of {}", j.size(), what, max));
  return j;
}

inline int64_t readInteger(const Json& j, const Path& at, int64_t lo, int64_t hi) {
  if (!j.is_number_integer()) fail(at, "expected an integer, got " + describe(j));
  bool inRange = false;
  int64_t value = 0;
  if (j.is_number_unsigned()) {
    const uint64_t u = j.get<uint64_t>();
    inRange = u <= static_cast<uint64_t>(hi);
    value = inRange ? static_cast<int64_t>(u) : hi;
  } else {
    value = j.get<int64_t>();
    inRange = value >= lo && value <= hi;
  }
  if (!inRange) fail(at, fmt::format("{} is out of range ({} to {})", j.dump(), lo, hi));
  return value;
}

inline float readFloat(const Json& j, const Path& at) {
  if (!j.is_number()) fail(at, "expected a number, got " + describe(j));
  const double d = j.get<double>();
  const double magnitude = std::fabs(d);
  if (!std::isfinite(d)) fail(at, "is not a finite number");
  if (magnitude > double{FLT_MAX}) {
    // Values up to half an ulp above FLT_MAX round to it (as the text of
    // FLT_MAX itself does); beyond that the value does not fit a float.
    if (magnitude >= double{FLT_MAX} + std::ldexp(1.0, 103)) fail(at, j.dump() + " is out of the float range");
    return d < 0 ? -FLT_MAX : FLT_MAX;
  }
  return static_cast<float>(d);
}

template <int N>
glm::vec<N, float> readVec(const Json& j, const Path& at) {
  if (!j.is_array() || j.size() != N) {
    fail(at, fmt::format("expected an array of {} numbers, got {}", N,
                         j.is_array() ? fmt::format("{} elements", j.size()) : describe(j)));
  }
  glm::vec<N, float> v{};
  for (int i = 0; i < N; ++i) v[i] = readFloat(j[static_cast<size_t>(i)], at[static_cast<size_t>(i)]);
  return v;
}

inline glm::quat readQuat(const Json& j, const Path& at) {
  const glm::vec4 q = readVec<4>(j, at);  // [x, y, z, w]
  return glm::quat(q.w, q.x, q.y, q.z);
}

inline std::string readName(const Json& j, const Path& at, uint32_t maxBytes) {
  if (!j.is_string()) fail(at, "expected a string, got " + describe(j));
  const std::string& s = j.get_ref<const std::string&>();
  if (s.size() > maxBytes) fail(at, fmt::format("longer than the limit of {} bytes", maxBytes));
  return s;
}

inline float readNonNegative(const Json& j, const Path& at) {
  const float v = readFloat(j, at);
  if (v < 0.0f) fail(at, fmt::format("{} is negative", j.dump()));
  return v;
}

}  // namespace skinview::model::json_read
