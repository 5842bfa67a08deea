#version 450
// Overlay lines (engine/render/overlay_renderer.*): the ground grid and the
// skeleton, in model space, coloured per vertex. Inputs: the layout of
// render::OverlayVertex (location 0 position, 1 RGBA8 UNORM colour, written to
// the target as is: display space).
layout(push_constant) uniform OverlayBlock { mat4 viewProjection; } overlay;

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec4 inColor;
layout(location = 0) out vec4 color;

void main() {
  color = inColor;
  gl_Position = overlay.viewProjection * vec4(inPosition, 1.0);
}
