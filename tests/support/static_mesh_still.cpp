#include "tests/support/static_mesh_still.hpp"

#include "engine/render/mesh_renderer.hpp"
#include "engine/render/offscreen_render.hpp"
#include "engine/view/camera.hpp"

namespace skinview::testing {

Result<image::Rgba8Image> renderStaticMesh(const gpu::Device& device, const scene::Mesh& mesh,
                                           const StaticStill& options) {
  Result<render::OffscreenRenderer> renderer = render::OffscreenRenderer::create(device, options.size);
  if (!renderer) return renderer.failure();
  const float aspect = static_cast<float>(options.size.width) / static_cast<float>(options.size.height);
  const view::OrbitCamera camera = view::frameBounds(options.framing.value_or(mesh.bounds()), aspect,
                                                     options.azimuthDegrees, options.elevationDegrees,
                                                     options.fovYDegrees);
  render::MeshRenderer meshRenderer = render::MeshRenderer::create(device, renderer->target().renderPass(), mesh);
  meshRenderer.setUniforms(render::litFrameUniforms(camera, aspect));
  return renderer->render(meshRenderer, options.background);
}

}  // namespace skinview::testing
