#version 450
// Benchmark only (tests/bench/gpu_skinning_bench.cpp): the four-bone skinning
// of shaders/skin/skin4_dx9.vsh written by hand in GLSL 450, to measure what
// the vs11 translation costs against it. Same vertex stream (locations as vs11
// binds v0, v1, v2, v3, v7), same constant file (std140 vec4 c[96]: c0 the
// literal, c1..c4 the view-projection rows, c5 toward the light, c6 diffuse,
// c7 ambient, c9.. three palette rows per bone), same math (each bone
// transforms position and normal, the results are blended by the weights, the
// last weight 1 - sum), same outputs at the locations shaders/fixed_function.frag
// reads (oD0 at 0, oD1 at 1, oT0 at 2).
layout(location = 0) in vec3 inPosition;  // v0, FLOAT3
layout(location = 1) in vec3 inWeights;   // v1, FLOAT3: bones 0..2
layout(location = 2) in vec4 inIndices;   // v2, UBYTE4 (R8G8B8A8_USCALED): palette bones of the batch
layout(location = 3) in vec3 inNormal;    // v3, FLOAT3
layout(location = 7) in vec2 inTexcoord;  // v7, FLOAT2

layout(std140, set = 0, binding = 0) uniform SkinConstants {
  vec4 literal;            // c0 (0, 1, 0.5, 3)
  vec4 viewProjection[4];  // c1..c4, rows
  vec4 towardLight;        // c5
  vec4 diffuse;            // c6
  vec4 ambient;            // c7 (w: alpha)
  vec4 unused8;            // c8
  vec4 palette[87];        // c9..c95: rows 0, 1, 2 of each bone's 3x4 matrix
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
  const ivec4 first = ivec4(inIndices) * 3;
  const vec4 weights = vec4(inWeights, 1.0 - (inWeights.x + inWeights.y + inWeights.z));
  const vec4 p = vec4(inPosition, 1.0);
  vec3 position = vec3(0.0);
  vec3 normal = vec3(0.0);
  for (int i = 0; i < 4; ++i) {
    const vec4 r0 = k.palette[first[i]];
    const vec4 r1 = k.palette[first[i] + 1];
    const vec4 r2 = k.palette[first[i] + 2];
    position += weights[i] * vec3(dot(p, r0), dot(p, r1), dot(p, r2));
    normal += weights[i] * vec3(dot(inNormal, r0.xyz), dot(inNormal, r1.xyz), dot(inNormal, r2.xyz));
  }
  const vec4 world = vec4(position, 1.0);
  gl_Position = vec4(dot(world, k.viewProjection[0]), dot(world, k.viewProjection[1]),
                     dot(world, k.viewProjection[2]), dot(world, k.viewProjection[3]));
  const float ndotl = max(dot(normalize(normal), k.towardLight.xyz), 0.0);
  oD0 = clamp(k.ambient + k.diffuse * ndotl, 0.0, 1.0);
  oD1 = vec4(0.0);
  oT0 = vec4(inTexcoord, 0.0, 1.0);
  for (int i = 0; i < 7; ++i) oT1to7[i] = vec4(0.0, 0.0, 0.0, 1.0);
  oFog = 0.0;
}
