#pragma once
// Keyframe animations: raw (bones named, as authored or imported) and runtime
// (bones by index, validated), and sampling them at a time.
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include "engine/anim/skeleton.hpp"
#include "engine/anim/transform.hpp"
#include "engine/util/result.hpp"

namespace skinview::anim {

inline constexpr uint32_t kMaxKeysPerChannel = 1u << 20;

enum class Interpolation { Step, Linear, CubicSpline };
const char* interpolationName(Interpolation interpolation);

// One animated property of one bone. times are seconds, non-decreasing (a
// repeated time is a jump). For CubicSpline, values holds three entries per
// key, as glTF stores them: in-tangent, value, out-tangent.
template <typename T>
struct Channel {
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;
  std::vector<T> values;

  bool empty() const { return times.empty(); }
  size_t keyCount() const { return times.size(); }
};

struct RawTrack {
  std::string bone;  // names a bone of the skeleton
  Channel<glm::quat> rotation;
  Channel<glm::vec3> translation;
  Channel<glm::vec3> scale;
};

// The weights of one morph set (scene/morph.hpp: the targets of one mesh
// instance) over time, glTF's "weights" channel: `targets` values per key, key
// after key; for CubicSpline three groups of `targets` per key (in-tangents,
// values, out-tangents), as glTF stores them.
struct MorphTrack {
  uint32_t set = 0;      // index of the morph set
  uint32_t targets = 0;  // weights per key
  Interpolation interpolation = Interpolation::Linear;
  std::vector<float> times;
  std::vector<float> values;
};

struct RawAnimation {
  std::string name;
  float duration = 0.0f;  // seconds; 0 means the last key time
  std::vector<RawTrack> tracks;
  std::vector<MorphTrack> morphTracks;
};

// The runtime animation: one track per animated bone, by index.
struct Track {
  uint32_t bone = 0;
  Channel<glm::quat> rotation;
  Channel<glm::vec3> translation;
  Channel<glm::vec3> scale;
};

struct Animation {
  std::string name;
  float duration = 0.0f;  // seconds, >= every key time
  std::vector<Track> tracks;
  std::vector<MorphTrack> morphTracks;  // validated: sets exist, counts match

  size_t keyCount() const;
};

// Checks every track against `skeleton` and builds the runtime form: each
// track names an existing bone, at most one track per bone; times finite and
// non-decreasing; value counts match (x3 for CubicSpline); values finite;
// rotation keys non-zero (they are normalised); at most kMaxKeysPerChannel
// keys. Messages name the animation, the bone, the channel and the key.
// `morphTargets` gives each morph set's target count: a morph track must name
// a set and carry that many weights per key, times as for the other channels,
// finite values; at most one track per set.
Result<Animation> buildAnimation(const RawAnimation& raw, const Skeleton& skeleton,
                                 std::span<const uint32_t> morphTargets = {});

// The key interval holding `time` in non-decreasing `times`: sampling
// interpolates from key `index` to `index + 1` by `alpha` in [0, 1]. Before
// the first key: index 0, alpha 0; at or after the last: the last key with
// alpha 0 (and next == index). `cursor` is a hint from the previous call, so
// that forward playback costs O(1) amortised; the result is the same with any
// cursor. Requires times non-empty.
struct KeyInterval {
  size_t index = 0;
  size_t next = 0;
  float alpha = 0.0f;
};
KeyInterval findInterval(std::span<const float> times, float time, size_t& cursor);

// Per-animation sampling state: one cursor per channel of each track.
struct SamplingCache {
  std::vector<size_t> cursors;  // 3 per track; sized by sampleAnimation
  std::vector<size_t> morphCursors;  // 1 per morph track; sized by sampleMorphWeights
};

// The local pose at `time` (seconds, clamped to the keys: before the first and
// after the last key the end key holds). Bones without a track, and channels
// without keys, take the skeleton's bind pose. `local` has one entry per bone.
Result<void> sampleAnimation(const Animation& animation, const Skeleton& skeleton, float time,
                             SamplingCache& cache, std::span<Transform> local);

// The morph weights at `time` (clamped to the keys, as sampleAnimation):
// each morph track writes its set's weights at weights[firstWeight[set] ...];
// weights of sets without a track are left as they are (the caller fills in
// the defaults first). CubicSpline interpolates each weight like a glTF
// scalar channel (Hermite, tangents scaled by the key interval).
Result<void> sampleMorphWeights(const Animation& animation, float time, SamplingCache& cache,
                                std::span<const uint32_t> firstWeight, std::span<float> weights);

enum class PlaybackMode { Loop, Clamp, PingPong };

// The animation time, in [0, duration], for a playback clock `time` (seconds,
// any value; 0 when it is not finite or the duration is not positive). Loop:
// a clock a rounding error (1e-9 of the duration) short of a whole number of
// loops is the start, as a clock that adds frame steps up to the loop's end
// means it. The viewer's clock runs through this.
double playbackTime(double time, double duration, PlaybackMode mode);

}  // namespace skinview::anim
