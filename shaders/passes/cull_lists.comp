#version 460
// Fine culling: one workgroup per tile (tiled, deferred: 16 px, bounded by the tile's depth and
// its 2.5D depth mask) or per cluster (clustered: 32 px x exponential depth slice). It tests only
// its coarse tile's list against the tile's view-space box and writes the passing lights in order.
#include "lighting.glsl"
#include "culling.glsl"
#include "ordered_append.glsl"

layout(local_size_x = UL_CULL_WORKGROUP) in;
layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;

shared uint sSegmentStart[UL_MAX_SEGMENTS];

void main() {
  uvec3 id = gl_WorkGroupID;  // x, y: tile, z: depth slice
  uint cluster = (id.z * frame.cullGrid.y + id.y) * frame.cullGrid.x + id.x;
  uint tileSize = frame.cullGrid.w;
  vec2 p0 = vec2(id.xy * tileSize);
  vec2 p1 = min(p0 + float(tileSize), frame.viewport.xy);
  float z0, z1;
  uint tileMask = 0xFFFFFFFFu;
  if (kCullMode == 0u) {
    uint tile = id.y * frame.cullGrid.x + id.x;
    z0 = uintBitsToFloat(tileDepthData[tile * 4u + 0u]);
    z1 = uintBitsToFloat(tileDepthData[tile * 4u + 1u]);
    tileMask = tileDepthData[tile * 4u + 2u];
  } else {
    z0 = sliceNear(id.z);
    z1 = id.z + 1u == uint(UL_CLUSTER_SLICES) ? frame.projection.y * 1.001 : sliceNear(id.z + 1u);
    if (id.z == 0u) z0 = 0.0;
  }
  uint coarseTiles = frame.cullCapacity.z * frame.cullCapacity.w;
  uint segments = frame.cullSegments.x;
  uvec2 coarseXY = id.xy * tileSize / uint(UL_COARSE_TILE_SIZE);
  uint coarse = coarseXY.y * frame.cullCapacity.z + coarseXY.x;
  TileBox box = tileBox(p0, p1, z0, z1);
  bool empty = z0 > z1;

  // The coarse tile's segment lists, read as one list in order: sSegmentStart[s] is where
  // segment s begins in it (an exclusive prefix sum of their lengths), so a step's items can
  // span segments and no step is spent on a half-empty segment.
  const uint perLane = (UL_MAX_SEGMENTS + UL_CULL_WORKGROUP - 1) / UL_CULL_WORKGROUP;
  uint s0 = stepLane() * perLane;
  uint laneCounts[perLane];
  uint laneSum = 0u;
  for (uint j = 0u; j < perLane; ++j) {
    uint seg = s0 + j;
    laneCounts[j] = !empty && seg < segments ? coarseData[coarse * segments + seg] : 0u;
    laneSum += laneCounts[j];
  }
  uint total;
  uint start = workgroupExclusiveAdd(laneSum, total);
  for (uint j = 0u; j < perLane; ++j) {
    if (s0 + j < uint(UL_MAX_SEGMENTS)) sSegmentStart[s0 + j] = start;
    start += laneCounts[j];
  }
  if (gl_LocalInvocationIndex == 0u) sListLength = 0u;
  barrier();

  uint capacity = frame.cullCapacity.y;
  uint listBase = cluster * capacity;
  uint coarseCapacity = frame.cullCapacity.x;
  uint coarseBase = coarseTiles * segments + coarse * segments * coarseCapacity;
  for (uint first = 0u; first < total; first += stepItems()) {
    uint v0 = first + stepLane() * uint(UL_CULL_ITEMS);
    // The segment holding item v0: the last one that starts at or before it.
    uint lo = 0u, hi = segments;
    while (hi - lo > 1u) {
      uint m = (lo + hi) / 2u;
      if (sSegmentStart[m] <= v0) lo = m; else hi = m;
    }
    uint seg = lo;
    uint passMask = 0u;
    uint lights[UL_CULL_ITEMS];
    for (uint j = 0u; j < uint(UL_CULL_ITEMS); ++j) {
      uint v = v0 + j;
      lights[j] = 0u;
      if (v >= total) continue;
      while (seg + 1u < segments && sSegmentStart[seg + 1u] <= v) ++seg;
      uint i = coarseData[coarseBase + seg * coarseCapacity + (v - sSegmentStart[seg])];
      lights[j] = i;
      vec4 s = viewSpheres[i];
      bool passes = sphereTouchesBox(s, box);
      if (passes && kCullMode == 0u)
        passes = (depthMaskOfRange(-s.z - s.w, -s.z + s.w, z0, z1) & tileMask) != 0u;
      if (passes) passMask |= 1u << j;
    }
    uint slot = orderedAppend(bitCount(passMask));
    for (uint j = 0u; j < uint(UL_CULL_ITEMS); ++j)
      if ((passMask & (1u << j)) != 0u) {
        if (slot < capacity) lightLists[listBase + slot] = lights[j];
        ++slot;
      }
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    uint n = min(sListLength, capacity);
    lightListCounts[cluster] = n;
    atomicMax(listState.maxListLength, sListLength);
    atomicAdd(listState.entries, n);
    if (sListLength > capacity) atomicMax(listState.overflow, 1u);
  }
}
