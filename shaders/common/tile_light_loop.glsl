// The shading loop of the techniques that light in compute (deferred, visibility,
// visibility-compute): a workgroup is one tile; it stages the tile's list in shared memory
// UL_SHADE_BATCH lights at a time, so each light is read once per tile, and every covered pixel sums
// them in list order (the brute-force order). Include after the light-list bindings
// (lightListCounts, lightLists), lighting.glsl and light_lists.glsl; call from uniform control flow
// (it has barriers).
#ifndef UNILIGHT_TILE_LIGHT_LOOP_GLSL
#define UNILIGHT_TILE_LIGHT_LOOP_GLSL
#include "surface_point.glsl"

shared GpuPointLight sLights[UL_SHADE_BATCH];

// Sums the tile's lights at P into diffuse and specularSum (covered pixels only); returns the
// list's length, the lights each covered pixel evaluated.
uint accumulateTileLights(bool covered, vec3 P, SurfaceBrdf surface, out vec3 diffuse, out vec3 specularSum) {
  uint list = gl_WorkGroupID.y * frame.cullGrid.x + gl_WorkGroupID.x;
  uint count = lightListCounts[list];
  uint base = list * frame.cullCapacity.y;
  diffuse = vec3(0.0);
  specularSum = vec3(0.0);
  if (covered) accumulateDirectionalLights(P, surface, diffuse, specularSum);
  for (uint first = 0u; first < count; first += UL_SHADE_BATCH) {
    uint k = first + gl_LocalInvocationIndex;
    if (k < count) sLights[gl_LocalInvocationIndex] = loadLight(lightLists[base + k]);
    barrier();
    uint batch = min(uint(UL_SHADE_BATCH), count - first);
    if (covered) {
      for (uint j = 0u; j < batch; ++j) {
        accumulateLightAt(sLights[j], P, surface, diffuse, specularSum);
      }
    }
    barrier();
  }
  return count;
}

// A pixel of a tile lit by its list: the colour to store (black where nothing covers it); records
// the lights it evaluated for the light-count view. Every pixel of the workgroup calls it, inside
// the image or not (the barriers above).
vec3 shadeTilePixel(bool inside, bool covered, uvec2 pixel, SurfacePoint s) {
  vec3 diffuse, specularSum;
  uint count = accumulateTileLights(covered, s.P, surfaceBrdf(s), diffuse, specularSum);
  if (inside) recordLightCount(pixel, covered ? count : 0u);
  return covered ? shadeSurface(s, frame.shading.x, diffuse, specularSum) : vec3(0.0);
}
#endif
