#include "engine/vsskin/constant_file.hpp"

#include <glm/gtc/matrix_transform.hpp>

namespace skinview::vsskin {
namespace {

glm::vec4 row(const glm::mat4& m, int r) { return {m[0][r], m[1][r], m[2][r], m[3][r]}; }

void writeMatrix(std::span<glm::vec4> registers, uint32_t first, const glm::mat4& m, MatrixLayout layout) {
  for (int k = 0; k < 4; ++k) {
    registers[first + static_cast<uint32_t>(k)] = layout == MatrixLayout::Rows ? row(m, k) : m[k];
  }
}

}  // namespace

void writeSceneConstants(const ShaderInterface& shader, const SceneConstants& scene, std::span<glm::vec4> registers) {
  const bool viewPalette = shader.paletteSpace == PaletteSpace::View;
  writeMatrix(registers, shader.transformFirst, viewPalette ? scene.projection : scene.projection * scene.view,
              shader.transformLayout);
  if (shader.lightDirection) {
    const glm::vec3 l = viewPalette ? glm::normalize(glm::mat3(scene.view) * scene.towardLight) : scene.towardLight;
    registers[*shader.lightDirection] = glm::vec4(l, 0.0f);
  }
  if (shader.diffuse) registers[*shader.diffuse] = scene.diffuse;
  if (shader.ambient) registers[*shader.ambient] = scene.ambient;
  for (const Literal& literal : shader.literals) registers[literal.reg] = literal.value;
}

void writeBatchPalette(const ShaderInterface& shader, std::span<const glm::mat4> palette,
                       std::span<const uint32_t> entries, const glm::mat4& view, std::span<glm::vec4> registers) {
  const bool viewPalette = shader.paletteSpace == PaletteSpace::View;
  for (size_t k = 0; k < entries.size(); ++k) {
    const glm::mat4 m = viewPalette ? view * palette[entries[k]] : palette[entries[k]];
    const size_t first = shader.paletteFirst + k * shader.registersPerBone;
    for (uint32_t r = 0; r < shader.registersPerBone; ++r) registers[first + r] = row(m, static_cast<int>(r));
  }
}

}  // namespace skinview::vsskin
