#version 460
// Auto exposure, step 1: each workgroup sums log(luminance) and counts the pixels of its
// UL_EXPOSURE_TILE_X x UL_EXPOSURE_TILE_Y block that are lit (above UL_EXPOSURE_MIN_LUMINANCE),
// one column an invocation, then adds its columns in shared memory and writes one partial.
#include "shared_types.h"
#include "tonemap.h"

layout(local_size_x = UL_EXPOSURE_TILE_X) in;
layout(set = 0, binding = UL_RESOLVE_BINDING_HDR, rgba16f) uniform readonly image2D hdrImage;
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_PARTIALS) writeonly buffer PartialBlock { vec2 partials[]; };
layout(push_constant) uniform Push { ResolveConstants pc; };

shared vec2 columnSums[UL_EXPOSURE_TILE_X];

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
  columnSums[gl_LocalInvocationID.x] = sum;
  for (uint step = UL_EXPOSURE_TILE_X / 2; step > 0; step /= 2) {
    barrier();
    if (gl_LocalInvocationID.x < step) columnSums[gl_LocalInvocationID.x] += columnSums[gl_LocalInvocationID.x + step];
  }
  if (gl_LocalInvocationID.x == 0)
    partials[gl_WorkGroupID.y * gl_NumWorkGroups.x + gl_WorkGroupID.x] = columnSums[0];
}
