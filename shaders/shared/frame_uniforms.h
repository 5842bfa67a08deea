// FrameUniforms: the one definition of the uniform block of mesh.vert and
// mesh.frag, read both as C++ (with glm) and as GLSL (through
// GL_GOOGLE_include_directive). std140 layout; only mat4 and vec4 members, so
// std140 and C++ agree without padding rules; the static_asserts pin it.
#ifdef __cplusplus
#pragma once
#include <cstddef>
#include <glm/glm.hpp>
namespace skinview::shared {
using mat4 = glm::mat4;
using vec4 = glm::vec4;
#endif

struct FrameUniforms {
  mat4 viewProjection;  // world -> clip; clip space y up, z in [0, w] (D3D/GL style, see gpu/pipeline.hpp)
  mat4 model;           // object -> world
  mat4 normalMatrix;    // inverse transpose of model; only the upper 3x3 is used
  vec4 lightDirection;  // xyz: unit world-space direction the light travels (from light toward scene)
  vec4 lightColor;      // rgb: intensity of the directional light
  vec4 ambientSky;      // rgb: hemisphere ambient from +y
  vec4 ambientGround;   // rgb: hemisphere ambient from -y
  vec4 baseColor;       // rgb: surface albedo; a: specular strength
  vec4 cameraPosition;  // xyz: world-space eye position
};

#ifdef __cplusplus
static_assert(sizeof(FrameUniforms) == 288, "FrameUniforms must match the std140 block");
static_assert(offsetof(FrameUniforms, viewProjection) == 0);
static_assert(offsetof(FrameUniforms, model) == 64);
static_assert(offsetof(FrameUniforms, normalMatrix) == 128);
static_assert(offsetof(FrameUniforms, lightDirection) == 192);
static_assert(offsetof(FrameUniforms, lightColor) == 208);
static_assert(offsetof(FrameUniforms, ambientSky) == 224);
static_assert(offsetof(FrameUniforms, ambientGround) == 240);
static_assert(offsetof(FrameUniforms, baseColor) == 256);
static_assert(offsetof(FrameUniforms, cameraPosition) == 272);
}  // namespace skinview::shared
#endif
