#version 450
// The first renderer's vertex stage: a static lit mesh.
// Inputs: location 0 position (object space), 1 normal (object space);
// the layout of MeshVertex in engine/scene/mesh.hpp.
#extension GL_GOOGLE_include_directive : require
#include "shared/frame_uniforms.h"

layout(std140, set = 0, binding = 0) uniform FrameBlock { FrameUniforms frame; };

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;

layout(location = 0) out vec3 worldPosition;
layout(location = 1) out vec3 worldNormal;

void main() {
  vec4 world = frame.model * vec4(inPosition, 1.0);
  worldPosition = world.xyz;
  worldNormal = mat3(frame.normalMatrix) * inNormal;
  gl_Position = frame.viewProjection * world;
}
