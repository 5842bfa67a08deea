#pragma once
// The GPU half of the vs_1_1 skinning check: the same shader, buffers and
// batches VsSkinRenderer draws (SkinBatchBuffers, one vkCmdDrawIndexed per
// batch with its constant region), translated with vs11's output capture and
// run with rasterization discarded, so that every batched vertex's raw outputs
// land in a storage buffer. vsskin::runShaderOnCpu gives the same records on
// the CPU (vs11::captureLayout of each), the reference skinner the positions.
// Needs the device feature vertexPipelineStoresAndAtomics.
#include <array>
#include <span>
#include <vector>

#include <glm/glm.hpp>

#include "engine/gpu/device.hpp"
#include "engine/util/result.hpp"
#include "engine/vsskin/skinning_shader.hpp"
#include "vs11/glsl_emitter.hpp"
#include "vs11/vec4.hpp"

namespace skinview::render {

// One vertex's outputs in vs11's capture layout (glsl_emitter.hpp): oPos, oD0,
// oD1, oT0..oT7, (oFog, oPts, 0, 0); raw, unclamped.
using CaptureRecord = std::array<vs11::Vec4, vs11::kCaptureVec4sPerVertex>;

// Runs `shader` over `mesh` (prepared for it) on the GPU with this frame's
// `palette` and `scene` constants, one submission waited for; record v belongs
// to batched vertex v (every batched vertex is named by its own batch's
// indices, so every record is written, once per batch that owns it). Fails, with
// the reason, when the device lacks vertexPipelineStoresAndAtomics, the mesh
// was not prepared for the shader (see SkinBatchBuffers::create) or the
// translation fails; gpu::VulkanError on a failed Vulkan call.
Result<std::vector<CaptureRecord>> captureSkinnedOutputs(const gpu::Device& device, const vsskin::SkinningShader& shader,
                                                         const vsskin::PreparedMesh& mesh,
                                                         std::span<const glm::mat4> palette,
                                                         const vsskin::SceneConstants& scene);

// How far GPU-captured positions (oPos of a capture made with identity view
// and projection, vsskin::SceneConstants{}) are from reference positions of
// the source vertices (mesh.batched.sourceVertex maps one to the other), in
// model units. A non-finite position counts as an infinite error.
struct CapturedPositionError {
  double max = 0.0;
  double rms = 0.0;
};
CapturedPositionError capturedPositionError(std::span<const CaptureRecord> captured, const vsskin::PreparedMesh& mesh,
                                            std::span<const glm::vec3> reference);

}  // namespace skinview::render
