#version 460
// Resolve: the HDR lighting result to display-ready 8-bit sRGB, or, in the light-count view,
// the lights evaluated per pixel as a heat map (0 .. full scale).
#include "shared_types.h"
#include "point_light.h"
#include "heatmap.h"

layout(local_size_x = UL_RESOLVE_WORKGROUP, local_size_y = UL_RESOLVE_WORKGROUP) in;
layout(set = 0, binding = UL_RESOLVE_BINDING_HDR) uniform sampler2D hdrImage;
layout(set = 0, binding = UL_RESOLVE_BINDING_OUT, rgba8) uniform writeonly image2D displayImage;
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_COUNT) readonly buffer CountBlock { uint lightCounts[]; };
layout(push_constant) uniform Push { ResolveConstants pc; };

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= pc.sizeModeScale.x || p.y >= pc.sizeModeScale.y) return;
  vec3 c;
  if (pc.sizeModeScale.z == 1u) {
    uint n = lightCounts[p.y * pc.sizeModeScale.x + p.x];
    c = heatColor(float(n) / float(pc.sizeModeScale.w));
  } else {
    c = encodeDisplay(texelFetch(hdrImage, ivec2(p), 0).rgb, pc.exposure.x);
  }
  imageStore(displayImage, ivec2(p), vec4(c, 1.0));
}
