// MaterialConstants: the one definition of the push-constant block of
// mesh.frag, one value per draw (per submesh), read both as C++ (with glm) and
// as GLSL (through GL_GOOGLE_include_directive). The block is declared std430;
// a vec4 followed by four 32-bit words needs no padding rule in either
// language, and the static_asserts pin it.
//
// The albedo mesh.frag lights is
//   factor * (BASE_COLOR_TEXTURE ? texture(baseColorTexture, uv) : 1) * vertex colour
// with factor = USE_FRAME_BASE_COLOR ? vec4(FrameUniforms.baseColor.rgb, 1)
//                                    : baseColorFactor,
// and it adds emissive.rgb * (EMISSIVE_TEXTURE ? texture(emissiveTexture, uv') : 1).
// All of it is linear (glTF); see docs/rendering.md for what the output is.
#ifdef __cplusplus
#pragma once
#include <cstddef>
#include <cstdint>
#include <glm/glm.hpp>
namespace skinview::shared {
using vec4 = glm::vec4;
using uint = std::uint32_t;
#endif

// Bits of MaterialConstants::flags. (Written so that the same line is valid
// C++ and GLSL.)
// The default look of the built-in meshes: the albedo is FrameUniforms.baseColor.rgb
// and baseColorFactor is ignored.
const uint MATERIAL_USE_FRAME_BASE_COLOR = 1u;
// A base colour texture is bound and sampled; without it the shader does not
// sample (the descriptor still points at a 1x1 white texture, so that the set is
// always valid and the arithmetic would be the same).
const uint MATERIAL_BASE_COLOR_TEXTURE = 2u;
// Unlit: the fragment is baseColorFactor as it is, nothing else (wireframe
// lines over a surface). Overrides the other bits.
const uint MATERIAL_UNLIT = 4u;
// glTF alpha modes (Material::alphaMode): MASK discards fragments whose alpha
// is below alphaCutoff; BLEND writes the alpha for the pipeline to blend
// with. Neither: alpha 1.
const uint MATERIAL_ALPHA_MASK = 8u;
const uint MATERIAL_ALPHA_BLEND = 16u;
// Back faces are drawn (the pipeline culls none) and lit with the normal
// flipped toward the viewer.
const uint MATERIAL_DOUBLE_SIDED = 32u;
// KHR_materials_unlit: the fragment is the base colour (factor x texel x
// vertex colour), encoded to sRGB, with no light.
const uint MATERIAL_KHR_UNLIT = 64u;
// fixed_function.frag only: light in linear space and encode the result
// (the glTF way) instead of D3D9's display-space arithmetic.
const uint MATERIAL_LINEAR_LIGHT = 128u;
// An emissive texture is bound (set 1, binding 1) and sampled: its texel
// (linear, from an SRGB image) times emissive.rgb is added to the lit colour.
const uint MATERIAL_EMISSIVE_TEXTURE = 256u;

// The fragment shaders do not read the flags from the push constant: each
// pipeline is specialized with its draws' flags (MaterialPipelines makes one
// per distinct value, from MaterialConstants::flags), so that the branches are
// settled when the pipeline is made. On llvmpipe, CesiumMan's frame took 26 %
// more instructions with the flags read from the push constant
// (docs/rendering.md, Materials). A pipeline of mesh.frag or
// fixed_function.frag made without this constant draws with no flags at all:
// make them with render::materialPipelineDesc (MaterialPipelines does).
const uint MATERIAL_FLAGS_CONSTANT_ID = 0u;
#ifndef __cplusplus
layout(constant_id = MATERIAL_FLAGS_CONSTANT_ID) const uint materialFlags = 0u;
#endif

struct MaterialConstants {
  vec4 baseColorFactor;  // linear RGBA multiplier (glTF baseColorFactor)
  uint flags;            // MATERIAL_* bits; the shaders see them as materialFlags (above)
  float alphaCutoff;     // MATERIAL_ALPHA_MASK only
  uint reserved1;        // zero
  uint reserved2;        // zero
  // The base colour texture's coordinates (KHR_texture_transform), rows of
  // an affine 2x3 matrix: u' = dot(uvRow0.xyz, (u, v, 1)), v' the same with
  // uvRow1. Read only with MATERIAL_BASE_COLOR_TEXTURE; identity otherwise.
  vec4 uvRow0;
  vec4 uvRow1;
  vec4 emissive;  // rgb: glTF emissiveFactor, linear, added to the lit colour; a zero
  // The emissive texture's coordinates, as uvRow0/uvRow1 for the base colour.
  // Read only with MATERIAL_EMISSIVE_TEXTURE.
  vec4 emissiveUvRow0;
  vec4 emissiveUvRow1;
};

#ifdef __cplusplus
// 112 bytes: within the 128 bytes of push constants every Vulkan device has.
static_assert(sizeof(MaterialConstants) == 112, "MaterialConstants must match the std430 push-constant block");
static_assert(offsetof(MaterialConstants, emissiveUvRow0) == 80);
static_assert(offsetof(MaterialConstants, emissiveUvRow1) == 96);
static_assert(offsetof(MaterialConstants, emissive) == 64);
static_assert(offsetof(MaterialConstants, uvRow0) == 32);
static_assert(offsetof(MaterialConstants, uvRow1) == 48);
static_assert(offsetof(MaterialConstants, baseColorFactor) == 0);
static_assert(offsetof(MaterialConstants, flags) == 16);
static_assert(offsetof(MaterialConstants, alphaCutoff) == 20);
static_assert(offsetof(MaterialConstants, reserved2) == 28);
}  // namespace skinview::shared
#endif
