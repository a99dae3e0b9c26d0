#version 460
// Tile depth bounds for tiled and deferred culling: per 16x16 tile the min/max view depth of the
// depth buffer and a 32-bin depth mask (2.5D culling), and each coarse tile's min/max.
// One workgroup a tile. Its invocations share the tile's 256 pixels (one each on GPUs; on CPU
// devices the culler makes the workgroup one subgroup, 32 pixels an invocation for lavapipe's 8
// lanes, as cull_lists.comp explains); subgroups reduce first, so a workgroup does one shared
// atomic per subgroup rather than per pixel.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "lighting.glsl"
#include "culling.glsl"

layout(local_size_x = UL_TILE_SIZE * UL_TILE_SIZE, local_size_x_id = UL_SPEC_CULL_GROUP) in;
layout(set = 0, binding = UL_BINDING_DEPTH) uniform sampler2D depthImage;
// 1: depth comes from the compute rasterizer's visibility buffer (y: depth bits) instead.
layout(constant_id = UL_SPEC_DEPTH_SOURCE) const uint kDepthSource = 0u;
layout(std430, set = 0, binding = UL_BINDING_VISIBILITY_BUFFER) readonly buffer VisibilityBlock { uvec2 visibility[]; };

shared uint sMin, sMax, sMask;

// The view depth of the tile's m-th pixel of this invocation; false where it is outside the image
// or nothing covers it (reverse-Z: 0 is the cleared far plane, sky).
bool pixelViewDepth(uint m, out float z) {
  uint q = gl_LocalInvocationIndex + m * gl_WorkGroupSize.x;
  uvec2 p = gl_WorkGroupID.xy * uint(UL_TILE_SIZE) + uvec2(q % uint(UL_TILE_SIZE), q / uint(UL_TILE_SIZE));
  z = 0.0;
  if (p.x >= uint(frame.viewport.x) || p.y >= uint(frame.viewport.y)) return false;
  float d = kDepthSource == 0u ? texelFetch(depthImage, ivec2(p), 0).r
                               : uintBitsToFloat(visibility[p.y * uint(frame.viewport.x) + p.x].y);
  if (!(d > 0.0)) return false;
  z = viewDepthFromDepth(vec2(p) + 0.5, d);
  return true;
}

void main() {
  if (gl_LocalInvocationIndex == 0u) { sMin = 0x7F7FFFFFu; sMax = 0u; sMask = 0u; }
  barrier();
  const uint pixels = uint(UL_TILE_SIZE * UL_TILE_SIZE) / gl_WorkGroupSize.x;
  uint lo = 0x7F7FFFFFu, hi = 0u;  // positive floats order as their bits do
  for (uint m = 0u; m < pixels; ++m) {
    float z;
    if (pixelViewDepth(m, z)) {
      lo = min(lo, floatBitsToUint(z));
      hi = max(hi, floatBitsToUint(z));
    }
  }
  lo = subgroupMin(lo);
  hi = subgroupMax(hi);
  if (subgroupElect()) {
    atomicMin(sMin, lo);
    atomicMax(sMax, hi);
  }
  barrier();
  float zMin = uintBitsToFloat(sMin), zMax = uintBitsToFloat(sMax);
  uint mask = 0u;
  for (uint m = 0u; m < pixels; ++m) {
    float z;
    if (pixelViewDepth(m, z)) mask |= 1u << depthBinOf(z, zMin, zMax);
  }
  mask = subgroupOr(mask);
  if (subgroupElect()) atomicOr(sMask, mask);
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
