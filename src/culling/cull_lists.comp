#version 460
// Fine culling: one workgroup per tile (tiled, deferred: 16 px, bounded by the tile's depth and
// its 2.5D depth mask) or per cluster (clustered: 32 px x exponential depth slice). It tests only
// its coarse tile's list against the tile's view-space box, and writes its list packed, in one
// dispatch:
//  1. cull: the passing lights, in light order; the first K = cullSegments.z go to the list's
//     scratch (K a list), and the workgroup counts them all;
//  2. place: one invocation takes the list's first entry from the frame's counter
//     (atomicAdd on listState.entries) and reports an overflow (the lists want more entries than
//     the buffer holds, or the counter wrapped): the list is cut at the buffer's end and lists
//     past it are empty there (finishFrame grows the buffer and says record again);
//  3. copy: every invocation copies its share of the scratch into place;
//  4. only a list longer than K is culled a second time (the same test in the same order, so the
//     same lights), writing its lights from K on straight into place.
// The lists are packed end to end (memory is the frame's entries, not lists x the longest list),
// each list contiguous and in light order; which list comes first in the buffer varies.
// K is what the culler's scratch budget allows (culler_internal.h: at first 1/128 of the
// device-local heap within 64..512 MiB, at most 8192 a list; after a frame whose longest list
// passed K, the next power of two above it, within 1/64 of the heap), so lists cull twice only
// until the scratch has grown.
#include "lighting.glsl"
#include "culling.glsl"
#include "ordered_append.glsl"

// On CPU devices one subgroup (the culler picks): a workgroup's barriers cost llvmpipe a switch
// between its subgroups each, and one subgroup has none to switch to.
layout(local_size_x = UL_CULL_WORKGROUP, local_size_x_id = UL_SPEC_CULL_GROUP) in;
layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;
// Lights an invocation tests per step, consecutive in the coarse list (at most UL_MAX_CULL_LANE_ITEMS).
// CPU devices test several: llvmpipe's loop budget (shared_types.h) counts steps, and at one light
// a lane the 69k steps of a 550k-light coarse list ran past it, leaving the list's tail unwritten.
layout(constant_id = UL_SPEC_CULL_LANE_ITEMS) const uint kLaneItems = 1u;
// Written and read back by the same workgroup (step 3): coherent, with a buffer barrier between.
layout(std430, set = 0, binding = UL_BINDING_LIST_SCRATCH) coherent buffer ScratchBlock { uint listScratch[]; };

shared uint sFirstEntry, sRoom, sWanted;  // step 2's results, for the whole workgroup

// The list's region: its screen rectangle and depth range, as the culling test reads them.
struct ListRegion {
  TileBox box;
  float z0, z1;
  uint tileMask;
  uint coarse;
};

// Whether light i passes the region's test (its box; tiles: also their depth mask).
bool lightTouchesRegion(uint i, ListRegion region) {
  vec4 s = viewSpheres[i];
  bool passes = sphereTouchesBox(s, region.box);
  if (passes && kCullMode == 0u)
    passes = (depthMaskOfRange(-s.z - s.w, -s.z + s.w, region.z0, region.z1) & region.tileMask) != 0u;
  return passes;
}

// Steps 1 and 4: the coarse tile's segments in order, so the list stays sorted by light index.
// (Reading a chunk of segments as one list, a binary search a lane finding each entry's segment,
// cost lavapipe 20% more culling at 10k courtyard lights, 6b44aa2: reverted; a segment holds about
// one step of lights in the courtyard at 100k and 1M, so a GPU would gain little.)
// The lights that pass get slots 0, 1, ... in light order; toScratch: slots below `kept` go to the
// scratch at scratchBase; else slots from `kept` up to `room` go to lightLists at firstEntry.
void cullList(ListRegion region, bool toScratch, uint kept, uint scratchBase, uint firstEntry, uint room) {
  uint coarseTiles = frame.cullCapacity.z * frame.cullCapacity.w;
  uint segments = frame.cullSegments.x;
  bool empty = region.z0 > region.z1;
  for (uint segment = 0u; segment < segments && !empty; ++segment) {
    uint coarseList = region.coarse * segments + segment;
    uint coarseCount = coarseData[coarseList];
    uint coarseBase = coarseTiles * segments + coarseList * frame.cullCapacity.x;
    for (uint first = 0u; first < coarseCount; first += gl_NumSubgroups * gl_SubgroupSize * kLaneItems) {
      uint k0 = first + stepLane() * kLaneItems;
      // Each light index is read once (loops of a constant bound, unrolled: the array stays in registers).
      uint lights[UL_MAX_CULL_LANE_ITEMS];
      uint passMask = 0u;
      for (uint j = 0u; j < uint(UL_MAX_CULL_LANE_ITEMS); ++j) {
        if (j >= kLaneItems || k0 + j >= coarseCount) continue;
        lights[j] = coarseData[coarseBase + k0 + j];
        if (lightTouchesRegion(lights[j], region)) passMask |= 1u << j;
      }
      uint slot = orderedAppend(uint(bitCount(passMask)));
      for (uint j = 0u; j < uint(UL_MAX_CULL_LANE_ITEMS); ++j) {
        if (j >= kLaneItems || (passMask & (1u << j)) == 0u) continue;
        uint i = lights[j];
        if (toScratch) {
          if (slot < kept) listScratch[scratchBase + slot] = i;
        } else {
          if (slot >= kept && slot < room) lightLists[firstEntry + slot] = i;
        }
        ++slot;
      }
    }
  }
}

