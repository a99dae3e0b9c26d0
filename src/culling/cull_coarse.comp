#version 460
// Coarse culling: workgroups of (128x128 coarse tile, segment of cullSegments.y lights) test
// their lights against the coarse tile's frustum (side planes and depth range) and write the
// passing lights, in order, to the (tile, segment) list, each with the rectangle of the coarse
// tile's cells its sphere may reach where the fine pass tests cells (culling.glsl's packCoarseEntry). Many workgroups per coarse tile keep
// the whole chip busy at a million lights; the fine pass reads the segments in order.
#include "lighting.glsl"
#include "culling.glsl"

layout(local_size_x = UL_COARSE_WORKGROUP, local_size_x_id = UL_SPEC_CULL_GROUP) in;  // as cull_lists.comp
layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;
// 1: each entry carries its rectangle of cells, for the fine pass's cell test (light_culler.cpp);
// 0: the bare light index (the fine pass then reads no cells).
layout(constant_id = UL_SPEC_CULL_CELL_TEST) const uint kCellTest = 0u;
// n > 0: the segment's lights in chunks of n x 32, in ordered_append.glsl's bitmask form; 0: steps
// of stepItems() lights, an ordered append each (as cull_lists.comp's).
layout(constant_id = UL_SPEC_CULL_BITMASK) const uint kBitmaskWords = 0u;
const uint kBitmaskChunk = kBitmaskWords * 32u;
const uint kPassWords = kBitmaskWords == 0u ? 1u : kBitmaskWords;  // ordered_append.glsl's bits (one word where off)
#define UL_PASS_BITS_LIST_WORDS kPassWords
#include "ordered_append.glsl"

// Light i's entry: its index, with its rectangle of cells where the fine pass tests them.
uint coarseEntry(uint i, vec4 cellSlopes) {
  return kCellTest != 0u ? packCoarseEntry(i, viewSpheres[i], cellSlopes) : i;
}

void main() {
  uint coarse = gl_WorkGroupID.y * frame.cullCapacity.z + gl_WorkGroupID.x;
  uint coarseTiles = frame.cullCapacity.z * frame.cullCapacity.w;
  uint segments = frame.cullSegments.x;
  uint segment = gl_WorkGroupID.z;
  vec2 p0 = vec2(gl_WorkGroupID.xy * uint(UL_COARSE_TILE_SIZE));
  vec2 p1 = min(p0 + float(UL_COARSE_TILE_SIZE), frame.viewport.xy);
  float z0 = frame.projection.x, z1 = frame.projection.y;
  if (kCullMode == 0u) {  // tiles: the depth buffer's bounds (empty coarse tile: no lights)
    uint base = frame.cullGrid.x * frame.cullGrid.y * 4u;
    z0 = uintBitsToFloat(tileDepthData[base + coarse]);
    z1 = uintBitsToFloat(tileDepthData[base + coarseTiles + coarse]);
  }
  FrustumPlanes planes = frustumPlanes(p0, p1);
  vec4 cellSlopes = coarseCellSlopes(p0);
  if (gl_LocalInvocationIndex == 0u) sListLength = 0u;
  barrier();
  uint capacity = frame.cullCapacity.x;
  uint list = coarse * segments + segment;
  uint listBase = coarseTiles * segments + list * capacity;
  uint lightCount = frame.counts.x;
  uint begin = segment * frame.cullSegments.y;
  uint end = min(lightCount, begin + frame.cullSegments.y);
  bool empty = z0 > z1;
  if (kBitmaskWords != 0u) {
    uint group = gl_NumSubgroups * gl_SubgroupSize;
    for (uint first = begin; first < end && !empty; first += kBitmaskChunk) {
      uint n = min(kBitmaskChunk, end - first);
      uint words = (n + 31u) / 32u;
      clearPassBits(words);
      barrier();
      // UL_CULL_ITEMS lights an iteration, a workgroup apart (each load coalesced), unrolled.
      for (uint k0 = stepLane(); k0 < n; k0 += group * uint(UL_CULL_ITEMS)) {
        vec4 spheres[UL_CULL_ITEMS];
        for (uint j = 0u; j < uint(UL_CULL_ITEMS); ++j)
          if (k0 + j * group < n) spheres[j] = viewSpheres[first + k0 + j * group];
        for (uint j = 0u; j < uint(UL_CULL_ITEMS); ++j)
          if (k0 + j * group < n && sphereTouchesFrustum(spheres[j], planes, z0, z1)) markPassBit(0u, k0 + j * group);
      }
      barrier();
      uvec2 run = passBitsRun(words);
      uint slot = orderedAppend(passBitsCount(0u, run));
      for (uint w = run.x; w < run.y; ++w)
        for (uint bits = passBits(0u, w); bits != 0u; bits &= bits - 1u) {
          if (slot < capacity) coarseData[listBase + slot] = coarseEntry(first + w * 32u + uint(findLSB(bits)), cellSlopes);
          ++slot;
        }
      barrier();  // every run read before the next chunk clears the bits
    }
  }
  for (uint first = begin; first < end && !empty && kBitmaskWords == 0u; first += stepItems()) {
    uint i0 = first + stepLane() * uint(UL_CULL_ITEMS);
    uint passMask = 0u;
    for (uint j = 0u; j < uint(UL_CULL_ITEMS); ++j)
      if (i0 + j < end && sphereTouchesFrustum(viewSpheres[i0 + j], planes, z0, z1)) passMask |= 1u << j;
    uint slot = orderedAppend(bitCount(passMask));
    for (uint j = 0u; j < uint(UL_CULL_ITEMS); ++j)
      if ((passMask & (1u << j)) != 0u) {
        if (slot < capacity) coarseData[listBase + slot] = coarseEntry(i0 + j, cellSlopes);
        ++slot;
      }
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    coarseData[list] = min(sListLength, capacity);
    atomicMax(listState.maxCoarseLength, sListLength);
    if (sListLength > capacity) atomicOr(listState.overflow, UL_LIST_OVERFLOW_CUT);
  }
}
