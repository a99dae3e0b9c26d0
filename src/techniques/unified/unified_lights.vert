#version 460
// The per-pixel vertex shader (shaders/passes/surface.vert) that also hands the frame's first
// kUnrolledLights lights to unified_lights.frag as flat varyings (first_lights.glsl): read here,
// where llvmpipe loads a uniform once for all lanes, instead of gathered per fragment.
#extension GL_EXT_control_flow_attributes : require
#define UL_VERTEX_STAGE
#define UL_VARYING_LIGHTS
#include "lighting.glsl"
#include "scene_vertex.glsl"
#include "surface_varyings.glsl"
#include "first_lights.glsl"

void main() {
  vWorldPosition = inPosition;
  vNormal = inNormal;
  vTangent = inTangent;
  vUv = inUv;
  gl_Position = clipPosition(frame.clipFromWorld, inPosition);
  [[unroll]] for (uint k = 0u; k < min(kUnrolledLights, uint(UL_MAX_VARYING_LIGHTS)); ++k) {
    vLights[3u * k] = firstLightPositions[k];
    vLights[3u * k + 1u] = firstLightParams[k].color;
    vLights[3u * k + 2u] = firstLightParams[k].attenuation;
  }
}
