// Ordered compaction for the culling workgroups, in two forms giving the same lists. Steps: each
// step hands every invocation some consecutive items in light-index order across the workgroup
// (coarse culling: UL_CULL_ITEMS, fine culling: UL_SPEC_CULL_LANE_ITEMS, to keep several loads in
// flight), and passing items are appended in that same order (orderedAppend: two barriers a step).
// Bitmasks (below, GPUs' way): a chunk's items tested with no barrier, then appended from their
// bits. Either way every list is sorted and the shading sums run in the brute-force loop's order
// (same image, deterministic).
#ifndef UNILIGHT_ORDERED_APPEND_GLSL
#define UNILIGHT_ORDERED_APPEND_GLSL
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require

shared uint sSubgroupPassCount[UL_COARSE_WORKGROUP];  // one per subgroup: enough for either pass
shared uint sListLength;
// 1: the workgroup is one subgroup (the culler's pick on CPU devices): its sum is the subgroup's,
// with no loop over subgroups, which llvmpipe would count against its loop budget every step.
layout(constant_id = UL_SPEC_CULL_ONE_SUBGROUP) const bool kOneSubgroup = false;

// This invocation's place in a step (coarse culling: items stepLane() * UL_CULL_ITEMS ..
// + UL_CULL_ITEMS - 1 of the step are its own).
uint stepLane() { return gl_SubgroupID * gl_SubgroupSize + gl_SubgroupInvocationID; }
uint stepItems() { return gl_NumSubgroups * gl_SubgroupSize * uint(UL_CULL_ITEMS); }

// Workgroup-wide exclusive prefix sum of n in invocation order; total receives the sum. Call
// from every invocation (uniform control flow). Defined for a type T (uint here; fine culling adds
// uvec2 for a block's packed counts) with SUMS, a shared array of one T per subgroup.
#define UL_DEFINE_WORKGROUP_EXCLUSIVE_ADD(T, NAME, SUMS)                  \
  T NAME(T n, out T total) {                                            \
    T before = subgroupExclusiveAdd(n);                                 \
    T sum = subgroupAdd(n);                                             \
    if (kOneSubgroup) {                                                 \
      total = sum;                                                      \
      return before;                                                    \
    }                                                                   \
    if (subgroupElect()) SUMS[gl_SubgroupID] = sum;                     \
    barrier();                                                          \
    T offset = T(0u);                                                   \
    total = T(0u);                                                      \
    for (uint s = 0u; s < gl_NumSubgroups; ++s) {                       \
      T c = SUMS[s];                                                    \
      if (s < gl_SubgroupID) offset += c;                               \
      total += c;                                                       \
    }                                                                   \
    barrier();                                                          \
    return offset + before;                                             \
  }
UL_DEFINE_WORKGROUP_EXCLUSIVE_ADD(uint, workgroupExclusiveAdd, sSubgroupPassCount)

// n: how many of this invocation's items pass. Returns the list position of its first passing
// item, and adds the step's passing items to sListLength.
uint orderedAppend(uint n) {
  uint total;
  uint offset = workgroupExclusiveAdd(n, total);
  offset += sListLength;  // read after that call's barriers, before the one below
  barrier();
  if (gl_LocalInvocationIndex == 0u) sListLength += total;
  if (kOneSubgroup) barrier();  // else the next step's scan has barriers before its read
  return offset;
}
// The bitmask form (UL_SPEC_CULL_BITMASK): a chunk's items are tested with no barrier between them,
// each passing item setting its bit (item k of list q: bit k % 32 of word q * kPassBitsListWords
// + k / 32); then invocation t takes the chunk's t-th run of consecutive words (passBitsRun),
// and one ordered append over the runs gives every passing item its slot in item order, as the
// steps above would. Define before including this file: UL_PASS_BITS_LISTS, the lists a workgroup
// marks at once (default 1), and UL_PASS_BITS_LIST_WORDS, a chunk's words (at most
// UL_CULL_BITMASK_CHUNK / 32, the default); either may be a specialization constant (the array is
// then as large as the pipeline needs: the NVIDIA driver keeps a declared shared array whole).
#ifndef UL_PASS_BITS_LISTS
#define UL_PASS_BITS_LISTS 1u
#endif
#ifndef UL_PASS_BITS_LIST_WORDS
#define UL_PASS_BITS_LIST_WORDS (UL_CULL_BITMASK_CHUNK / 32u)
#endif
const uint kPassBitsListWords = UL_PASS_BITS_LIST_WORDS;
shared uint sPassBits[UL_PASS_BITS_LISTS * kPassBitsListWords];
void clearPassBits(uint words) {  // the first `words` of each list
  for (uint w = gl_LocalInvocationIndex; w < words * uint(UL_PASS_BITS_LISTS); w += gl_NumSubgroups * gl_SubgroupSize)
    sPassBits[(w / words) * kPassBitsListWords + w % words] = 0u;
}
void markPassBit(uint q, uint k) { atomicOr(sPassBits[q * kPassBitsListWords + (k >> 5u)], 1u << (k & 31u)); }
uint passBits(uint q, uint w) { return sPassBits[q * kPassBitsListWords + w]; }
// This invocation's run of the chunk's words (x: first, y: past the last), the same for every list:
// runs in stepLane() order, the order workgroupExclusiveAdd sums in (a subgroup's invocations need
// not be consecutive in gl_LocalInvocationIndex).
uvec2 passBitsRun(uint words) {
  uint group = gl_NumSubgroups * gl_SubgroupSize;
  uint run = (words + group - 1u) / group;
  uint w0 = min(stepLane() * run, words);
  return uvec2(w0, min(w0 + run, words));
}
// The passing items of list q in the run.
uint passBitsCount(uint q, uvec2 run) {
  uint n = 0u;
  for (uint w = run.x; w < run.y; ++w) n += uint(bitCount(passBits(q, w)));
  return n;
}
#endif
