#version 460
// Tile depth bounds for tiled and deferred culling: per 16x16 tile the min/max view depth of the
// depth buffer and a 32-bin depth mask (2.5D culling), and each coarse tile's min/max.
#include "lighting.glsl"
#include "culling.glsl"

layout(local_size_x = UL_TILE_SIZE, local_size_y = UL_TILE_SIZE) in;
layout(set = 0, binding = UL_BINDING_DEPTH) uniform sampler2D depthImage;
// 1: depth comes from the compute rasterizer's visibility buffer (y: depth bits) instead.
layout(constant_id = UL_SPEC_DEPTH_SOURCE) const uint kDepthSource = 0u;
layout(std430, set = 0, binding = UL_BINDING_VISIBILITY_BUFFER) readonly buffer VisibilityBlock { uvec2 visibility[]; };

shared uint sMin, sMax, sMask;

void main() {
  if (gl_LocalInvocationIndex == 0u) { sMin = 0x7F7FFFFFu; sMax = 0u; sMask = 0u; }
  barrier();
  uvec2 p = gl_GlobalInvocationID.xy;
  bool inside = p.x < uint(frame.viewport.x) && p.y < uint(frame.viewport.y);
  float z = 0.0;
  bool covered = false;
  if (inside) {
    float d = kDepthSource == 0u ? texelFetch(depthImage, ivec2(p), 0).r
                                 : uintBitsToFloat(visibility[p.y * uint(frame.viewport.x) + p.x].y);
    covered = d > 0.0;  // reverse-Z: 0 is the cleared far plane (sky)
    if (covered) {
      z = viewDepthFromDepth(vec2(p) + 0.5, d);
      atomicMin(sMin, floatBitsToUint(z));
      atomicMax(sMax, floatBitsToUint(z));
    }
  }
  barrier();
  if (covered) atomicOr(sMask, 1u << depthBinOf(z, uintBitsToFloat(sMin), uintBitsToFloat(sMax)));
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    uint tile = gl_WorkGroupID.y * frame.cullGrid.x + gl_WorkGroupID.x;
    tileDepthData[tile * 4u + 0u] = sMin;
    tileDepthData[tile * 4u + 1u] = sMax;
    tileDepthData[tile * 4u + 2u] = sMask;
    if (sMin <= sMax) {
      uint perCoarse = UL_COARSE_TILE_SIZE / UL_TILE_SIZE;
      uint coarse = (gl_WorkGroupID.y / perCoarse) * frame.cullCapacity.z + gl_WorkGroupID.x / perCoarse;
      uint coarseTiles = frame.cullCapacity.z * frame.cullCapacity.w;
      uint base = frame.cullGrid.x * frame.cullGrid.y * 4u;
      atomicMin(tileDepthData[base + coarse], sMin);
      atomicMax(tileDepthData[base + coarseTiles + coarse], sMax);
    }
  }
}
