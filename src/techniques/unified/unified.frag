#version 460
// unified: one pass for any number of lights. The normal map's normal is taken to world space
// here and the shader loops over every light in the lights buffer.
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "surface_fragment.glsl"

layout(location = 0) out vec4 outColor;

void main() {
  float coverage;
  SurfacePoint s = surfacePoint(coverage);
  SurfaceBrdf brdf = surfaceBrdf(s);
  vec3 diffuse = vec3(0.0), specularSum = vec3(0.0);
  uint count = frame.counts.x;
  for (uint i = 0u; i < count; ++i) accumulateLightWorld(i, s.P, brdf, diffuse, specularSum);
  outColor = vec4(shadeSurface(s, frame.shading.x, diffuse, specularSum), coverage);
}
