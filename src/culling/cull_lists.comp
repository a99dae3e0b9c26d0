#version 460
// Fine culling: one workgroup per tile (tiled, deferred: 16 px, bounded by the tile's depth and
// its 2.5D depth mask) or per cluster (clustered: 32 px x exponential depth slice). It tests only
// its coarse tile's list against the tile's view-space box. Run twice a frame with the same test:
//  - count (fillLists 0): each list's length, no entry written;
//  - fill (fillLists 1), after cull_scan.comp turned the lengths into offsets: the passing lights,
//    in light order, from the list's offset on. The lists are packed end to end, so memory is the
//    frame's entries, not lists x the longest list.
// The pass is a push constant, not a specialization, so both runs execute the same compiled test.
#include "lighting.glsl"
#include "culling.glsl"
#include "ordered_append.glsl"

// On CPU devices one subgroup (the culler picks): a workgroup's barriers cost llvmpipe a switch
// between its subgroups each, and one subgroup has none to switch to.
layout(local_size_x = UL_CULL_WORKGROUP, local_size_x_id = UL_SPEC_CULL_GROUP) in;
layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;
layout(push_constant) uniform ListPassBlock { uint fillLists; };

shared uint sFirstEntry, sRoom;

// Fill: the list's first entry, its offset within its scan block plus the block's (cull_scan.comp).
uint firstEntryOf(uint cluster, uint lists) {
  return lightListCounts[lists + cluster] + lightListCounts[2u * lists + cluster / uint(UL_SCAN_BLOCK)];
}

void main() {
  uvec3 id = gl_WorkGroupID;  // x, y: tile, z: depth slice
  uint cluster = (id.z * frame.cullGrid.y + id.y) * frame.cullGrid.x + id.x;
  uint lists = listCount();
  // Fill: an empty list has nothing to write but its (unread) first entry; clusters are mostly empty.
  if (fillLists != 0u && lightListCounts[cluster] == 0u) {
    if (gl_LocalInvocationIndex == 0u) lightListCounts[lists + cluster] = min(firstEntryOf(cluster, lists), frame.cullCapacity.y);
    return;
  }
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

  if (gl_LocalInvocationIndex == 0u) {
    sListLength = 0u;
    if (fillLists != 0u) {
      uint first = firstEntryOf(cluster, lists);
      uint capacity = frame.cullCapacity.y;
      // More entries than the buffer holds: the list is cut at the buffer's end (finishFrame grows it).
      uint room = capacity - min(first, capacity);
      sFirstEntry = first;
      sRoom = min(lightListCounts[cluster], room);
    }
  }
  barrier();
  uint firstEntry = sFirstEntry, room = sRoom;
  uint passing = 0u;  // count: this invocation's passing lights
  bool empty = z0 > z1;
  // The coarse tile's segments in order: the list stays sorted by light index.
  for (uint segment = 0u; segment < segments && !empty; ++segment) {
    uint coarseList = coarse * segments + segment;
    uint coarseCount = coarseData[coarseList];
    uint coarseBase = coarseTiles * segments + coarseList * frame.cullCapacity.x;
    for (uint first = 0u; first < coarseCount; first += gl_NumSubgroups * gl_SubgroupSize) {
      uint k = first + stepLane();
      uint i = k < coarseCount ? coarseData[coarseBase + k] : 0u;
      bool passes = false;
      if (k < coarseCount) {
        vec4 s = viewSpheres[i];
        passes = sphereTouchesBox(s, box);
        if (passes && kCullMode == 0u)
          passes = (depthMaskOfRange(-s.z - s.w, -s.z + s.w, z0, z1) & tileMask) != 0u;
      }
      if (fillLists == 0u) {
        passing += passes ? 1u : 0u;
      } else {
        uint slot = orderedAppend(passes ? 1u : 0u);
        if (passes && slot < room) lightLists[firstEntry + slot] = i;
      }
    }
  }
  if (fillLists == 0u) {
    uint length;
    workgroupExclusiveAdd(passing, length);
    if (gl_LocalInvocationIndex == 0u) {
      lightListCounts[cluster] = length;
      atomicMax(listState.maxListLength, length);
    }
  } else {
    barrier();
    if (gl_LocalInvocationIndex == 0u) {
      // What the shading reads: the list's first entry and its length as written, both within
      // the buffer (lists past its end are empty there: packed up to the end, then cut).
      lightListCounts[lists + cluster] = min(firstEntry, frame.cullCapacity.y);
      lightListCounts[cluster] = min(sListLength, room);
    }
  }
}
