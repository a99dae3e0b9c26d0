// unilight's culled lights in the caller's own shaders (installed as unilight/glsl/lights.glsl).
// Define the set and the five binding numbers, bind GpuLights' (or your) light buffers and the
// LightCuller's output, then loop over a pixel's list with the one point-light equation:
//
//   #define UL_LIGHTS_SET 0
//   #define UL_LIGHTS_BINDING_POSITIONS 0  // vec4[]: culling sphere (point: xyz + range) (CullLights::positions)
//   #define UL_LIGHTS_BINDING_PARAMS 1     // GpuLightParams[]: colour, A0..A2, type, direction, cone
//   #define UL_LIGHTS_BINDING_LISTS 2      // uint[]                         (CullOutput::lists)
//   #define UL_LIGHTS_BINDING_COUNTS 3     // uint[]                         (CullOutput::counts)
//   #define UL_LIGHTS_BINDING_GRID 4       // uniform                        (CullOutput::grid)
//   #define UL_LIGHTS_BINDING_DIRECTIONAL 5  // optional: uint[], the directional lights' indices
//   #include "unilight/glsl/lights.glsl"
//   ...
//   vec3 diffuse = vec3(0), specular = vec3(0);
//   ulAccumulateDirectionalLights(directionalCount, P, N, V, false, 1.0, diffuse, specular);
//   ulAccumulateLights(ulListOf(pixel, viewDepth), P, N, V, false, 1.0, diffuse, specular);
//
// Directional lights reach every pixel, so no list holds them (GpuLights gives them a culling
// sphere that reaches no tile): give their indices in the DIRECTIONAL buffer, as DeferredLighting
// takes them in DeferredLights::directional, and add them before the list, the brute-force order.
//
// The grid uniform is the culler's own (its FrameUniforms): the lists' layout and capacity and the
// clusters' depth slices of the frame it culled. Read it, never write it.
#ifndef UNILIGHT_GLSL_LIGHTS
#define UNILIGHT_GLSL_LIGHTS

#if !defined(UL_LIGHTS_SET) || !defined(UL_LIGHTS_BINDING_POSITIONS) || !defined(UL_LIGHTS_BINDING_PARAMS) || \
    !defined(UL_LIGHTS_BINDING_LISTS) || !defined(UL_LIGHTS_BINDING_COUNTS) || !defined(UL_LIGHTS_BINDING_GRID)
#error "define UL_LIGHTS_SET and UL_LIGHTS_BINDING_{POSITIONS,PARAMS,LISTS,COUNTS,GRID} before including lights.glsl"
#endif

#include "shared_types.h"
#include "point_light.h"

layout(std430, set = UL_LIGHTS_SET, binding = UL_LIGHTS_BINDING_POSITIONS) readonly buffer ULLightPositions {
  vec4 ulLightPositions[];
};
layout(std430, set = UL_LIGHTS_SET, binding = UL_LIGHTS_BINDING_PARAMS) readonly buffer ULLightParams {
  GpuLightParams ulLightParams[];
};
layout(std430, set = UL_LIGHTS_SET, binding = UL_LIGHTS_BINDING_LISTS) readonly buffer ULLightLists {
  uint ulLightLists[];
};
layout(std430, set = UL_LIGHTS_SET, binding = UL_LIGHTS_BINDING_COUNTS) readonly buffer ULLightListCounts {
  uint ulLightListCounts[];
};
layout(std140, set = UL_LIGHTS_SET, binding = UL_LIGHTS_BINDING_GRID) uniform ULCullGrid { FrameUniforms ulCull; };
#ifdef UL_LIGHTS_BINDING_DIRECTIONAL
layout(std430, set = UL_LIGHTS_SET, binding = UL_LIGHTS_BINDING_DIRECTIONAL) readonly buffer ULDirectionalLights {
  uint ulDirectionalLights[];
};
#endif

// The list of a pixel: its tile (viewDepth unused), or for clusters its tile and the slice of its
// positive view depth (metres). The slice expression is culling.glsl's sliceOfDepth.
uint ulListOf(uvec2 pixel, float viewDepth) {
  uvec2 tile = pixel / ulCull.cullGrid.w;
  uint slice = 0u;
  if (ulCull.cullGrid.z > 1u) {
    float s = log(max(viewDepth, ulCull.clusterDepth.y) / ulCull.clusterDepth.y) * ulCull.clusterDepth.z;
    slice = min(uint(max(s, 0.0)), uint(UL_CLUSTER_SLICES - 1));
  }
  return (slice * ulCull.cullGrid.y + tile.y) * ulCull.cullGrid.x + tile.x;
}

// The seed's surface response: Lambert, with Blinn-Phong when `specular` (brdf.h).
SurfaceBrdf ulSurface(vec3 N, vec3 V, bool specular, float shininess) {
  return makeSurfaceBrdf(specular ? UL_SHADING_BLINN_PHONG : UL_SHADING_LAMBERT, N, V, vec3(1.0), 0.0, 1.0, shininess);
}

// Adds light i at world position P with unilight's light equation (point_light.h), any type.
void ulAccumulateLight(uint i, vec3 P, SurfaceBrdf surface, inout vec3 diffuse, inout vec3 specularSum) {
  GpuLightParams p = ulLightParams[i];
  GpuPointLight l = GpuPointLight(ulLightPositions[i], p.color, p.attenuation, p.direction, p.cone, p.kind);
  accumulateLight(l, P - lightPosition(l), p.direction.xyz, surface, diffuse, specularSum);
}

// Adds every light of `list` at world position P (normal N, view vector V) to diffuse and
// specularSum. Point and spot lights: directional lights are in no list (ulAccumulateDirectionalLights).
void ulAccumulateLights(uint list, vec3 P, vec3 N, vec3 V, bool specular, float shininess,
                        inout vec3 diffuse, inout vec3 specularSum) {
  // Packed lists (CullOutput): the lengths of every list, then their first entries.
  uint base = ulLightListCounts[ulCull.cullGrid.x * ulCull.cullGrid.y * ulCull.cullGrid.z + list];
  uint n = ulLightListCounts[list];
  SurfaceBrdf surface = ulSurface(N, V, specular, shininess);
  for (uint k = 0u; k < n; ++k) ulAccumulateLight(ulLightLists[base + k], P, surface, diffuse, specularSum);
}

#ifdef UL_LIGHTS_BINDING_DIRECTIONAL
// Adds the first `count` lights the DIRECTIONAL buffer names (directional lights: every pixel
// gets them) at P, as ulAccumulateLights adds a list's.
void ulAccumulateDirectionalLights(uint count, vec3 P, vec3 N, vec3 V, bool specular, float shininess,
                                   inout vec3 diffuse, inout vec3 specularSum) {
  SurfaceBrdf surface = ulSurface(N, V, specular, shininess);
  for (uint k = 0u; k < count; ++k) ulAccumulateLight(ulDirectionalLights[k], P, surface, diffuse, specularSum);
}
#endif

#endif
