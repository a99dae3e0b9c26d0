#version 460
// The exact light count of a frame, for bench's exact ideal: every pixel with a surface counts
// the lights that reach its surface point (rebuilt from the reverse-Z depth with the frame's
// matrices), by brute force over every light, with the shading's own tests (point_light.h's
// sampleLight): a point light where 0 < d < range; a spot light there and inside its outer cone
// (its cone factor above 0), not its culling sphere; a directional light everywhere. One dispatch
// takes a chunk of lights and adds to the per-pixel counts, so no submission runs long. Untimed;
// never part of a frame.
#include "shared_types.h"
#include "point_light.h"

#define UL_EXACT_BATCH (UL_EXACT_COUNT_WORKGROUP * UL_EXACT_COUNT_WORKGROUP)
layout(local_size_x = UL_EXACT_COUNT_WORKGROUP, local_size_y = UL_EXACT_COUNT_WORKGROUP) in;

layout(std140, set = 0, binding = UL_BINDING_FRAME) uniform FrameBlock { FrameUniforms frame; };
layout(std430, set = 0, binding = UL_BINDING_LIGHTS) readonly buffer LightBlock { vec4 lightPositions[]; };
layout(std430, set = 0, binding = UL_BINDING_LIGHT_PARAMS) readonly buffer ParamsBlock { GpuLightParams lightParams[]; };
layout(set = 0, binding = UL_BINDING_DEPTH) uniform sampler2D depthImage;
layout(std430, set = 0, binding = UL_BINDING_LIGHT_COUNT) buffer CountBlock { uint lightsInRange[]; };
layout(push_constant) uniform ChunkBlock { uvec4 chunk; };  // x: first light, y: lights, z: width, w: height

shared GpuPointLight batch[UL_EXACT_BATCH];

// Does light l reach P? sampleLight's conditions for a radiance above zero.
bool reaches(GpuPointLight l, vec3 P) {
  if (l.kind.x == UL_LIGHT_DIRECTIONAL) return true;
  vec3 toP = P - lightPosition(l);
  float d = length(toP);
  if (!(d < lightRange(l)) || d <= 0.0) return false;
  return l.kind.x != UL_LIGHT_SPOT || dot(vec3(l.direction), toP / d) * l.cone.x + l.cone.y > 0.0;
}

void main() {
  const uvec2 pixel = gl_GlobalInvocationID.xy;
  const bool inside = pixel.x < chunk.z && pixel.y < chunk.w;
  const float depth = inside ? texelFetch(depthImage, ivec2(pixel), 0).r : 0.0;
  const vec2 ndc = (vec2(pixel) + 0.5) * frame.viewport.zw * 2.0 - 1.0;
  const vec4 v = frame.viewFromClip * vec4(ndc, depth, 1.0);
  const vec3 P = (frame.worldFromView * vec4(v.xyz / v.w, 1.0)).xyz;
  uint n = 0u;
  for (uint base = 0u; base < chunk.y; base += UL_EXACT_BATCH) {
    barrier();
    if (base + gl_LocalInvocationIndex < chunk.y) {
      uint i = chunk.x + base + gl_LocalInvocationIndex;
      GpuLightParams p = lightParams[i];
      batch[gl_LocalInvocationIndex] = GpuPointLight(lightPositions[i], p.color, p.attenuation, p.direction, p.cone, p.kind);
    }
    barrier();
    const uint m = min(uint(UL_EXACT_BATCH), chunk.y - base);
    for (uint k = 0u; k < m; ++k) n += reaches(batch[k], P) ? 1u : 0u;
  }
  // Depth 0 is the far plane's clear value: no surface there.
  if (inside && depth > 0.0) lightsInRange[pixel.y * chunk.z + pixel.x] += n;
}
