#pragma once
// A four-component single-precision register value, as the vs_1_1 hardware kept them.
namespace vs11 {

struct Vec4 {
  float x = 0.0f;
  float y = 0.0f;
  float z = 0.0f;
  float w = 0.0f;

  // Component access by number 0..3 (x, y, z, w); out-of-range numbers are a caller bug.
  float& operator[](unsigned i) { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
  float operator[](unsigned i) const { return i == 0 ? x : i == 1 ? y : i == 2 ? z : w; }
  friend bool operator==(const Vec4&, const Vec4&) = default;
};

}  // namespace vs11
