#pragma once
// Small hand-made models for the format tests: three bones in a chain, six
// vertices with one to four influences, two animations (linear and step).
#include <glm/gtc/quaternion.hpp>

#include "engine/anim/skeleton.hpp"
#include "engine/scene/skinned_model.hpp"

namespace skinview::testing {

inline void addTestVertex(scene::SkinnedMesh& mesh, glm::vec3 p, std::array<uint16_t, 4> joints,
                          std::array<float, 4> weights) {
  scene::SkinnedVertex v;
  v.position = p;
  v.normal = glm::normalize(glm::vec3(p.x, 0.25f, p.z + 0.5f));
  v.texcoord = glm::vec2(p.x * 0.5f + 0.5f, p.y / 3.0f);
  mesh.addVertex(v, joints, weights);
}

// Bones root (length 1) -> mid (length 0.75, offset (0.1, 0, 0), bent 30
// degrees about z) -> tip (length 0.5). Values are chosen to need every float
// bit (thirds, sevenths) and include a negative zero.
inline scene::SkinnedModel makeSmallModel() {
  scene::SkinnedModel m;
  m.name = "three-bone \"chain\"";
  anim::RawBone root{"root", -1, {}, 1.0f};
  root.bind.translation = glm::vec3(0.0f, -0.0f, 1.0f / 3.0f);
  anim::RawBone mid{"mid", 0, {}, 0.75f};
  mid.bind.rotation = glm::angleAxis(glm::radians(30.0f), glm::vec3(0.0f, 0.0f, 1.0f));
  mid.bind.translation = anim::nativeChildTranslation(1.0f, glm::vec3(0.1f, 0.0f, 0.0f));
  anim::RawBone tip{"tip", 1, {}, 0.5f};
  tip.bind.translation = anim::nativeChildTranslation(0.75f, glm::vec3(0.0f));
  m.skeleton.bones = {root, mid, tip};

  addTestVertex(m.mesh, {-0.5f, 0.0f, 0.0f}, {0, 0, 0, 0}, {1.0f, 0.0f, 0.0f, 0.0f});
  addTestVertex(m.mesh, {0.5f, 0.0f, 0.0f}, {0, 1, 0, 0}, {0.75f, 0.25f, 0.0f, 0.0f});
  addTestVertex(m.mesh, {-0.5f, 1.0f, 1.0f / 7.0f}, {0, 1, 2, 0}, {0.5f, 0.25f, 0.25f, 0.0f});
  addTestVertex(m.mesh, {0.5f, 1.0f, 0.0f}, {1, 0, 2, 1}, {0.4f, 0.3f, 0.2f, 0.1f});
  addTestVertex(m.mesh, {-0.5f, 2.0f, 0.0f}, {2, 1, 0, 0}, {0.9f, 0.1f, 0.0f, 0.0f});
  // A zero-weight slot that still names a joint must survive the file.
  addTestVertex(m.mesh, {0.5f, 2.0f, -0.0f}, {2, 1, 0, 0}, {1.0f, 0.0f, 0.0f, 0.0f});
  m.mesh.indices = {0, 1, 3, 0, 3, 2, 2, 3, 5, 2, 5, 4};

  anim::RawAnimation bend;
  bend.name = "bend";
  bend.duration = 2.0f;
  anim::RawTrack midTrack;
  midTrack.bone = "mid";
  midTrack.rotation.times = {0.0f, 1.0f, 2.0f};
  midTrack.rotation.values = {mid.bind.rotation, glm::angleAxis(glm::radians(75.0f), glm::vec3(0.0f, 0.0f, 1.0f)),
                              mid.bind.rotation};
  midTrack.translation.times = midTrack.rotation.times;
  midTrack.translation.values = {mid.bind.translation, mid.bind.translation + glm::vec3(0.0f, 0.125f, 0.0f),
                                 mid.bind.translation};
  anim::RawTrack rootTrack;
  rootTrack.bone = "root";
  rootTrack.translation.times = {0.0f, 2.0f};
  rootTrack.translation.values = {root.bind.translation, root.bind.translation + glm::vec3(1.0f / 3.0f, 0.0f, 0.0f)};
  bend.tracks = {midTrack, rootTrack};

  anim::RawAnimation wave;
  wave.name = "wave";
  wave.duration = 0.0f;  // the last key time
  anim::RawTrack tipTrack;
  tipTrack.bone = "tip";
  tipTrack.rotation.interpolation = anim::Interpolation::Step;
  tipTrack.rotation.times = {0.0f, 0.5f, 1.5f};
  tipTrack.rotation.values = {glm::quat(1.0f, 0.0f, 0.0f, 0.0f),
                              glm::angleAxis(glm::radians(-40.0f), glm::vec3(1.0f, 0.0f, 0.0f)),
                              glm::angleAxis(glm::radians(20.0f), glm::normalize(glm::vec3(1.0f, 1.0f, 0.0f)))};
  wave.tracks = {tipTrack};
  m.animations = {bend, wave};
  return m;
}

}  // namespace skinview::testing
