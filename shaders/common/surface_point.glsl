// A shaded surface point as every shading pass holds it (forward fragment shaders, the G-buffer's
// reader, the visibility pass), and the two calls around the light loop: its surface response's
// inputs (brdf.h) and its final colour from the light sums. Include after lighting.glsl.
#ifndef UNILIGHT_SURFACE_POINT_GLSL
#define UNILIGHT_SURFACE_POINT_GLSL

struct SurfacePoint {
  vec3 P;
  vec3 N;               // unit shading normal (normal-mapped, reversed on a double-sided back face)
  vec3 V;
  vec3 albedo;          // base colour
  float metallic;
  float roughness;
  float occlusion;
  vec3 emissive;
  float shininess;
  float specularStrength;
};

SurfaceBrdf surfaceBrdf(SurfacePoint s) {
  return makeSurfaceBrdf(shadingModel(), s.N, s.V, s.albedo, s.metallic, s.roughness, s.shininess);
}

// The lit colour of s from its light sums, with ambient `ambient`.
vec3 shadeSurface(SurfacePoint s, float ambient, vec3 diffuse, vec3 specularSum) {
  return composeShaded(shadingModel(), s.albedo, s.metallic, s.occlusion, s.emissive, ambient, diffuse,
                       specularSum, s.specularStrength);
}
#endif
