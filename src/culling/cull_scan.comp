#version 460
// The packed lists' offsets: an exclusive prefix sum, in list order, of the lengths the count run
// of cull_lists.comp wrote; then the short lists put in place. One dispatch a level:
//  - level 0: one workgroup per block of UL_SCAN_BLOCK lists writes each list's offset within its
//    block (lightListCounts[lists + i]) and the block's total (lightListCounts[2 lists + block]),
//    and names the lists longer than the count run's scratch for the indirect fill (longLists);
//  - level 1: one workgroup turns the block totals into the blocks' offsets, in place, and writes
//    the frame's entries and the overflow report (more entries than the buffer holds);
//  - level 2: one invocation per list that the scratch holds whole copies it to its offset (the
//    two offsets added), so short lists cost no second culling workgroup each.
// Each invocation scans a run of consecutive items, so one subgroup-wide prefix sum per workgroup
// orders them all (ordered_append.glsl).
#include "lighting.glsl"
#include "culling.glsl"
#include "ordered_append.glsl"

layout(local_size_x = UL_SCAN_WORKGROUP, local_size_x_id = UL_SPEC_CULL_GROUP) in;
layout(push_constant) uniform ScanLevelBlock { uint scanLevel; };
layout(std430, set = 0, binding = UL_BINDING_LIST_SCRATCH) readonly buffer ScratchBlock { uint listScratch[]; };
layout(std430, set = 0, binding = UL_BINDING_LONG_LISTS) buffer LongListBlock { uint longLists[]; };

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

// Level 2: list i at its offset, from the scratch, where the scratch holds it whole.
void copyShortList(uint i, uint lists) {
  uint listLength = lightListCounts[i];
  uint kept = frame.cullSegments.z;
  if (listLength > kept) return;  // culled again by the fill run
  uint capacity = frame.cullCapacity.y;
  uint firstEntry = min(lightListCounts[lists + i] + lightListCounts[2u * lists + i / uint(UL_SCAN_BLOCK)], capacity);
  // More entries than the buffer holds: cut at its end (finishFrame grows it); past it, empty.
  uint room = min(listLength, capacity - firstEntry);
  for (uint k = 0u; k < room; ++k) lightLists[firstEntry + k] = listScratch[i * kept + k];
  lightListCounts[lists + i] = firstEntry;
  lightListCounts[i] = room;
}

void main() {
  uint lists = listCount();
  if (scanLevel == 2u) {
    uint i = gl_GlobalInvocationID.x;
    if (i < lists) copyShortList(i, lists);
    return;
  }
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
    // Level 0: a list longer than the scratch is filled by the indirect run, in any order.
    if (scanLevel == 0u && n > frame.cullSegments.z) longLists[4u + atomicAdd(longLists[3], 1u)] = i;
  }
  if (scanLevel == 0u) {
    if (gl_LocalInvocationIndex == 0u) lightListCounts[2u * lists + gl_WorkGroupID.x] = total;
    return;
  }
  // A block holds at most UL_SCAN_BLOCK x kMaxLights (2^30) entries: only this level can wrap.
  bool wrapped = workgroupAddFloat(mineFloat) >= 4294967296.0 * 0.99;
  if (gl_LocalInvocationIndex == 0u) {
    // The indirect fill's workgroups: a workgroup a long list, in rows of at most
    // UL_LONG_LIST_DISPATCH_WIDTH (maxComputeWorkGroupCount is 65535 on many devices).
    uint longCount = longLists[3];
    longLists[0] = min(longCount, uint(UL_LONG_LIST_DISPATCH_WIDTH));
    longLists[1] = (longCount + uint(UL_LONG_LIST_DISPATCH_WIDTH) - 1u) / uint(UL_LONG_LIST_DISPATCH_WIDTH);
    listState.entries = wrapped ? 0xFFFFFFFFu : total;
    if (wrapped || total > frame.cullCapacity.y) atomicMax(listState.overflow, 1u);
  }
}
