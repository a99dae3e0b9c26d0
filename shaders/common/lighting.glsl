// GLSL side of the shared lighting code: struct layouts, the point-light equation and the
// descriptor declarations every technique uses. Include after #version and extensions.
#ifndef UNILIGHT_LIGHTING_GLSL
#define UNILIGHT_LIGHTING_GLSL

#include "shared_types.h"
#include "point_light.h"

layout(std140, set = 0, binding = UL_BINDING_FRAME) uniform FrameBlock { FrameUniforms frame; };
layout(std430, set = 0, binding = UL_BINDING_LIGHTS) readonly buffer LightBlock { vec4 lightPositions[]; };
layout(std430, set = 0, binding = UL_BINDING_LIGHT_PARAMS) readonly buffer LightParamBlock { GpuLightParams lightParams[]; };
layout(std430, set = 0, binding = UL_BINDING_MATERIALS) readonly buffer MaterialBlock { GpuMaterial materials[]; };

GpuPointLight loadLight(uint i) {
  GpuLightParams p = lightParams[i];
  return GpuPointLight(lightPositions[i], p.color, p.attenuation);
}

// The frame's surface response: UL_SHADING_LAMBERT, _BLINN_PHONG or _PBR (brdf.h).
uint shadingModel() { return frame.flags.y; }

// World-space evaluation of light i at P for the surface s (the unified loop body).
void accumulateLightWorld(uint i, vec3 P, SurfaceBrdf s, inout vec3 diffuse, inout vec3 specularSum) {
  GpuPointLight l = loadLight(i);
  accumulatePointLight(P - l.positionRange.xyz, s, l.color.rgb, l.attenuation, l.positionRange.w, diffuse,
                       specularSum);
}

#endif
