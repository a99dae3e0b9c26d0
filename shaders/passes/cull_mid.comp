#version 460
// Mid culling: one workgroup per 32x32 mid tile tests its coarse tile's lists (every segment, in
// order) against the mid tile's view-space box: in tile mode bounded by the depth of its 2x2
// tiles (an empty mid tile gets no lights), in cluster mode over the whole depth range. Fine
// culling then reads one short list instead of the coarse tile's long ones.
#include "lighting.glsl"
#include "culling.glsl"
#include "ordered_append.glsl"

layout(local_size_x = UL_CULL_WORKGROUP) in;
layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;

void main() {
  uvec2 id = gl_WorkGroupID.xy;
  uint midX = frame.cullSegments.w;
  uint mid = id.y * midX + id.x;
  uint midTiles = midX * gl_NumWorkGroups.y;
  vec2 p0 = vec2(id * uint(UL_MID_TILE_SIZE));
  vec2 p1 = min(p0 + float(UL_MID_TILE_SIZE), frame.viewport.xy);
  float z0 = 0.0, z1 = frame.projection.y * 1.001;
  if (kCullMode == 0u) {  // the union of its tiles' depth bounds
    const uint perMid = UL_MID_TILE_SIZE / UL_TILE_SIZE;
    uint lo = 0x7F7FFFFFu, hi = 0u;
    for (uint ty = id.y * perMid; ty < min((id.y + 1u) * perMid, frame.cullGrid.y); ++ty)
      for (uint tx = id.x * perMid; tx < min((id.x + 1u) * perMid, frame.cullGrid.x); ++tx) {
        uint tile = ty * frame.cullGrid.x + tx;
        lo = min(lo, tileDepthData[tile * 4u + 0u]);
        hi = max(hi, tileDepthData[tile * 4u + 1u]);
      }
    z0 = uintBitsToFloat(lo);
    z1 = uintBitsToFloat(hi);
  }
  uint coarseTiles = frame.cullCapacity.z * frame.cullCapacity.w;
  uint segments = frame.cullSegments.x;
  uvec2 coarseXY = id * uint(UL_MID_TILE_SIZE) / uint(UL_COARSE_TILE_SIZE);
  uint coarse = coarseXY.y * frame.cullCapacity.z + coarseXY.x;
  TileBox box = tileBox(p0, p1, z0, z1);

  if (gl_LocalInvocationIndex == 0u) sListLength = 0u;
  barrier();
  uint capacity = frame.cullSegments.z;
  uint listBase = midTiles + mid * capacity;
  bool empty = z0 > z1;
  for (uint segment = 0u; segment < segments && !empty; ++segment) {
    uint coarseList = coarse * segments + segment;
    uint coarseCount = coarseData[coarseList];
    uint coarseBase = coarseTiles * segments + coarseList * frame.cullCapacity.x;
    for (uint first = 0u; first < coarseCount; first += gl_NumSubgroups * gl_SubgroupSize) {
      uint k = first + stepLane();
      uint i = k < coarseCount ? coarseData[coarseBase + k] : 0u;
      bool passes = k < coarseCount && sphereTouchesBox(viewSpheres[i], box);
      uint slot = orderedAppend(passes);
      if (passes && slot < capacity) midData[listBase + slot] = i;
    }
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    midData[mid] = min(sListLength, capacity);
    atomicMax(listState.maxMidLength, sListLength);
    if (sListLength > capacity) atomicMax(listState.overflow, 1u);
  }
}
