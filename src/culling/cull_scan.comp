#version 460
// The packed lists' offsets: an exclusive prefix sum, in list order, of the lengths the count run
// of cull_lists.comp wrote. Two levels, one dispatch each:
//  - level 0: one workgroup per block of UL_SCAN_BLOCK lists writes each list's offset within its
//    block (lightListCounts[lists + i]) and the block's total (lightListCounts[2 lists + block]);
//  - level 1: one workgroup turns the block totals into the blocks' offsets, in place, and writes
//    the frame's entries and the overflow report (more entries than the buffer holds).
// The fill run adds the two offsets. Each invocation scans a run of consecutive items, so one
// subgroup-wide prefix sum per workgroup orders them all (ordered_append.glsl).
#include "lighting.glsl"
#include "culling.glsl"
#include "ordered_append.glsl"

layout(local_size_x = UL_SCAN_WORKGROUP, local_size_x_id = UL_SPEC_CULL_GROUP) in;
layout(push_constant) uniform ScanLevelBlock { uint scanLevel; };

shared float sSubgroupTotal[UL_COARSE_WORKGROUP];

// Workgroup-wide sum in float: only to tell a total of 2^32 or more, which the uint sum wraps.
float workgroupAddFloat(float x) {
  float sum = subgroupAdd(x);
  if (subgroupElect()) sSubgroupTotal[gl_SubgroupID] = sum;
  barrier();
  float total = 0.0;
  for (uint s = 0u; s < gl_NumSubgroups; ++s) total += sSubgroupTotal[s];
  return total;
}

void main() {
  uint lists = listCount();
  uint blocks = (lists + uint(UL_SCAN_BLOCK) - 1u) / uint(UL_SCAN_BLOCK);
  // Level 0: lengths at 0, offsets at `lists`; level 1: block totals (and offsets) at 2 lists.
  uint begin = scanLevel == 0u ? gl_WorkGroupID.x * uint(UL_SCAN_BLOCK) : 0u;
  uint end = scanLevel == 0u ? min(begin + uint(UL_SCAN_BLOCK), lists) : blocks;
  uint source = scanLevel == 0u ? 0u : 2u * lists;
  uint target = scanLevel == 0u ? lists : 2u * lists;
  uint group = gl_NumSubgroups * gl_SubgroupSize;
  uint run = (end - begin + group - 1u) / group;
  uint first = min(begin + stepLane() * run, end), last = min(first + run, end);

  uint mine = 0u;
  float mineFloat = 0.0;
  for (uint i = first; i < last; ++i) {
    uint n = lightListCounts[source + i];
    mine += n;
    mineFloat += float(n);
  }
  uint total;
  uint offset = workgroupExclusiveAdd(mine, total);
  for (uint i = first; i < last; ++i) {
    uint n = lightListCounts[source + i];  // read before it is overwritten (level 1 scans in place)
    lightListCounts[target + i] = offset;
    offset += n;
  }
  if (scanLevel == 0u) {
    if (gl_LocalInvocationIndex == 0u) lightListCounts[2u * lists + gl_WorkGroupID.x] = total;
    return;
  }
  // A block holds at most UL_SCAN_BLOCK x kMaxLights (2^30) entries: only this level can wrap.
  bool wrapped = workgroupAddFloat(mineFloat) >= 4294967296.0 * 0.99;
  if (gl_LocalInvocationIndex == 0u) {
    listState.entries = wrapped ? 0xFFFFFFFFu : total;
    if (wrapped || total > frame.cullCapacity.y) atomicMax(listState.overflow, 1u);
  }
}
