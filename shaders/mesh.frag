#version 450
// The mesh renderer's fragment stage: hemisphere ambient, one directional
// light (Lambert) and a Blinn-Phong highlight, over a per-draw albedo
// (shared/material_constants.h says how it is formed). Texture, factor and
// vertex colour are linear, the light is summed in linear space, and the
// result is encoded to sRGB exactly (shared/srgb.glsl) before the UNORM target
// stores it: the PNG's bytes are display-encoded, as glTF viewers show them
// (see docs/rendering.md, "Colour spaces").
#extension GL_GOOGLE_include_directive : require
#include "shared/frame_uniforms.h"
#include "shared/material_constants.h"
#include "shared/srgb.glsl"

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms frame; };
// The material's base colour texture (an SRGB image: sampling returns linear
// values), or a 1x1 white one when the material has none.
layout(set = 1, binding = 0) uniform sampler2D baseColorTexture;
// The emissive texture (SRGB, linear when sampled), or the white one.
layout(set = 1, binding = 1) uniform sampler2D emissiveTexture;
layout(std430, push_constant) uniform MaterialBlock { MaterialConstants material; };

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 2) in vec2 texcoord;
layout(location = 3) in vec4 vertexColor;
layout(location = 0) out vec4 outColor;

void main() {
  if ((materialFlags & MATERIAL_UNLIT) != 0u) {
    outColor = material.baseColorFactor;
    return;
  }
  // The flags are a specialization constant: the branches are uniform and
  // the texture's implicit derivatives stay defined.
  // The default look's colour is a display (sRGB) value: linear here.
  vec4 factor = (materialFlags & MATERIAL_USE_FRAME_BASE_COLOR) != 0u ? vec4(srgbToLinear(frame.baseColor.rgb), 1.0)
                                                                        : material.baseColorFactor;
  vec4 texel = vec4(1.0);
  if ((materialFlags & MATERIAL_BASE_COLOR_TEXTURE) != 0u) {
    const vec3 uv1 = vec3(texcoord, 1.0);
    texel = texture(baseColorTexture, vec2(dot(material.uvRow0.xyz, uv1), dot(material.uvRow1.xyz, uv1)));
  }
  vec4 base = factor * texel * vertexColor;
  // glTF alpha modes: MASK keeps the fragment only at alpha >= alphaCutoff;
  // BLEND hands the alpha to the pipeline's blending; OPAQUE writes 1.
  if ((materialFlags & MATERIAL_ALPHA_MASK) != 0u && base.a < material.alphaCutoff) discard;
  vec3 albedo = base.rgb;
  // KHR_materials_unlit: the base colour alone.
  if ((materialFlags & MATERIAL_KHR_UNLIT) != 0u) {
    outColor = vec4(linearToSrgb(albedo), (materialFlags & MATERIAL_ALPHA_BLEND) != 0u ? base.a : 1.0);
    return;
  }

  // A double-sided material's back faces (drawn: its pipeline culls none)
  // are lit from their own side.
  vec3 n = normalize(worldNormal);
  if ((materialFlags & MATERIAL_DOUBLE_SIDED) != 0u && !gl_FrontFacing) n = -n;
  vec3 toLight = -frame.lightDirection.xyz;
  vec3 toEye = normalize(frame.cameraPosition.xyz - worldPosition);
  float diffuse = max(dot(n, toLight), 0.0);
  vec3 ambient = mix(frame.ambientGround.rgb, frame.ambientSky.rgb, 0.5 * n.y + 0.5);
  vec3 halfway = normalize(toLight + toEye);
  float specular = diffuse > 0.0 ? pow(max(dot(n, halfway), 0.0), 32.0) * frame.baseColor.a : 0.0;
  vec3 emission = material.emissive.rgb;
  if ((materialFlags & MATERIAL_EMISSIVE_TEXTURE) != 0u) {
    const vec3 uv1 = vec3(texcoord, 1.0);
    emission *= texture(emissiveTexture, vec2(dot(material.emissiveUvRow0.xyz, uv1), dot(material.emissiveUvRow1.xyz, uv1))).rgb;
  }
  vec3 color = albedo * (ambient + frame.lightColor.rgb * diffuse) + frame.lightColor.rgb * specular + emission;
  outColor = vec4(linearToSrgb(color), (materialFlags & MATERIAL_ALPHA_BLEND) != 0u ? base.a : 1.0);
}