void main() {
  uvec3 id = gl_WorkGroupID;  // x, y: tile, z: depth slice
  uint lists = listCount();
  uint list = (id.z * frame.cullGrid.y + id.y) * frame.cullGrid.x + id.x;
  uint tileSize = frame.cullGrid.w;
  vec2 p0 = vec2(id.xy * tileSize);
  vec2 p1 = min(p0 + float(tileSize), frame.viewport.xy);
  ListRegion region;
  region.tileMask = 0xFFFFFFFFu;
  if (kCullMode == 0u) {
    uint tile = id.y * frame.cullGrid.x + id.x;
    region.z0 = uintBitsToFloat(tileDepthData[tile * 4u + 0u]);
    region.z1 = uintBitsToFloat(tileDepthData[tile * 4u + 1u]);
    region.tileMask = tileDepthData[tile * 4u + 2u];
  } else {
    region.z0 = sliceNear(id.z);
    region.z1 = id.z + 1u == uint(UL_CLUSTER_SLICES) ? frame.projection.y * 1.001 : sliceNear(id.z + 1u);
    if (id.z == 0u) region.z0 = 0.0;
  }
  uvec2 coarseXY = id.xy * tileSize / uint(UL_COARSE_TILE_SIZE);
  region.coarse = coarseXY.y * frame.cullCapacity.z + coarseXY.x;
  region.box = tileBox(p0, p1, region.z0, region.z1);
  uint kept = frame.cullSegments.z;
  uint scratchBase = list * kept;

  // 1. Cull into the scratch, counting the list.
  if (gl_LocalInvocationIndex == 0u) sListLength = 0u;
  barrier();
  cullList(region, true, kept, scratchBase, 0u, 0u);
  barrier();

  // 2. The list's place. An empty list takes no entries (and no atomic): entry 0, length 0.
  if (gl_LocalInvocationIndex == 0u) {
    uint wanted = sListLength;
    uint capacity = frame.cullCapacity.y;
    uint firstEntry = 0u;
    if (wanted > 0u) {
      firstEntry = atomicAdd(listState.entries, wanted);
      bool wrapped = firstEntry + wanted < firstEntry;  // the frame wants 2^32 entries or more
      if (wrapped) atomicOr(listState.overflow, UL_LIST_OVERFLOW_WRAPPED);
      if (wrapped || firstEntry + wanted > capacity) atomicOr(listState.overflow, UL_LIST_OVERFLOW_CUT);
      atomicMax(listState.maxListLength, wanted);
      if (wanted > frame.cullSegments.z) atomicAdd(listState.longLists, 1u);
      firstEntry = min(firstEntry, capacity);
    }
    uint room = min(wanted, capacity - firstEntry);  // what the buffer holds of it
    // What the shading reads: the list's first entry and its length as written, both within the buffer.
    lightListCounts[list] = room;
    lightListCounts[lists + list] = firstEntry;
    sFirstEntry = firstEntry;
    sRoom = room;
    sWanted = wanted;
    sListLength = 0u;  // for step 4
  }
  memoryBarrierBuffer();  // the scratch writes of step 1, for step 3's reads by other invocations
  barrier();
  uint firstEntry = sFirstEntry, room = sRoom;

  // 3. The scratch into place, spread over the workgroup.
  uint group = gl_NumSubgroups * gl_SubgroupSize;
  uint copied = min(room, kept);
  for (uint k = stepLane(); k < copied; k += group) lightLists[firstEntry + k] = listScratch[scratchBase + k];

  // 4. A list longer than the scratch: culled again, its lights from slot K on written in place.
  if (sWanted > kept && room > kept) cullList(region, false, kept, 0u, firstEntry, room);
}
