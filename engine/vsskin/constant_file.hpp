#pragma once
// Filling a vs_1_1 constant file for one batch of one frame, as a D3D
// application's SetVertexShaderConstant calls did: the transform, light,
// material and literals the interface names, and the batch's bones.
#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "engine/vsskin/shader_interface.hpp"

namespace skinview::vsskin {

struct SceneConstants {
  glm::mat4 view{1.0f};            // world -> view
  glm::mat4 projection{1.0f};      // view -> clip (D3D clip space: z in [0, w])
  glm::vec3 towardLight{0.0f, 1.0f, 0.0f};  // unit, world space
  glm::vec4 diffuse{1.0f, 1.0f, 1.0f, 0.0f};  // material diffuse * light colour
  glm::vec4 ambient{0.0f, 0.0f, 0.0f, 1.0f};
};

// Writes the transform (projection * view, or the projection alone for a
// view-space palette), light, material and literals into `registers`
// (constantCount vec4s). Registers the interface does not name are left as
// they are.
void writeSceneConstants(const ShaderInterface& shader, const SceneConstants& scene, std::span<glm::vec4> registers);

// Writes batch bone k = palette[entries[k]] (view * palette for a view-space
// palette) at paletteFirst + k * registersPerBone, as matrix rows.
// Requires every entry < palette.size() and the bones to fit `registers`.
void writeBatchPalette(const ShaderInterface& shader, std::span<const glm::mat4> palette,
                       std::span<const uint32_t> entries, const glm::mat4& view, std::span<glm::vec4> registers);

}  // namespace skinview::vsskin
