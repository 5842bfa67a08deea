#version 450
// The mesh renderer's vertex stage: a static lit mesh.
// Inputs: location 0 position (object space), 1 normal (object space),
// 2 texcoord (glTF convention: (0, 0) is the first texel of the first row),
// 3 colour (linear RGBA); the layout of MeshVertex in engine/scene/mesh.hpp.
#extension GL_GOOGLE_include_directive : require
#include "shared/frame_uniforms.h"

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms frame; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec2 inTexcoord;
layout(location = 3) in vec4 inColor;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;
layout(location = 2) out vec2 texcoord;
layout(location = 3) out vec4 vertexColor;

void main() {
  vec4 world = frame.model * vec4(inPosition, 1.0);
  worldPosition = world.xyz;
  worldNormal = mat3(frame.normalMatrix) * inNormal;
  texcoord = inTexcoord;
  vertexColor = inColor;
  gl_Position = frame.viewProjection * world;
}
