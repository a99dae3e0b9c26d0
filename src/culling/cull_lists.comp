#version 460
// Fine culling: one workgroup per tile (tiled, deferred: 16 px, bounded by the tile's depth and
// its 2.5D depth mask) or per cluster (clustered: 32 px x exponential depth slice). It tests only
// its coarse tile's list against the tile's view-space box. Runs twice a frame:
//  - count (fillLists 0), a workgroup per list: each list's length, and its first K =
//    cullSegments.z lights, in light order, into the culler's scratch (K per list);
//  - fill (fillLists 1), after cull_scan.comp turned the lengths into offsets and copied the lists
//    the scratch holds whole: an indirect dispatch of a workgroup per longer list, culling it
//    again (the same test, in light order) into its place.
// The lists are packed end to end, so memory is the frame's entries, not lists x the longest
// list. The scratch and the indirect fill spare short lists a second workgroup (on lavapipe a
// second workgroup per list cost tiled's cull half again, most of it the workgroups' own cost).
// The pass is a push constant, not a specialization, so both runs execute the same compiled test.
#include "lighting.glsl"
#include "culling.glsl"
#include "ordered_append.glsl"

// On CPU devices one subgroup (the culler picks): a workgroup's barriers cost llvmpipe a switch
// between its subgroups each, and one subgroup has none to switch to.
layout(local_size_x = UL_CULL_WORKGROUP, local_size_x_id = UL_SPEC_CULL_GROUP) in;
layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;
layout(push_constant) uniform ListPassBlock { uint fillLists; };
layout(std430, set = 0, binding = UL_BINDING_LIST_SCRATCH) buffer ScratchBlock { uint listScratch[]; };
layout(std430, set = 0, binding = UL_BINDING_LONG_LISTS) readonly buffer LongListBlock { uint longLists[]; };

void main() {
  uvec3 id = gl_WorkGroupID;  // x, y: tile, z: depth slice
  uint lists = listCount();
  uint kept = frame.cullSegments.z;
  uint firstEntry = 0u, room = 0u;
  if (fillLists != 0u) {  // this workgroup's list: the scan's level 0 named it
    uint longList = gl_WorkGroupID.y * uint(UL_LONG_LIST_DISPATCH_WIDTH) + gl_WorkGroupID.x;
    if (longList >= longLists[3]) return;  // the last row's rest
    uint list = longLists[4u + longList];
    uint tiles = frame.cullGrid.x * frame.cullGrid.y;
    id = uvec3(list % frame.cullGrid.x, (list % tiles) / frame.cullGrid.x, list / tiles);
    // The list's first entry: its offset within its scan block plus the block's (cull_scan.comp).
    uint capacity = frame.cullCapacity.y;
    firstEntry = min(lightListCounts[lists + list] + lightListCounts[2u * lists + list / uint(UL_SCAN_BLOCK)], capacity);
    // More entries than the buffer holds: the list is cut at the buffer's end (finishFrame grows
    // it), and lists past the end are empty there.
    room = min(lightListCounts[list], capacity - firstEntry);
  }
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

  if (gl_LocalInvocationIndex == 0u) sListLength = 0u;
  barrier();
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
      uint slot = orderedAppend(passes ? 1u : 0u);
      if (fillLists == 0u) {
        if (passes && slot < kept) listScratch[cluster * kept + slot] = i;
      } else {
        if (passes && slot < room) lightLists[firstEntry + slot] = i;
      }
    }
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    if (fillLists == 0u) {
      lightListCounts[cluster] = sListLength;
      atomicMax(listState.maxListLength, sListLength);
    } else {
      // What the shading reads: the list's first entry and its length as written, both within
      // the buffer.
      lightListCounts[lists + cluster] = firstEntry;
      lightListCounts[cluster] = min(sListLength, room);
    }
  }
}
