#pragma once
// Exact comparison of SkinnedModels for the format tests: every float by its
// bits (so -0 differs from 0 and a rounding shows), the first difference named.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <string>

#include <fmt/core.h>

#include "engine/scene/skinned_model.hpp"

namespace skinview::testing {

inline bool sameFloat(float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b); }

template <int N>
bool sameVec(const glm::vec<N, float>& a, const glm::vec<N, float>& b) {
  for (int i = 0; i < N; ++i) {
    if (!sameFloat(a[i], b[i])) return false;
  }
  return true;
}

inline bool sameQuat(const glm::quat& a, const glm::quat& b) {
  return sameFloat(a.x, b.x) && sameFloat(a.y, b.y) && sameFloat(a.z, b.z) && sameFloat(a.w, b.w);
}

template <typename T, typename Same>
std::string compareChannel(const anim::Channel<T>& a, const anim::Channel<T>& b, const std::string& what, Same same) {
  if (a.times.size() != b.times.size()) return fmt::format("{}: {} vs {} keys", what, a.times.size(), b.times.size());
  if (a.values.size() != b.values.size()) return what + ": value counts differ";
  // The interpolation of a channel without keys means nothing.
  if (!a.empty() && a.interpolation != b.interpolation) return what + ": interpolation differs";
  for (size_t k = 0; k < a.times.size(); ++k) {
    if (!sameFloat(a.times[k], b.times[k])) return fmt::format("{}: time {} differs", what, k);
  }
  for (size_t k = 0; k < a.values.size(); ++k) {
    if (!same(a.values[k], b.values[k])) return fmt::format("{}: value {} differs", what, k);
  }
  return {};
}

// Empty when `a` and `b` hold the same model; else the first difference.
inline std::string compareModels(const scene::SkinnedModel& a, const scene::SkinnedModel& b) {
  if (a.name != b.name) return "name: '" + a.name + "' vs '" + b.name + "'";
  const auto& ab = a.skeleton.bones;
  const auto& bb = b.skeleton.bones;
  if (ab.size() != bb.size()) return fmt::format("bone count: {} vs {}", ab.size(), bb.size());
  for (size_t i = 0; i < ab.size(); ++i) {
    const std::string what = fmt::format("bone {} ('{}')", i, ab[i].name);
    if (ab[i].name != bb[i].name) return what + ": name differs";
    if (ab[i].parent != bb[i].parent) return what + ": parent differs";
    if (!sameFloat(ab[i].length, bb[i].length)) return what + ": length differs";
    if (!sameQuat(ab[i].bind.rotation, bb[i].bind.rotation)) return what + ": rotation differs";
    if (!sameVec<3>(ab[i].bind.translation, bb[i].bind.translation)) return what + ": translation differs";
    if (!sameVec<3>(ab[i].bind.scale, bb[i].bind.scale)) return what + ": scale differs";
  }
  if (a.skeleton.inverseBind.size() != b.skeleton.inverseBind.size()) return "inverse bind counts differ";
  const auto& av = a.mesh.vertices;
  const auto& bv = b.mesh.vertices;
  if (av.size() != bv.size()) return fmt::format("vertex count: {} vs {}", av.size(), bv.size());
  for (size_t i = 0; i < av.size(); ++i) {
    const std::string what = fmt::format("vertex {}", i);
    if (!sameVec<3>(av[i].position, bv[i].position)) return what + ": position differs";
    if (!sameVec<3>(av[i].normal, bv[i].normal)) return what + ": normal differs";
    if (!sameVec<2>(av[i].texcoord, bv[i].texcoord)) return what + ": texcoord differs";
    if (a.mesh.influences != b.mesh.influences) {
      return fmt::format("influence slots: {} vs {}", a.mesh.influences, b.mesh.influences);
    }
    if (!std::ranges::equal(a.mesh.jointsOf(i), b.mesh.jointsOf(i))) return what + ": joints differ";
    for (size_t k = 0; k < a.mesh.influences; ++k) {
      if (!sameFloat(a.mesh.weightsOf(i)[k], b.mesh.weightsOf(i)[k])) return fmt::format("{}: weight {} differs", what, k);
    }
  }
  if (a.mesh.indices != b.mesh.indices) return "triangle indices differ";
  if (a.animations.size() != b.animations.size()) return "animation counts differ";
  for (size_t n = 0; n < a.animations.size(); ++n) {
    const anim::RawAnimation& x = a.animations[n];
    const anim::RawAnimation& y = b.animations[n];
    const std::string what = fmt::format("animation {} ('{}')", n, x.name);
    if (x.name != y.name) return what + ": name differs";
    if (!sameFloat(x.duration, y.duration)) return what + ": duration differs";
    if (x.tracks.size() != y.tracks.size()) return what + ": track counts differ";
    for (size_t t = 0; t < x.tracks.size(); ++t) {
      const std::string tw = fmt::format("{} track {} ('{}')", what, t, x.tracks[t].bone);
      if (x.tracks[t].bone != y.tracks[t].bone) return tw + ": bone differs";
      std::string d = compareChannel(x.tracks[t].rotation, y.tracks[t].rotation, tw + " rotation", sameQuat);
      if (d.empty())
        d = compareChannel(x.tracks[t].translation, y.tracks[t].translation, tw + " translation", sameVec<3>);
      if (d.empty()) d = compareChannel(x.tracks[t].scale, y.tracks[t].scale, tw + " scale", sameVec<3>);
      if (!d.empty()) return d;
    }
  }
  return {};
}

}  // namespace skinview::testing
