#version 460
// Auto exposure, step 2: one workgroup adds the reduce pass's partials and writes the frame's
// log-average luminance and exposure (key / average) for the resolve, all on the GPU.
#include "shared_types.h"

layout(local_size_x = UL_EXPOSURE_FINAL_WORKGROUP) in;
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_PARTIALS) readonly buffer PartialBlock { vec2 partials[]; };
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_EXPOSURE) writeonly buffer ExposureBlock { ExposureState result; };
layout(push_constant) uniform Push { ResolveConstants pc; };

shared vec2 sums[UL_EXPOSURE_FINAL_WORKGROUP];

void main() {
  uint i = gl_LocalInvocationID.x;
  vec2 sum = vec2(0.0);
  for (uint k = i; k < pc.exposureGrid.x; k += UL_EXPOSURE_FINAL_WORKGROUP) sum += partials[k];
  sums[i] = sum;
  for (uint step = UL_EXPOSURE_FINAL_WORKGROUP / 2; step > 0; step /= 2) {
    barrier();
    if (i < step) sums[i] += sums[i + step];
  }
  if (i == 0) {
    vec2 total = sums[0];
    float logAverage = total.y > 0.0 ? total.x / total.y : 0.0;
    float average = exp(logAverage);
    result.logAverage = logAverage;
    result.pixels = total.y;
    result.averageLuminance = average;
    result.exposure = total.y > 0.0 ? pc.exposure.y / average : 1.0;
  }
}
