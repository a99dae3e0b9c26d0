#version 460
// unified: one pass for any number of lights. The normal map's normal is taken to world space
// here and the shader loops over every light in the lights buffer.
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "surface_fragment.glsl"

layout(location = 0) out vec4 outColor;

void main() {
  FragmentLighting f = beginFragmentLighting();
  uint count = frame.counts.x;
  for (uint i = 0u; i < count; ++i) accumulateLightWorld(i, f.s.P, f.brdf, f.diffuse, f.specularSum);
  outColor = litColor(f);
}
