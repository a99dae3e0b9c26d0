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

bool kindsNeedDirection(uint kinds) { return UL_KINDS_NEED_DIRECTION(kinds) != 0u; }
bool kindsNeedCone(uint kinds) { return UL_KINDS_NEED_CONE(kinds) != 0u; }
bool kindsNeedKind(uint kinds) { return UL_KINDS_NEED_KIND(kinds) != 0u; }

// Assembles l from entry i of a positions array (vec4) and a params array (GpuLightParams) as lights
// of `kinds` are evaluated: the parts they never read are zero, not loaded. A macro, so that any
// pair of arrays (the storage buffers here, unified.frag's uniform views of them) shares it.
#define UL_ASSEMBLE_LIGHT(l, positions, params, i, kinds)                            \
  l.positionRange = positions[i];                                                    \
  l.color = params[i].color;                                                         \
  l.attenuation = params[i].attenuation;                                             \
  l.direction = kindsNeedDirection(kinds) ? params[i].direction : vec4(0.0);         \
  l.cone = kindsNeedCone(kinds) ? params[i].cone : vec4(0.0);                        \
  l.kind = kindsNeedKind(kinds) ? params[i].kind : uvec4(0u)

// Light i as lights of `kinds` are evaluated.
GpuPointLight loadLightOfKinds(uint i, uint kinds) {
  GpuPointLight l;
  UL_ASSEMBLE_LIGHT(l, lightPositions, lightParams, i, kinds);
  return l;
}
GpuPointLight loadLight(uint i) { return loadLightOfKinds(i, kLightKinds); }

// The surface response: UL_SHADING_LAMBERT, _BLINN_PHONG or _PBR (brdf.h). Fixed for the pipeline
// where the renderer knows it (UL_SPEC_SPECULAR: 0 Lambert, 1 Blinn-Phong, 3 PBR), else (2) the
// frame's flags.y: the loop over lights then carries every model's code behind a uniform branch,
// which cost the H100's forward passes registers, and llvmpipe runs both sides of every branch.
layout(constant_id = UL_SPEC_SPECULAR) const uint kSpecular = 2u;
uint shadingModel() {
  return kSpecular == 2u ? frame.flags.y : kSpecular == 3u ? UL_SHADING_PBR
                                         : kSpecular == 1u ? UL_SHADING_BLINN_PHONG : UL_SHADING_LAMBERT;
}

// Light i's own position (point_light.h's lightPosition), reading only what it needs.
vec3 lightPositionOf(uint i) {
  vec4 sphere = lightPositions[i];
  if (!kindsNeedCone(kLightKinds) || lightParams[i].kind.x != UL_LIGHT_SPOT) return sphere.xyz;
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
  accumulateListLightAt(loadLightOfKinds(i, kListLightKinds), P, s, diffuse, specularSum);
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
