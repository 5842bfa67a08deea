#version 450
// The fragment stage of the translated vs_1_1 skinning shaders (engine/render/
// vs_skin_renderer.*): what Direct3D's default texture stage 0 did with the
// vertex shader's colours, MODULATE texture by diffuse, then add specular:
//   colour = texture(oT0.xy) * factor * saturate(oD0) + saturate(oD1), alpha 1,
// plus the glTF material's emission (below).
// Inputs sit where vs11's GLSL emitter puts its outputs with
// firstOutputLocation 0: oD0 at 0, oD1 at 1, oT0..oT7 at 2..9, oFog at 10. They
// are all declared, so that every output of the vertex stage has a consumer;
// only oD0, oD1 and oT0 are used (D3D's fog is off by default). The emitter
// already saturates oD0 and oD1; the interpolated values stay in [0, 1], the
// clamp only spells out the rule.
//
// Material (same push constants and set 1 as mesh.frag, see
// shared/material_constants.h): `factor` is the material's baseColorFactor, so a
// glTF base colour multiplies in here, like D3D's TFACTOR; with
// MATERIAL_USE_FRAME_BASE_COLOR (the default look) it is 1, since the shader's
// diffuse and ambient constants already carry the colour. The texture is
// sampled only with MATERIAL_BASE_COLOR_TEXTURE; otherwise it counts as 1.
// Colour as D3D9 computed it, in display (gamma) space: the texel as stored
// (its sRGB bytes: the SRGB image's linear sample encoded back), times the
// shader's colours, written to the UNORM target as is. With
// MATERIAL_LINEAR_LIGHT instead, the glTF way: the linear texel times the
// shader's colours decoded to linear, the sum encoded to sRGB.
#extension GL_GOOGLE_include_directive : require
#include "shared/material_constants.h"
#include "shared/srgb.glsl"

// The material's base colour texture (SRGB image: sampling returns linear
// values), or a 1x1 white one.
layout(set = 1, binding = 0) uniform sampler2D baseColorTexture;
// The emissive texture (SRGB), or the white one.
layout(set = 1, binding = 1) uniform sampler2D emissiveTexture;
layout(std430, push_constant) uniform MaterialBlock { MaterialConstants material; };

layout(location = 0) in vec4 oD0;
layout(location = 1) in vec4 oD1;
layout(location = 2) in vec4 oT0;
layout(location = 3) in vec4 oT1;
layout(location = 4) in vec4 oT2;
layout(location = 5) in vec4 oT3;
layout(location = 6) in vec4 oT4;
layout(location = 7) in vec4 oT5;
layout(location = 8) in vec4 oT6;
layout(location = 9) in vec4 oT7;
layout(location = 10) in float oFog;
layout(location = 0) out vec4 outColor;

void main() {
  if ((materialFlags & MATERIAL_UNLIT) != 0u) {
    outColor = material.baseColorFactor;
    return;
  }
  // The flags are a specialization constant: the branches are uniform, so the
  // texture's implicit derivatives stay defined.
  vec4 factor = (materialFlags & MATERIAL_USE_FRAME_BASE_COLOR) != 0u ? vec4(1.0) : material.baseColorFactor;
  vec4 texel = vec4(1.0);
  if ((materialFlags & MATERIAL_BASE_COLOR_TEXTURE) != 0u) {
    const vec3 uv1 = vec3(oT0.xy, 1.0);  // KHR_texture_transform, as mesh.frag
    texel = texture(baseColorTexture, vec2(dot(material.uvRow0.xyz, uv1), dot(material.uvRow1.xyz, uv1)));
  }
  // Alpha as D3D9's default alpha stage: texture times factor (and the
  // diffuse alpha); glTF's MASK and BLEND act on it as in mesh.frag. The
  // vertex shader lit the vertices: a double-sided material's back faces are
  // drawn with the front's lighting, as D3D9 drew them.
  const float alpha = texel.a * factor.a * clamp(oD0.a, 0.0, 1.0);
  if ((materialFlags & MATERIAL_ALPHA_MASK) != 0u && alpha < material.alphaCutoff) discard;
  // glTF emission (factor times the emissive texel, linear), added after
  // the texture stage: linear with MATERIAL_LINEAR_LIGHT, as its sRGB value
  // in D3D9's display-space arithmetic (where a material's emissive colour
  // was a display value too).
  vec3 emission = material.emissive.rgb;
  if ((materialFlags & MATERIAL_EMISSIVE_TEXTURE) != 0u) {
    const vec3 uv1 = vec3(oT0.xy, 1.0);
    emission *= texture(emissiveTexture, vec2(dot(material.emissiveUvRow0.xyz, uv1), dot(material.emissiveUvRow1.xyz, uv1))).rgb;
  }
  vec3 color;
  if ((materialFlags & MATERIAL_KHR_UNLIT) != 0u) {  // the base colour alone
    color = (materialFlags & MATERIAL_LINEAR_LIGHT) != 0u
                ? linearToSrgb((texel * factor).rgb)
                : ((materialFlags & MATERIAL_BASE_COLOR_TEXTURE) != 0u ? linearToSrgb(texel.rgb) : vec3(1.0)) * factor.rgb;
  } else if ((materialFlags & MATERIAL_LINEAR_LIGHT) != 0u) {
    color = linearToSrgb((texel * factor).rgb * srgbToLinear(oD0.rgb) + srgbToLinear(oD1.rgb) + emission);
  } else {
    const vec3 stored = (materialFlags & MATERIAL_BASE_COLOR_TEXTURE) != 0u ? linearToSrgb(texel.rgb) : vec3(1.0);
    color = clamp(stored * factor.rgb * clamp(oD0.rgb, 0.0, 1.0) + clamp(oD1.rgb, 0.0, 1.0) + linearToSrgb(emission),
                  0.0, 1.0);
  }
  outColor = vec4(color, (materialFlags & MATERIAL_ALPHA_BLEND) != 0u ? alpha : 1.0);
}
