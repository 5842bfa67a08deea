#include "engine/scene/arm.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <glm/gtc/constants.hpp>
#include <glm/gtc/quaternion.hpp>

namespace skinview::scene {
namespace {

// Dimensions in scene units (about metres / 2.5). In the bind pose the arm is
// outstretched along +x: the root bone is turned -90 degrees about z, so every
// bone's local +y is world +x and its local z is world z.
constexpr float kUpperArm = 1.0f, kForearm = 0.9f, kHand = 0.26f;
constexpr float kFingerSegments[3] = {0.12f, 0.075f, 0.055f};
constexpr float kFingerZ[4] = {-0.105f, -0.035f, 0.035f, 0.105f};  // knuckle positions across the hand
constexpr float kFlexDegrees = 100.0f;                               // slightly past a right angle
constexpr float kCurlDegrees[3] = {75.0f, 90.0f, 70.0f};             // per finger segment, in the fist
constexpr float kDuration = 4.0f;                                    // seconds per flex-and-relax
constexpr uint32_t kSides = 24;

enum Bone : uint16_t { kUpper = 0, kFore = 1, kHandBone = 2, kFirstFinger = 3 };
uint16_t fingerBone(int finger, int segment) { return static_cast<uint16_t>(kFirstFinger + finger * 3 + segment); }

float smoothstep(float edge0, float edge1, float x) {
  const float t = std::clamp((x - edge0) / (edge1 - edge0), 0.0f, 1.0f);
  return t * t * (3.0f - 2.0f * t);
}

// Blend weights along one straight part, from the positions of its joints:
// around each joint at x_j (half-width h_j) the weight passes smoothly from the
// bone before to the bone after, exactly 0.5/0.5 at the joint.
struct Joint {
  float x;
  float halfWidth;
};
// Appends `v` to `mesh` with its weights.
void addWeighted(SkinnedMesh& mesh, float x, const std::vector<uint16_t>& bones, const std::vector<Joint>& joints,
                 const SkinnedVertex& v) {
  // bones.size() == joints.size() + 1; at most two bones influence a vertex here.
  size_t k = 0;
  while (k < joints.size() && x > joints[k].x + joints[k].halfWidth) ++k;
  if (k < joints.size() && x >= joints[k].x - joints[k].halfWidth) {
    const float t = smoothstep(joints[k].x - joints[k].halfWidth, joints[k].x + joints[k].halfWidth, x);
    mesh.addVertex(v, {bones[k], bones[k + 1], 0, 0}, {1.0f - t, t, 0.0f, 0.0f});
  } else {
    mesh.addVertex(v, {bones[k], 0, 0, 0}, {1.0f, 0.0f, 0.0f, 0.0f});
  }
}

// One straight part along +x: elliptical rings (radius ry in y, rz in z, around
// z = zc) from x0 to x1 with rounded caps, appended to `mesh`.
struct RingSpec {
  float x, ry, rz;
};
void addPart(SkinnedMesh& mesh, float zc, const std::vector<RingSpec>& body, uint32_t capRings,
             const std::vector<uint16_t>& bones, const std::vector<Joint>& joints) {
  std::vector<RingSpec> rings;
  std::vector<float> tilt;  // normal's x component
  const RingSpec first = body.front(), last = body.back();
  for (uint32_t k = 0; k < capRings; ++k) {
    const float phi = glm::half_pi<float>() * static_cast<float>(capRings - k) / static_cast<float>(capRings + 1);
    rings.push_back({first.x - first.ry * std::sin(phi), first.ry * std::cos(phi), first.rz * std::cos(phi)});
    tilt.push_back(-std::sin(phi));
  }
  for (const RingSpec& r : body) {
    rings.push_back(r);
    tilt.push_back(0.0f);
  }
  for (uint32_t k = 0; k < capRings; ++k) {
    const float phi = glm::half_pi<float>() * static_cast<float>(k + 1) / static_cast<float>(capRings + 1);
    rings.push_back({last.x + last.ry * std::sin(phi), last.ry * std::cos(phi), last.rz * std::cos(phi)});
    tilt.push_back(std::sin(phi));
  }

  const uint32_t base = static_cast<uint32_t>(mesh.vertices.size());
  auto vertexAt = [&](glm::vec3 p, glm::vec3 n) {
    SkinnedVertex v;
    v.position = p;
    v.normal = glm::normalize(n);
    v.texcoord = {(p.x - first.x) / (last.x - first.x + 1e-6f), 0.0f};
    addWeighted(mesh, p.x, bones, joints, v);
  };
  vertexAt({first.x - first.ry, 0.0f, zc}, {-1.0f, 0.0f, 0.0f});
  for (size_t r = 0; r < rings.size(); ++r) {
    for (uint32_t s = 0; s < kSides; ++s) {
      const float a = glm::two_pi<float>() * static_cast<float>(s) / static_cast<float>(kSides);
      const float c = std::cos(a), sn = std::sin(a);
      const glm::vec3 p{rings[r].x, rings[r].ry * c, zc + rings[r].rz * sn};
      // Ellipse normal in the ring plane, tilted along x on the caps.
      glm::vec3 radial = glm::normalize(glm::vec3(0.0f, c / std::max(rings[r].ry, 1e-6f), sn / std::max(rings[r].rz, 1e-6f)));
      const float t = tilt[r];
      vertexAt(p, radial * std::sqrt(1.0f - t * t) + glm::vec3(t, 0.0f, 0.0f));
      mesh.vertices.back().texcoord.y = static_cast<float>(s) / static_cast<float>(kSides);
    }
  }
  vertexAt({last.x + last.ry, 0.0f, zc}, {1.0f, 0.0f, 0.0f});

  // Winding: rings advance along +x and sides turn from +y toward +z, so
  // (ring r, s), (r, s+1), (r+1, s+1) is counter-clockwise seen from outside
  // (tests/anim/arm_test.cpp checks every face against its normals).
  const uint32_t ringCount = static_cast<uint32_t>(rings.size());
  const uint32_t endPole = static_cast<uint32_t>(mesh.vertices.size() - 1);
  auto at = [&](uint32_t ring, uint32_t side) { return base + 1 + ring * kSides + side % kSides; };
  for (uint32_t s = 0; s < kSides; ++s) mesh.indices.insert(mesh.indices.end(), {base, at(0, s + 1), at(0, s)});
  for (uint32_t r = 0; r + 1 < ringCount; ++r) {
    for (uint32_t s = 0; s < kSides; ++s) {
      const uint32_t a = at(r, s), b = at(r, s + 1), c = at(r + 1, s), d = at(r + 1, s + 1);
      mesh.indices.insert(mesh.indices.end(), {a, b, d, a, d, c});
    }
  }
  for (uint32_t s = 0; s < kSides; ++s) {
    mesh.indices.insert(mesh.indices.end(), {endPole, at(ringCount - 1, s), at(ringCount - 1, s + 1)});
  }
}

anim::RawSkeleton makeSkeleton() {
  anim::RawSkeleton s;
  auto add = [&](const char* name, int32_t parent, float length, glm::vec3 offset, glm::quat rotation) {
    anim::RawBone b;
    b.name = name;
    b.parent = parent;
    b.length = length;
    const float parentLength = parent < 0 ? 0.0f : s.bones[static_cast<size_t>(parent)].length;
    b.bind.translation = anim::nativeChildTranslation(parentLength, offset);
    b.bind.rotation = rotation;
    s.bones.push_back(b);
  };
  const glm::quat identity(1.0f, 0.0f, 0.0f, 0.0f);
  add("upper_arm", -1, kUpperArm, glm::vec3(0.0f), glm::angleAxis(-glm::half_pi<float>(), glm::vec3(0, 0, 1)));
  add("forearm", kUpper, kForearm, glm::vec3(0.0f), identity);
  add("hand", kFore, kHand, glm::vec3(0.0f), identity);
  static const char* names[4][3] = {{"index_1", "index_2", "index_3"},
                                    {"middle_1", "middle_2", "middle_3"},
                                    {"ring_1", "ring_2", "ring_3"},
                                    {"little_1", "little_2", "little_3"}};
  for (int f = 0; f < 4; ++f) {
    add(names[f][0], kHandBone, kFingerSegments[0], glm::vec3(0.0f, 0.0f, kFingerZ[f]), identity);
    add(names[f][1], fingerBone(f, 0), kFingerSegments[1], glm::vec3(0.0f), identity);
    add(names[f][2], fingerBone(f, 1), kFingerSegments[2], glm::vec3(0.0f), identity);
  }
  return s;
}

// The flex: out, up past a right angle while the fist closes, a short hold,
// back down while the hand opens. Keys every 0.1 s of an eased curve, so that
// linear interpolation between them reads as smooth motion.
anim::RawAnimation makeFlex(const anim::RawSkeleton& skeleton) {
  anim::RawAnimation a;
  a.name = "bicep_flex";
  a.duration = kDuration;
  auto amount = [](float t) {  // 0 outstretched .. 1 flexed
    if (t < 1.6f) return smoothstep(0.0f, 1.6f, t);
    if (t < 2.4f) return 1.0f;
    return 1.0f - smoothstep(2.4f, 4.0f, t);
  };
  auto fist = [](float t) {  // the fingers close a little after the flex starts and open before it ends
    if (t < 1.8f) return smoothstep(0.3f, 1.8f, t);
    if (t < 2.3f) return 1.0f;
    return 1.0f - smoothstep(2.3f, 3.7f, t);
  };
  const glm::vec3 z(0.0f, 0.0f, 1.0f);
  const int keys = 41;
  auto track = [&](uint16_t bone, auto angleAt) {
    anim::RawTrack tr;
    tr.bone = skeleton.bones[bone].name;
    for (int k = 0; k < keys; ++k) {
      const float t = kDuration * static_cast<float>(k) / static_cast<float>(keys - 1);
      tr.rotation.times.push_back(t);
      tr.rotation.values.push_back(glm::angleAxis(glm::radians(angleAt(t)), z));
    }
    a.tracks.push_back(std::move(tr));
  };
  track(kFore, [&](float t) { return kFlexDegrees * amount(t); });
  for (int f = 0; f < 4; ++f) {
    for (int s = 0; s < 3; ++s) track(fingerBone(f, s), [&, s](float t) { return kCurlDegrees[s] * fist(t); });
  }
  return a;
}

}  // namespace

SkinnedModel makeArmModel() {
  SkinnedModel model;
  model.name = "built-in arm";
  model.skeleton = makeSkeleton();

  // Upper arm and forearm: one tube, tapering, with a bicep bulge; elbow blend
  // over +-0.12 around x = 1 and wrist blend over +-0.06 around x = 1.9.
  std::vector<RingSpec> arm;
  const float wrist = kUpperArm + kForearm, handEnd = wrist + kHand;
  // Rings every 0.05 along the upper arm and 0.046 along the forearm, so that
  // one ring lies exactly on the elbow (its vertices weigh 0.5/0.5).
  std::vector<float> xs;
  for (int i = 0; i <= 20; ++i) xs.push_back(kUpperArm * static_cast<float>(i) / 20.0f);
  for (int j = 1; j <= 20; ++j) xs.push_back(kUpperArm + (kForearm + 0.02f) * static_cast<float>(j) / 20.0f);
  for (float x : xs) {
    const float bicep = 0.045f * std::exp(-std::pow((x - 0.55f) / 0.2f, 2.0f));
    const float r = x < kUpperArm ? 0.15f - 0.025f * x : 0.125f - 0.045f * (x - kUpperArm) / kForearm;
    arm.push_back({x, r + bicep, r});
  }
  addPart(model.mesh, 0.0f, arm, 5, {kUpper, kFore, kHandBone}, {{kUpperArm, 0.12f}, {wrist, 0.05f}});

  // The palm: flat (thin in y, wide in z), from the wrist to the knuckles.
  std::vector<RingSpec> palm;
  for (int i = 0; i <= 6; ++i) {
    const float x = wrist + 0.03f + (kHand - 0.05f) * static_cast<float>(i) / 6.0f;
    palm.push_back({x, 0.05f, 0.14f + 0.005f * static_cast<float>(i)});
  }
  addPart(model.mesh, 0.0f, palm, 3, {kFore, kHandBone}, {{wrist + 0.02f, 0.03f}});

  // Fingers: three segments each, blended at the knuckles and joints.
  for (int f = 0; f < 4; ++f) {
    const float length = kFingerSegments[0] + kFingerSegments[1] + kFingerSegments[2] - (f == 3 ? 0.04f : 0.0f);
    std::vector<RingSpec> finger;
    for (int i = 0; i <= 12; ++i) {
      const float x = handEnd - 0.04f + (length + 0.02f) * static_cast<float>(i) / 12.0f;
      const float r = 0.028f - 0.006f * static_cast<float>(i) / 12.0f;
      finger.push_back({x, r, r});
    }
    const float j1 = handEnd + kFingerSegments[0], j2 = j1 + kFingerSegments[1];
    addPart(model.mesh, kFingerZ[f], finger, 3, {kHandBone, fingerBone(f, 0), fingerBone(f, 1), fingerBone(f, 2)},
            {{handEnd, 0.02f}, {j1, 0.015f}, {j2, 0.012f}});
  }

  model.animations.push_back(makeFlex(model.skeleton));
  return model;
}

}  // namespace skinview::scene
