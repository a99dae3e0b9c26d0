#version 460
// Coarse culling: one workgroup per 128x128 coarse tile tests every light against the coarse
// tile's frustum (side planes and depth range) and writes the passing lights, in order.
#include "lighting.glsl"
#include "culling.glsl"
#include "ordered_append.glsl"

layout(local_size_x = UL_CULL_WORKGROUP) in;
layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;

void main() {
  uint coarse = gl_WorkGroupID.y * frame.cullCapacity.z + gl_WorkGroupID.x;
  uint coarseTiles = frame.cullCapacity.z * frame.cullCapacity.w;
  vec2 p0 = vec2(gl_WorkGroupID.xy * uint(UL_COARSE_TILE_SIZE));
  vec2 p1 = min(p0 + float(UL_COARSE_TILE_SIZE), frame.viewport.xy);
  float z0 = frame.projection.x, z1 = frame.projection.y;
  if (kCullMode == 0u) {  // tiles: the depth buffer's bounds (empty coarse tile: no lights)
    uint base = frame.cullGrid.x * frame.cullGrid.y * 4u;
    z0 = uintBitsToFloat(tileDepthData[base + coarse]);
    z1 = uintBitsToFloat(tileDepthData[base + coarseTiles + coarse]);
  }
  if (gl_LocalInvocationIndex == 0u) sListLength = 0u;
  barrier();
  uint capacity = frame.cullCapacity.x;
  uint listBase = coarseTiles + coarse * capacity;
  uint lightCount = frame.counts.x;
  bool empty = z0 > z1;
  for (uint first = 0u; first < lightCount && !empty; first += gl_NumSubgroups * gl_SubgroupSize) {
    uint i = first + stepLane();
    bool passes = i < lightCount && sphereTouchesFrustum(cullingSphere(lights[i]), p0, p1, z0, z1);
    uint slot = orderedAppend(passes);
    if (passes && slot < capacity) coarseData[listBase + slot] = i;
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    coarseData[coarse] = min(sListLength, capacity);
    atomicMax(listState.maxCoarseLength, sListLength);
    if (sListLength > capacity) atomicMax(listState.overflow, 1u);
  }
}
