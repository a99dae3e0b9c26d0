// GLSL side of the shared lighting code: struct layouts, the point-light equation and the
// descriptor declarations every technique uses. Include after #version and extensions.
#ifndef UNILIGHT_LIGHTING_GLSL
#define UNILIGHT_LIGHTING_GLSL

#include "shared_types.h"
// The kinds of light this pipeline meets (shared_types.h: its absent kinds compile away).
layout(constant_id = UL_SPEC_LIGHT_KINDS) const uint kLightKinds = UL_LIGHT_KINDS_ALL;
#define UL_LIGHT_KINDS kLightKinds
#include "point_light.h"

layout(std140, set = 0, binding = UL_BINDING_FRAME) uniform FrameBlock { FrameUniforms frame; };
layout(std430, set = 0, binding = UL_BINDING_LIGHTS) readonly buffer LightBlock { vec4 lightPositions[]; };
layout(std430, set = 0, binding = UL_BINDING_LIGHT_PARAMS) readonly buffer LightParamBlock { GpuLightParams lightParams[]; };
layout(std430, set = 0, binding = UL_BINDING_MATERIALS) readonly buffer MaterialBlock { GpuMaterial materials[]; };

GpuPointLight loadLight(uint i) {
  GpuLightParams p = lightParams[i];
  return GpuPointLight(lightPositions[i], p.color, p.attenuation, p.direction, p.cone, p.kind);
}

// The frame's surface response: UL_SHADING_LAMBERT, _BLINN_PHONG or _PBR (brdf.h).
uint shadingModel() { return frame.flags.y; }

// Light i's own position (point_light.h's lightPosition), reading only what it needs.
vec3 lightPositionOf(uint i) {
  vec4 sphere = lightPositions[i];
  if (lightParams[i].kind.x != UL_LIGHT_SPOT) return sphere.xyz;
  return sphere.xyz - lightParams[i].direction.xyz * lightParams[i].cone.w;
}

// World-space evaluation of a loaded light at P for the surface s, l one of `kinds`.
void accumulateLightOfKindsAt(GpuPointLight l, uint kinds, vec3 P, SurfaceBrdf s, inout vec3 diffuse,
                              inout vec3 specularSum) {
  accumulateLightOfKinds(l, P - lightPositionOfKinds(l, kinds), l.direction.xyz, kinds, s, diffuse, specularSum);
}
void accumulateLightAt(GpuPointLight l, vec3 P, SurfaceBrdf s, inout vec3 diffuse, inout vec3 specularSum) {
  accumulateLightOfKindsAt(l, kLightKinds, P, s, diffuse, specularSum);
}
// A light of a culled list: never directional (no list holds them).
const uint kListLightKinds = kLightKinds & ~UL_LIGHT_KINDS_DIRECTIONAL;
void accumulateListLightAt(GpuPointLight l, vec3 P, SurfaceBrdf s, inout vec3 diffuse, inout vec3 specularSum) {
  accumulateLightOfKindsAt(l, kListLightKinds, P, s, diffuse, specularSum);
}
void accumulateListLightWorld(uint i, vec3 P, SurfaceBrdf s, inout vec3 diffuse, inout vec3 specularSum) {
  accumulateListLightAt(loadLight(i), P, s, diffuse, specularSum);
}

// World-space evaluation of light i at P (the unified loop body).
void accumulateLightWorld(uint i, vec3 P, SurfaceBrdf s, inout vec3 diffuse, inout vec3 specularSum) {
  accumulateLightAt(loadLight(i), P, s, diffuse, specularSum);
}

// Directional lights reach every pixel and no culled list holds them: the culled techniques add
// them with this loop before their list's (the brute-force techniques meet them in their own loop).
// Compiled out where the pipeline meets none: llvmpipe runs a loop's body once even for no lights.
uint directionalLight(uint k) { return frame.directionalLights[k / 4u][k % 4u]; }
void accumulateDirectionalLights(vec3 P, SurfaceBrdf s, inout vec3 diffuse, inout vec3 specularSum) {
  if ((kLightKinds & UL_LIGHT_KINDS_DIRECTIONAL) == 0u) return;
  for (uint k = 0u; k < frame.counts.y; ++k)
    accumulateLightOfKindsAt(loadLight(directionalLight(k)), UL_LIGHT_KINDS_DIRECTIONAL, P, s, diffuse, specularSum);
}

#endif
