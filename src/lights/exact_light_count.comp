#version 460
// The exact light count of a frame, for bench's exact ideal: every pixel with a surface counts
// the lights whose range contains its surface point (rebuilt from the reverse-Z depth with the
// frame's matrices), by brute force over every light, with the shading's own test (point_light.h:
// 0 < d < range), plus the directional lights, which reach every point (as the light-count view
// counts them). One dispatch takes a chunk of lights and adds to the per-pixel counts, so no
// submission runs long. Untimed; never part of a frame.
#include "shared_types.h"

#define UL_EXACT_BATCH (UL_EXACT_COUNT_WORKGROUP * UL_EXACT_COUNT_WORKGROUP)
layout(local_size_x = UL_EXACT_COUNT_WORKGROUP, local_size_y = UL_EXACT_COUNT_WORKGROUP) in;

layout(std140, set = 0, binding = UL_BINDING_FRAME) uniform FrameBlock { FrameUniforms frame; };
layout(std430, set = 0, binding = UL_BINDING_LIGHTS) readonly buffer LightBlock { vec4 lightPositions[]; };
layout(set = 0, binding = UL_BINDING_DEPTH) uniform sampler2D depthImage;
layout(std430, set = 0, binding = UL_BINDING_LIGHT_COUNT) buffer CountBlock { uint lightsInRange[]; };
layout(push_constant) uniform ChunkBlock { uvec4 chunk; };  // x: first light, y: lights, z: width, w: height

shared vec4 batch[UL_EXACT_BATCH];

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
    if (base + gl_LocalInvocationIndex < chunk.y) batch[gl_LocalInvocationIndex] = lightPositions[chunk.x + base + gl_LocalInvocationIndex];
    barrier();
    const uint m = min(uint(UL_EXACT_BATCH), chunk.y - base);
    for (uint k = 0u; k < m; ++k) {
      const float d = length(P - batch[k].xyz);
      n += (d < batch[k].w && d > 0.0) ? 1u : 0u;
    }
  }
  // Directional lights (frame.counts.y) reach every surface point: counted once, with the first chunk.
  if (chunk.x == 0u) n += frame.counts.y;
  // Depth 0 is the far plane's clear value: no surface there.
  if (inside && depth > 0.0) lightsInRange[pixel.y * chunk.z + pixel.x] += n;
}
