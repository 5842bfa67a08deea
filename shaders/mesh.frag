#version 450
// The first renderer's fragment stage: hemisphere ambient, one directional
// light (Lambert) and a Blinn-Phong highlight. The result is written to a
// UNORM target as is, in display space, as D3D9-era fixed function did (see
// docs/rendering.md).
#extension GL_GOOGLE_include_directive : require
#include "shared/frame_uniforms.h"

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms frame; };

layout(location = 0) in vec3 worldPosition;
layout(location = 1) in vec3 worldNormal;
layout(location = 0) out vec4 outColor;

void main() {
  vec3 n = normalize(worldNormal);
  vec3 toLight = -frame.lightDirection.xyz;
  vec3 toEye = normalize(frame.cameraPosition.xyz - worldPosition);
  float diffuse = max(dot(n, toLight), 0.0);
  vec3 ambient = mix(frame.ambientGround.rgb, frame.ambientSky.rgb, 0.5 * n.y + 0.5);
  vec3 halfway = normalize(toLight + toEye);
  float specular = diffuse > 0.0 ? pow(max(dot(n, halfway), 0.0), 32.0) * frame.baseColor.a : 0.0;
  vec3 color = frame.baseColor.rgb * (ambient + frame.lightColor.rgb * diffuse) + frame.lightColor.rgb * specular;
  outColor = vec4(clamp(color, 0.0, 1.0), 1.0);
}
