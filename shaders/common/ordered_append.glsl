// Ordered compaction for the culling workgroups: each step tests one light per invocation, in
// light-index order, and passing lights are appended in that same order, so every list is
// sorted and the shading sums run in the brute-force loop's order (same image, deterministic).
#ifndef UNILIGHT_ORDERED_APPEND_GLSL
#define UNILIGHT_ORDERED_APPEND_GLSL
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_ballot : require

shared uint sSubgroupPassCount[UL_COARSE_WORKGROUP];  // one per subgroup: enough for either pass
shared uint sListLength;

// The index of this invocation's item within a step of the workgroup (light-index order).
uint stepLane() { return gl_SubgroupID * gl_SubgroupSize + gl_SubgroupInvocationID; }

// Returns the position of this invocation's item in the list (valid if passes), and adds the
// step's passing items to sListLength. Call from every invocation (uniform control flow).
uint orderedAppend(bool passes) {
  uvec4 ballot = subgroupBallot(passes);
  uint before = subgroupBallotExclusiveBitCount(ballot);
  if (subgroupElect()) sSubgroupPassCount[gl_SubgroupID] = subgroupBallotBitCount(ballot);
  barrier();
  uint offset = sListLength, total = 0u;
  for (uint s = 0u; s < gl_NumSubgroups; ++s) {
    uint c = sSubgroupPassCount[s];
    if (s < gl_SubgroupID) offset += c;
    total += c;
  }
  barrier();
  if (gl_LocalInvocationIndex == 0u) sListLength += total;
  return offset + before;
}
#endif
