#pragma once
// The scene of a model skinned on the GPU by a vs_1_1 shader: the scene
// constants that give the default look (the vs_1_1 shader's light as
// MeshRenderer's), the albedo of batches without a material, and the
// pass-through model for the CPU-skinned side of a comparison. SceneRenderer
// draws with them.
#include <span>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/render/vs_skin_renderer.hpp"
#include "engine/scene/skinned_runtime.hpp"
#include "engine/util/result.hpp"
#include "engine/view/camera.hpp"
#include "engine/vsskin/skinning_shader.hpp"

namespace skinview::render {

// The light of litFrameUniforms for a vs_1_1 shader: the same key light
// direction and colour as `diffuse`, the mean of the sky and ground ambient
// as `ambient` (alpha 1); view and projection from `camera`.
vsskin::SceneConstants vsSkinSceneConstants(const view::OrbitCamera& camera, float aspect);

// The default look's albedo (litFrameUniforms().baseColor, alpha 1): what
// batches without a material are multiplied by.
glm::vec4 defaultAlbedo();

// `runtime` with its vertices replaced by `posed` (CPU-skinned) and one
// identity palette entry that every vertex follows with weight 1: drawn
// through the same shader, it shows the CPU skinning with the GPU's lighting
// and rasterisation, so that an image comparison isolates skinning.
scene::SkinnedRuntime preskinnedRuntime(const scene::SkinnedRuntime& runtime, const scene::PosedMesh& posed);

}  // namespace skinview::render
