#include "engine/render/vs_skin_still.hpp"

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
  r.joints.assign(n * scene::kMaxInfluences, 0);
  r.weights.assign(n * scene::kMaxInfluences, 0.0f);
  for (size_t v = 0; v < n; ++v) r.weights[v * scene::kMaxInfluences] = 1.0f;
  r.paletteBones = {0};
  r.paletteInverseBind = {glm::mat4(1.0f)};
  return r;
}

Result<VsSkinStillRenderer> VsSkinStillRenderer::create(const gpu::Device& device, VkExtent2D size,
                                                        const vsskin::SkinningShader& shader,
                                                        const vsskin::PreparedMesh& mesh,
                                                        const scene::MaterialLibrary& materials) {
  Result<OffscreenRenderer> target = OffscreenRenderer::create(device, size);
  if (!target) return target.failure();
  Result<VsSkinRenderer> skin =
      VsSkinRenderer::create(device, target->target().renderPass(), shader, mesh, materials, defaultAlbedo());
  if (!skin) return skin.failure();
  return VsSkinStillRenderer(std::move(target).value(), std::move(skin).value());
}

image::Rgba8Image VsSkinStillRenderer::render(std::span<const glm::mat4> palette, const vsskin::SceneConstants& scene,
                                              const glm::vec4& background) {
  skin_.setFrame(palette, scene);
  return target_.render([this](VkCommandBuffer cmd, VkExtent2D extent) { skin_.record(cmd, extent); }, background);
}

}  // namespace skinview::render
