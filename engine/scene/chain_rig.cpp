#include "engine/scene/chain_rig.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include <glm/gtc/quaternion.hpp>

namespace skinview::scene {
namespace {

constexpr float kSegment = 0.1f;  // bone length, scene units
constexpr float kRadius = 0.12f;  // thick enough that goldens are not thin-line pictures
constexpr float kDuration = 2.0f;
constexpr float kPi = 3.14159265358979f;

}  // namespace

SkinnedModel makeChainRig(uint32_t bones, uint32_t ringsPerBone, uint32_t sides) {
  bones = std::max(bones, 2u);
  ringsPerBone = std::max(ringsPerBone, 1u);
  sides = std::max(sides, 3u);
  SkinnedModel m;
  m.name = "chain" + std::to_string(bones);
  for (uint32_t b = 0; b < bones; ++b) {
    anim::RawBone bone;
    bone.name = "segment_" + std::to_string(b);
    bone.parent = static_cast<int32_t>(b) - 1;
    bone.length = kSegment;
    bone.bind.translation = b == 0 ? glm::vec3(0.0f) : anim::nativeChildTranslation(kSegment, glm::vec3(0.0f));
    m.skeleton.bones.push_back(bone);
  }
  // Rings from y = 0 to the tip. A ring at height y lies in bone floor(y / L);
  // it blends with the neighbouring bone toward whichever joint is nearer,
  // 0.5 / 0.5 at a joint, 1 at a segment's middle.
  const uint32_t rings = bones * ringsPerBone + 1;
  for (uint32_t r = 0; r < rings; ++r) {
    const float y = kSegment * static_cast<float>(r) / static_cast<float>(ringsPerBone);
    const float u = y / kSegment;  // in bone lengths
    const uint32_t bone = std::min(static_cast<uint32_t>(u), bones - 1);
    const float within = u - static_cast<float>(bone);  // 0..1 along the bone
    uint16_t other = static_cast<uint16_t>(bone);
    float share = 0.0f;  // the other bone's weight
    if (within < 0.5f && bone > 0) {
      other = static_cast<uint16_t>(bone - 1);
      share = 0.5f - within;
    } else if (within > 0.5f && bone + 1 < bones) {
      other = static_cast<uint16_t>(bone + 1);
      share = within - 0.5f;
    }
    for (uint32_t s = 0; s < sides; ++s) {
      const float a = 2.0f * kPi * static_cast<float>(s) / static_cast<float>(sides);
      SkinnedVertex v;
      v.normal = glm::vec3(std::cos(a), 0.0f, std::sin(a));
      v.position = glm::vec3(kRadius * v.normal.x, y, kRadius * v.normal.z);
      v.texcoord = glm::vec2(static_cast<float>(s) / static_cast<float>(sides), u / static_cast<float>(bones));
      m.mesh.addVertex(v, {static_cast<uint16_t>(bone), share == 0.0f ? uint16_t{0} : other, 0, 0},
                       {1.0f - share, share, 0.0f, 0.0f});
    }
  }
  for (uint32_t r = 0; r + 1 < rings; ++r) {
    for (uint32_t s = 0; s < sides; ++s) {
      const uint32_t a = r * sides + s, b = r * sides + (s + 1) % sides;
      const uint32_t c = a + sides, d = b + sides;
      // Counter-clockwise seen from outside (normals point out).
      m.mesh.indices.insert(m.mesh.indices.end(), {a, c, b, b, c, d});
    }
  }
  // The wave: joint b bends about z by 12 degrees * sin(2 pi (t / T - b / 16)).
  anim::RawAnimation wave;
  wave.name = "wave";
  wave.duration = kDuration;
  const int keys = 21;
  for (uint32_t b = 1; b < bones; ++b) {
    anim::RawTrack track;
    track.bone = m.skeleton.bones[b].name;
    for (int k = 0; k < keys; ++k) {
      const float t = kDuration * static_cast<float>(k) / static_cast<float>(keys - 1);
      const float angle = glm::radians(12.0f) * std::sin(2.0f * kPi * (t / kDuration - static_cast<float>(b) / 16.0f));
      track.rotation.times.push_back(t);
      track.rotation.values.push_back(glm::angleAxis(angle, glm::vec3(0.0f, 0.0f, 1.0f)));
    }
    wave.tracks.push_back(std::move(track));
  }
  m.animations.push_back(std::move(wave));
  return m;
}

SkinnedModel makeChainRigWithVertices(uint32_t bones, size_t vertices) {
  bones = std::max(bones, 2u);
  vertices = std::clamp<size_t>(vertices, 1, kMaxChainVertices);
  const double perBone = static_cast<double>(vertices) / static_cast<double>(bones);
  const uint32_t sides = std::max(8u, static_cast<uint32_t>(std::sqrt(perBone)));
  const uint32_t ringsPerBone = std::max(1u, static_cast<uint32_t>(std::ceil(perBone / sides)));
  return makeChainRig(bones, ringsPerBone, sides);
}

}  // namespace skinview::scene
