// The sRGB transfer functions (IEC 61966-2-1), exact: what an SRGB image
// format decodes and encodes. GLSL only; included by mesh.frag and
// fixed_function.frag. Inputs of linearToSrgb outside [0, 1] are clamped.
vec3 linearToSrgb(vec3 linear) {
  vec3 c = clamp(linear, 0.0, 1.0);
  return mix(12.92 * c, 1.055 * pow(c, vec3(1.0 / 2.4)) - 0.055, step(vec3(0.0031308), c));
}

vec3 srgbToLinear(vec3 srgb) {
  vec3 c = clamp(srgb, 0.0, 1.0);
  return mix(c / 12.92, pow((c + 0.055) / 1.055, vec3(2.4)), step(vec3(0.04045), c));
}
