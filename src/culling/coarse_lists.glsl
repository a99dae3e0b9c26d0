// The coarse lists, the culler's own (cull_coarse.comp writes them, cull_lists.comp reads them):
// coarseData holds each (coarse tile, segment) list's length, then the lists, cullCapacity.x
// light indices each; coarseSpheres holds, at the same slot of each list, that light's view
// sphere. Fine culling tests the spheres as they lie, contiguous, and reads a light's index only
// when it passes: a coarse list entry costs it 16 bytes read in order, not a 4-byte index and
// then a 16-byte gather from anywhere in viewSpheres (a 32-byte sector each on NVIDIA).
#ifndef UNILIGHT_COARSE_LISTS_GLSL
#define UNILIGHT_COARSE_LISTS_GLSL
layout(std430, set = UL_CULLING_SET, binding = UL_BINDING_COARSE_SPHERES) buffer CoarseSphereBlock { vec4 coarseSpheres[]; };

// List (coarse tile, segment)'s length, and the slot of its entry 0 in coarseSpheres; its
// indices start at coarseIndexBase in coarseData.
uint coarseList(uint coarse, uint segment) { return coarse * frame.cullSegments.x + segment; }
uint coarseSlotBase(uint list) { return list * frame.cullCapacity.x; }
uint coarseIndexBase(uint list) {
  return frame.cullCapacity.z * frame.cullCapacity.w * frame.cullSegments.x + coarseSlotBase(list);
}
#endif
