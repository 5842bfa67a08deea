#version 450
// Benchmark only (tests/bench/gpu_skinning_bench.cpp): the vertex stage of the
// CPU-skinned variant. Positions and normals arrive already skinned (world
// space, from skin::skinFast); this only projects and lights them per vertex
// as skin4_dx9.vsh does, into the outputs shaders/fixed_function.frag reads.
// Constants: the same std140 vec4 c[96] file as the vs_1_1 shaders (c1..c4
// view-projection rows, c5 toward the light, c6 diffuse, c7 ambient).
layout(location = 0) in vec3 inPosition;  // binding 0
layout(location = 3) in vec3 inNormal;    // binding 1
layout(location = 7) in vec2 inTexcoord;  // binding 2

layout(std140, set = 0, binding = 0) uniform SceneConstants {
  vec4 literal;            // c0
  vec4 viewProjection[4];  // c1..c4, rows
  vec4 towardLight;        // c5
  vec4 diffuse;            // c6
  vec4 ambient;            // c7
} k;

layout(location = 0) out vec4 oD0;
layout(location = 1) out vec4 oD1;
layout(location = 2) out vec4 oT0;
// Declared by fixed_function.frag (unused there); written as vs11 writes
// outputs a shader leaves alone, so that every input has a producer.
layout(location = 3) out vec4 oT1to7[7];
layout(location = 10) out float oFog;
out gl_PerVertex { vec4 gl_Position; };

void main() {
  const vec4 world = vec4(inPosition, 1.0);
  gl_Position = vec4(dot(world, k.viewProjection[0]), dot(world, k.viewProjection[1]),
                     dot(world, k.viewProjection[2]), dot(world, k.viewProjection[3]));
  const float ndotl = max(dot(normalize(inNormal), k.towardLight.xyz), 0.0);
  oD0 = clamp(k.ambient + k.diffuse * ndotl, 0.0, 1.0);
  oD1 = vec4(0.0);
  oT0 = vec4(inTexcoord, 0.0, 1.0);
  for (int i = 0; i < 7; ++i) oT1to7[i] = vec4(0.0, 0.0, 0.0, 1.0);
  oFog = 0.0;
}
