#version 460
// Fine culling: one workgroup per group of lists that share a coarse tile — 4x4 tiles (tiled,
// deferred, visibility: 16 px, each bounded by its depth and 2.5D depth mask) or one 32 px tile's
// 24 depth slices (clustered). The workgroup walks the coarse tile's list once: each light's
// sphere is read once and tested against every list of the group (a bit mask), and each list
// receives its passing lights in light order. Reading a light once per group instead of once
// per tile is what keeps this pass off the L2 bandwidth at a million lights.
#include "lighting.glsl"
#include "culling.glsl"
#include "ordered_append.glsl"
#extension GL_KHR_shader_subgroup_ballot : require

layout(local_size_x = UL_CULL_WORKGROUP) in;
layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;

#define MAX_GROUP 32   // lists a workgroup can hold: 16 tiles, or UL_CLUSTER_SLICES clusters
#define MAX_SUBGROUPS (UL_CULL_WORKGROUP / 4)
shared uint sSegmentStart[UL_MAX_SEGMENTS];
shared vec4 sBoxLo[MAX_GROUP], sBoxHi[MAX_GROUP];  // the list's view-space box; w: z0 / z1
shared uint sDepthMask[MAX_GROUP];                   // tiles: 2.5D mask (0: no geometry or off screen)
shared uint sListOf[MAX_GROUP];                      // list index, or ~0u off screen
shared uint sGroupLength[MAX_GROUP];
shared uint sGroupCounts[MAX_SUBGROUPS][MAX_GROUP];
shared uint sAnyList;

void main() {
  bool tiles = kCullMode == 0u;
  uint groupSize = tiles ? uint(UL_CULL_GROUP * UL_CULL_GROUP) : uint(UL_CLUSTER_SLICES);
  uint tileSize = frame.cullGrid.w;
  uvec2 firstTile = tiles ? gl_WorkGroupID.xy * uint(UL_CULL_GROUP) : gl_WorkGroupID.xy;
  if (gl_LocalInvocationIndex == 0u) sAnyList = 0u;
  barrier();
  uint g = gl_LocalInvocationIndex;
  if (g < groupSize) {
    uvec2 tile = tiles ? firstTile + uvec2(g % uint(UL_CULL_GROUP), g / uint(UL_CULL_GROUP)) : firstTile;
    uint slice = tiles ? 0u : g;
    bool onScreen = tile.x < frame.cullGrid.x && tile.y < frame.cullGrid.y;
    float z0 = 1.0, z1 = 0.0;
    uint mask = 0xFFFFFFFFu;
    if (onScreen && tiles) {
      uint t = tile.y * frame.cullGrid.x + tile.x;
      z0 = uintBitsToFloat(tileDepthData[t * 4u + 0u]);
      z1 = uintBitsToFloat(tileDepthData[t * 4u + 1u]);
      mask = tileDepthData[t * 4u + 2u];
    } else if (onScreen) {
      z0 = slice == 0u ? 0.0 : sliceNear(slice);
      z1 = slice + 1u == uint(UL_CLUSTER_SLICES) ? frame.projection.y * 1.001 : sliceNear(slice + 1u);
    }
    bool live = onScreen && z0 <= z1;
    vec2 p0 = vec2(tile * tileSize);
    vec2 p1 = min(p0 + float(tileSize), frame.viewport.xy);
    TileBox box = tileBox(p0, p1, z0, z1);
    sBoxLo[g] = vec4(box.lo, z0);
    sBoxHi[g] = vec4(box.hi, z1);
    sDepthMask[g] = live ? mask : 0u;
    sListOf[g] = onScreen ? (slice * frame.cullGrid.y + tile.y) * frame.cullGrid.x + tile.x : ~0u;
    sGroupLength[g] = 0u;
    if (live) atomicOr(sAnyList, 1u);
  }
  barrier();
  bool empty = sAnyList == 0u;

  uint coarseTiles = frame.cullCapacity.z * frame.cullCapacity.w;
  uint segments = frame.cullSegments.x;
  uvec2 coarseXY = firstTile * tileSize / uint(UL_COARSE_TILE_SIZE);
  uint coarse = coarseXY.y * frame.cullCapacity.z + coarseXY.x;

  // The coarse tile's segment lists, read as one list in order: sSegmentStart[s] is where
  // segment s begins in it (an exclusive prefix sum of their lengths).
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
  barrier();

  uint capacity = frame.cullCapacity.y;
  uint coarseCapacity = frame.cullCapacity.x;
  uint coarseBase = coarseTiles * segments + coarse * segments * coarseCapacity;
  uint lane = stepLane();
  uint step = gl_NumSubgroups * gl_SubgroupSize;
  for (uint first = 0u; first < total; first += step) {
    uint v = first + lane;
    uint light = 0u, hits = 0u;
    if (v < total) {
      // The segment holding item v: the last one that starts at or before it.
      uint lo = 0u, hi = segments;
      while (hi - lo > 1u) {
        uint m = (lo + hi) / 2u;
        if (sSegmentStart[m] <= v) lo = m; else hi = m;
      }
      light = coarseData[coarseBase + lo * coarseCapacity + (v - sSegmentStart[lo])];
      vec4 s = viewSpheres[light];
      for (uint k = 0u; k < groupSize; ++k) {
        if (sDepthMask[k] == 0u) continue;
        TileBox b = TileBox(sBoxLo[k].xyz, sBoxHi[k].xyz);
        if (!sphereTouchesBox(s, b)) continue;
        if (tiles && (depthMaskOfRange(-s.z - s.w, -s.z + s.w, sBoxLo[k].w, sBoxHi[k].w) & sDepthMask[k]) == 0u)
          continue;
        hits |= 1u << k;
      }
    }
    // Per list: how many of each subgroup's lights pass, then each passing light's place.
    for (uint k = 0u; k < groupSize; ++k) {
      uvec4 ballot = subgroupBallot((hits & (1u << k)) != 0u);
      if (subgroupElect()) sGroupCounts[gl_SubgroupID][k] = subgroupBallotBitCount(ballot);
    }
    barrier();
    for (uint k = 0u; k < groupSize; ++k) {
      bool mine = (hits & (1u << k)) != 0u;
      uvec4 ballot = subgroupBallot(mine);
      if (mine) {
        uint slot = sGroupLength[k] + subgroupBallotExclusiveBitCount(ballot);
        for (uint sg = 0u; sg < gl_SubgroupID; ++sg) slot += sGroupCounts[sg][k];
        if (slot < capacity) lightLists[sListOf[k] * capacity + slot] = light;
      }
    }
    barrier();
    if (gl_LocalInvocationIndex < groupSize) {
      uint n = 0u;
      for (uint sg = 0u; sg < gl_NumSubgroups; ++sg) n += sGroupCounts[sg][gl_LocalInvocationIndex];
      sGroupLength[gl_LocalInvocationIndex] += n;
    }
    barrier();
  }
  if (g < groupSize && sListOf[g] != ~0u) {
    uint length = sGroupLength[g];
    uint n = min(length, capacity);
    lightListCounts[sListOf[g]] = n;
    atomicMax(listState.maxListLength, length);
    atomicAdd(listState.entries, n);
    if (length > capacity) atomicMax(listState.overflow, 1u);
  }
}
