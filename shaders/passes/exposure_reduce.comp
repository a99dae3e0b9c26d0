#version 460
// Auto exposure, step 1: each workgroup sums log(luminance) and counts the pixels of its block
// (the workgroup's width x UL_EXPOSURE_TILE_Y) that are lit (above UL_EXPOSURE_MIN_LUMINANCE),
// one column an invocation; each subgroup adds its columns (subgroupAdd), invocation 0 the
// subgroups' sums, and writes one partial. On CPU devices a workgroup is one subgroup
// (UL_SPEC_EXPOSURE_GROUP): llvmpipe reads and writes shared memory lane by lane and switches
// between a workgroup's subgroups at every barrier, which cost more than the sums themselves.
#extension GL_KHR_shader_subgroup_basic : require
#extension GL_KHR_shader_subgroup_arithmetic : require
#include "shared_types.h"
#include "tonemap.h"

layout(local_size_x = UL_EXPOSURE_TILE_X, local_size_x_id = UL_SPEC_EXPOSURE_GROUP) in;
layout(set = 0, binding = UL_RESOLVE_BINDING_HDR, rgba16f) uniform readonly image2D hdrImage;
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_PARTIALS) writeonly buffer PartialBlock { vec2 partials[]; };
layout(push_constant) uniform Push { ResolveConstants pc; };

shared vec2 subgroupSums[UL_EXPOSURE_TILE_X];  // one per subgroup (the workgroup is at most UL_EXPOSURE_TILE_X wide)

void main() {
  uint x = gl_GlobalInvocationID.x;
  uint y0 = gl_WorkGroupID.y * UL_EXPOSURE_TILE_Y;
  vec2 sum = vec2(0.0);  // x: sum of log L, y: pixels counted
  if (x < pc.sizeModeScale.x) {
    uint y1 = min(y0 + UL_EXPOSURE_TILE_Y, pc.sizeModeScale.y);
    for (uint y = y0; y < y1; ++y) {
      float L = luminance709(imageLoad(hdrImage, ivec2(x, y)).rgb);
      if (L > UL_EXPOSURE_MIN_LUMINANCE) sum += vec2(log(L), 1.0);
    }
  }
  sum = subgroupAdd(sum);
  if (subgroupElect()) subgroupSums[gl_SubgroupID] = sum;
  barrier();
  if (gl_LocalInvocationIndex == 0u) {
    vec2 total = subgroupSums[0];
    for (uint s = 1u; s < gl_NumSubgroups; ++s) total += subgroupSums[s];
    partials[gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x] = total;
  }
}
