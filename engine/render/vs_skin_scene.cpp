#include "engine/render/vs_skin_scene.hpp"

#include "engine/render/mesh_renderer.hpp"

namespace skinview::render {

vsskin::SceneConstants vsSkinSceneConstants(const view::OrbitCamera& camera, float aspect) {
  const shared::FrameUniforms look = litFrameUniforms(camera, aspect);
  vsskin::SceneConstants s;
  s.view = camera.view();
  s.projection = camera.projection(aspect);
  s.towardLight = -glm::vec3(look.lightDirection);
  s.diffuse = glm::vec4(glm::vec3(look.lightColor), 0.0f);
  s.ambient = glm::vec4(0.5f * (glm::vec3(look.ambientSky) + glm::vec3(look.ambientGround)), 1.0f);
  return s;
}

glm::vec4 defaultAlbedo() {
  const shared::FrameUniforms look = litFrameUniforms(view::OrbitCamera{}, 1.0f);
  return glm::vec4(glm::vec3(look.baseColor), 1.0f);
}

scene::SkinnedRuntime preskinnedRuntime(const scene::SkinnedRuntime& runtime, const scene::PosedMesh& posed) {
  scene::SkinnedRuntime r = runtime;
  r.positions = posed.positions;
  if (posed.normals.size() == r.normals.size()) r.normals = posed.normals;
  const size_t n = r.vertexCount();
  r.influences = 1;
  r.joints.assign(n, 0);
  r.weights.assign(n, 1.0f);
  // Already morphed: the posed mesh is where the vertices end up.
  r.morphs.clear();
  r.morphWeightOffsets = {0};
  r.defaultMorphWeights.clear();
  for (anim::Animation& a : r.animations) a.morphTracks.clear();
  r.paletteBones = {0};
  r.paletteInverseBind = {glm::mat4(1.0f)};
  return r;
}

}  // namespace skinview::render
