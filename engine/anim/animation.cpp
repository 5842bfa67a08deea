#include "engine/anim/animation.hpp"

#include <algorithm>
#include <cmath>
#include <unordered_set>

namespace skinview::anim {
namespace {

bool finiteValue(const glm::vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }
bool finiteValue(const glm::quat& q) {
  return std::isfinite(q.x) && std::isfinite(q.y) && std::isfinite(q.z) && std::isfinite(q.w);
}

// The key count, the value count (`perKey` values per key) and the times
// (finite, not decreasing) of one channel; `where` names it.
Result<void> validateKeys(std::span<const float> times, size_t values, size_t perKey, bool cubic,
                          const std::string& where) {
  if (times.size() > kMaxKeysPerChannel) {
    return makeError(where + ": " + std::to_string(times.size()) + " keys; at most " +
                     std::to_string(kMaxKeysPerChannel) + " are supported");
  }
  if (values != times.size() * perKey) {
    return makeError(where + ": " + std::to_string(times.size()) + " key times but " + std::to_string(values) +
                     " values (expected " + std::to_string(times.size() * perKey) +
                     (cubic ? ": in-tangent, value, out-tangent per key)" : ")"));
  }
  for (size_t k = 0; k < times.size(); ++k) {
    if (!std::isfinite(times[k])) return makeError(where + " key " + std::to_string(k) + ": the time is not finite");
    if (k > 0 && times[k] < times[k - 1]) {
      return makeError(where + " key " + std::to_string(k) + ": time " + std::to_string(times[k]) +
                       " is before the previous key's " + std::to_string(times[k - 1]) +
                       " (key times must not decrease)");
    }
  }
  return {};
}

template <typename T>
Result<void> validateChannel(const Channel<T>& c, const std::string& where) {
  const bool cubic = c.interpolation == Interpolation::CubicSpline;
  const size_t perKey = cubic ? 3 : 1;
  if (auto ok = validateKeys(c.times, c.values.size(), perKey, cubic, where); !ok) return ok;
  for (size_t v = 0; v < c.values.size(); ++v) {
    if (!finiteValue(c.values[v])) {
      return makeError(where + " key " + std::to_string(v / perKey) + ": a value is not finite");
    }
  }
  return {};
}

template <typename T>
float lastTime(const Channel<T>& c) {
  return c.times.empty() ? 0.0f : c.times.back();
}

// glTF 2.0 cubic Hermite spline between keys i and i + 1 at alpha in [0, 1];
// tangents are scaled by the interval's duration dt.
template <typename T>
T hermite(const Channel<T>& c, size_t i, float alpha, float dt) {
  const float t = alpha, t2 = t * t, t3 = t2 * t;
  const T& v0 = c.values[3 * i + 1];
  const T& b0 = c.values[3 * i + 2];       // out-tangent of key i
  const T& a1 = c.values[3 * (i + 1)];     // in-tangent of key i + 1
  const T& v1 = c.values[3 * (i + 1) + 1];
  return (2.0f * t3 - 3.0f * t2 + 1.0f) * v0 + (t3 - 2.0f * t2 + t) * dt * b0 + (-2.0f * t3 + 3.0f * t2) * v1 +
         (t3 - t2) * dt * a1;
}

template <typename T>
const T& keyValue(const Channel<T>& c, size_t k) {
  return c.interpolation == Interpolation::CubicSpline ? c.values[3 * k + 1] : c.values[k];
}

glm::vec3 sampleVec(const Channel<glm::vec3>& c, float time, size_t& cursor) {
  const KeyInterval k = findInterval(c.times, time, cursor);
  if (k.next == k.index || c.interpolation == Interpolation::Step) return keyValue(c, k.index);
  if (c.interpolation == Interpolation::Linear) return glm::mix(c.values[k.index], c.values[k.next], k.alpha);
  return hermite(c, k.index, k.alpha, c.times[k.next] - c.times[k.index]);
}

glm::quat sampleQuat(const Channel<glm::quat>& c, float time, size_t& cursor) {
  const KeyInterval k = findInterval(c.times, time, cursor);
  if (k.next == k.index || c.interpolation == Interpolation::Step) return glm::normalize(keyValue(c, k.index));
  if (c.interpolation == Interpolation::Linear) return slerpShortest(c.values[k.index], c.values[k.next], k.alpha);
  return glm::normalize(hermite(c, k.index, k.alpha, c.times[k.next] - c.times[k.index]));
}

}  // namespace

const char* interpolationName(Interpolation interpolation) {
  switch (interpolation) {
    case Interpolation::Step: return "STEP";
    case Interpolation::Linear: return "LINEAR";
    case Interpolation::CubicSpline: return "CUBICSPLINE";
  }
  return "?";
}

size_t Animation::keyCount() const {
  size_t n = 0;
  for (const Track& t : tracks) n += t.rotation.keyCount() + t.translation.keyCount() + t.scale.keyCount();
  for (const MorphTrack& t : morphTracks) n += t.times.size();
  return n;
}

Result<Animation> buildAnimation(const RawAnimation& raw, const Skeleton& skeleton,
                                 std::span<const uint32_t> morphTargets) {
  const std::string label = "animation '" + raw.name + "'";
  if (!std::isfinite(raw.duration) || raw.duration < 0.0f) {
    return makeError(label + ": the duration " + std::to_string(raw.duration) + " is not a finite value >= 0");
  }
  Animation a;
  a.name = raw.name;
  float end = 0.0f;
  std::unordered_set<uint32_t> animated;
  for (size_t t = 0; t < raw.tracks.size(); ++t) {
    const RawTrack& track = raw.tracks[t];
    const std::string where = label + ", track " + std::to_string(t) + " (bone '" + track.bone + "')";
    std::optional<uint32_t> bone = skeleton.findBone(track.bone);
    if (!bone) return makeError(where + ": the skeleton has no bone of that name");
    if (!animated.insert(*bone).second) return makeError(where + ": a second track for the same bone");
    if (auto ok = validateChannel(track.rotation, where + ", rotation"); !ok) return ok.failure();
    if (auto ok = validateChannel(track.translation, where + ", translation"); !ok) return ok.failure();
    if (auto ok = validateChannel(track.scale, where + ", scale"); !ok) return ok.failure();
    for (size_t v = 0; v < track.rotation.values.size(); ++v) {
      const bool isTangent = track.rotation.interpolation == Interpolation::CubicSpline && v % 3 != 1;
      if (!isTangent && glm::length(track.rotation.values[v]) < 1e-6f) {
        return makeError(where + ", rotation key " + std::to_string(track.rotation.interpolation == Interpolation::CubicSpline ? v / 3 : v) +
                         ": a zero quaternion is no rotation");
      }
    }
    Track runtime{*bone, track.rotation, track.translation, track.scale};
    if (runtime.rotation.interpolation != Interpolation::CubicSpline) {
      for (glm::quat& q : runtime.rotation.values) q = glm::normalize(q);
    }
    end = std::max({end, lastTime(track.rotation), lastTime(track.translation), lastTime(track.scale)});
    a.tracks.push_back(std::move(runtime));
  }
  std::unordered_set<uint32_t> morphed;
  for (size_t t = 0; t < raw.morphTracks.size(); ++t) {
    const MorphTrack& track = raw.morphTracks[t];
    const std::string where = label + ", morph weights track " + std::to_string(t);
    if (track.set >= morphTargets.size()) {
      return makeError(where + ": morph set " + std::to_string(track.set) + " does not exist (the model has " +
                       std::to_string(morphTargets.size()) + ")");
    }
    if (!morphed.insert(track.set).second) return makeError(where + ": a second track for morph set " + std::to_string(track.set));
    if (track.targets != morphTargets[track.set]) {
      return makeError(where + ": " + std::to_string(track.targets) + " weights per key; morph set " +
                       std::to_string(track.set) + " has " + std::to_string(morphTargets[track.set]) + " targets");
    }
    const bool cubic = track.interpolation == Interpolation::CubicSpline;
    const size_t perKey = size_t{track.targets} * (cubic ? 3 : 1);
    if (auto ok = validateKeys(track.times, track.values.size(), perKey, false, where); !ok) return ok.failure();
    for (size_t v = 0; v < track.values.size(); ++v) {
      if (!std::isfinite(track.values[v])) {
        return makeError(where + " key " + std::to_string(v / perKey) + ": a weight is not finite");
      }
    }
    if (!track.times.empty()) end = std::max(end, track.times.back());
    a.morphTracks.push_back(track);
  }
  a.duration = raw.duration > 0.0f ? std::max(raw.duration, end) : end;
  return a;
}

Result<void> sampleMorphWeights(const Animation& animation, float time, SamplingCache& cache,
                                std::span<const uint32_t> firstWeight, std::span<float> weights) {
  cache.morphCursors.resize(animation.morphTracks.size(), 0);
  for (size_t m = 0; m < animation.morphTracks.size(); ++m) {
    const MorphTrack& track = animation.morphTracks[m];
    if (track.set >= firstWeight.size() || size_t{firstWeight[track.set]} + track.targets > weights.size()) {
      return makeError("sampleMorphWeights: morph set " + std::to_string(track.set) + " is outside the weights");
    }
    if (track.times.empty()) continue;
    float* out = weights.data() + firstWeight[track.set];
    const size_t n = track.targets;
    const KeyInterval k = findInterval(track.times, time, cache.morphCursors[m]);
    const bool cubic = track.interpolation == Interpolation::CubicSpline;
    const auto value = [&](size_t key, size_t i) { return track.values[(cubic ? 3 * key + 1 : key) * n + i]; };
    if (k.next == k.index || track.interpolation == Interpolation::Step) {
      for (size_t i = 0; i < n; ++i) out[i] = value(k.index, i);
    } else if (!cubic) {
      for (size_t i = 0; i < n; ++i) out[i] = value(k.index, i) + (value(k.next, i) - value(k.index, i)) * k.alpha;
    } else {
      const float t = k.alpha, t2 = t * t, t3 = t2 * t;
      const float dt = track.times[k.next] - track.times[k.index];
      for (size_t i = 0; i < n; ++i) {
        const float v0 = value(k.index, i), v1 = value(k.next, i);
        const float b0 = track.values[(3 * k.index + 2) * n + i];  // out-tangent of key index
        const float a1 = track.values[(3 * k.next) * n + i];       // in-tangent of key next
        out[i] = (2.0f * t3 - 3.0f * t2 + 1.0f) * v0 + (t3 - 2.0f * t2 + t) * dt * b0 + (-2.0f * t3 + 3.0f * t2) * v1 +
                 (t3 - t2) * dt * a1;
      }
    }
  }
  return {};
}

KeyInterval findInterval(std::span<const float> times, float time, size_t& cursor) {
  const size_t n = times.size();
  if (n == 0 || !(time > times[0])) {  // before or at the first key (and NaN) hold it
    cursor = 0;
    return {0, 0, 0.0f};
  }
  if (time >= times[n - 1]) {
    cursor = n - 1;
    return {n - 1, n - 1, 0.0f};
  }
  // Find i with times[i] <= time < times[i + 1]: a few steps forward from the
  // cursor (forward playback), else binary search.
  size_t i = cursor < n - 1 && times[cursor] <= time ? cursor : n;
  for (int step = 0; i < n - 1 && step < 4 && !(time < times[i + 1]); ++step) ++i;
  if (i >= n - 1 || !(times[i] <= time && time < times[i + 1])) {
    i = static_cast<size_t>(std::upper_bound(times.begin(), times.end(), time) - times.begin()) - 1;
  }
  cursor = i;
  const float span = times[i + 1] - times[i];  // > 0: time lies in [times[i], times[i+1])
  return {i, i + 1, (time - times[i]) / span};
}

Result<void> sampleAnimation(const Animation& animation, const Skeleton& skeleton, float time,
                             SamplingCache& cache, std::span<Transform> local) {
  if (local.size() != skeleton.boneCount()) {
    return makeError("sampleAnimation: the pose has " + std::to_string(local.size()) + " bones, the skeleton " +
                     std::to_string(skeleton.boneCount()));
  }
  cache.cursors.resize(animation.tracks.size() * 3, 0);
  std::copy(skeleton.bindPose.begin(), skeleton.bindPose.end(), local.begin());
  for (size_t t = 0; t < animation.tracks.size(); ++t) {
    const Track& track = animation.tracks[t];
    if (track.bone >= local.size()) return makeError("sampleAnimation: a track's bone is outside the skeleton");
    Transform& out = local[track.bone];
    if (!track.rotation.empty()) out.rotation = sampleQuat(track.rotation, time, cache.cursors[3 * t]);
    if (!track.translation.empty()) out.translation = sampleVec(track.translation, time, cache.cursors[3 * t + 1]);
    if (!track.scale.empty()) out.scale = sampleVec(track.scale, time, cache.cursors[3 * t + 2]);
  }
  return {};
}

double playbackTime(double time, double duration, PlaybackMode mode) {
  if (!(duration > 0.0) || !std::isfinite(time) || !std::isfinite(duration)) return 0.0;
  switch (mode) {
    case PlaybackMode::Clamp:
      return std::clamp(time, 0.0, duration);
    case PlaybackMode::Loop: {
      double t = std::fmod(time, duration);
      if (t < 0.0) t += duration;
      return duration - t < 1e-9 * std::max(1.0, duration) ? 0.0 : t;
    }
    case PlaybackMode::PingPong: {
      double t = std::fmod(time, 2.0 * duration);
      if (t < 0.0) t += 2.0 * duration;
      return t <= duration ? t : 2.0 * duration - t;
    }
  }
  return 0.0;
}

}  // namespace skinview::anim
