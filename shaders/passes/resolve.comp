#version 460
// Resolve: the HDR lighting result to display-ready 8-bit sRGB (exposure, the tone curve, the
// sRGB transfer function), or, in the light-count view, the lights evaluated per pixel as a heat
// map (0 .. full scale). It writes packed RGBA8 words to a buffer, which the pass then copies into
// the display image (a storage-image store costs lavapipe several times a buffer store).
#include "shared_types.h"
#include "point_light.h"
#include "heatmap.h"
#include "tonemap.h"

layout(local_size_x = UL_RESOLVE_WORKGROUP, local_size_y = UL_RESOLVE_WORKGROUP) in;
layout(set = 0, binding = UL_RESOLVE_BINDING_HDR, rgba16f) uniform readonly image2D hdrImage;
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_COUNT) readonly buffer CountBlock { uint lightCounts[]; };
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_EXPOSURE) readonly buffer ExposureBlock { ExposureState autoExposure; };
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_DISPLAY_WORDS) writeonly buffer DisplayBlock { uint displayWords[]; };
layout(push_constant) uniform Push { ResolveConstants pc; };
layout(constant_id = UL_SPEC_TONEMAP) const uint kToneMap = UL_TONEMAP_NONE;
layout(constant_id = UL_SPEC_AUTO_EXPOSURE) const uint kAutoExposure = 0u;
layout(constant_id = UL_SPEC_HEATMAP) const uint kHeatmap = 0u;

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= pc.sizeModeScale.x || p.y >= pc.sizeModeScale.y) return;
  uint pixel = p.y * pc.sizeModeScale.x + p.x;
  vec3 c;
  if (kHeatmap == 1u) {
    c = heatColor(float(lightCounts[pixel]) / float(pc.sizeModeScale.w));
  } else {
    float exposure = pc.exposure.x;
    if (kAutoExposure == 1u) exposure *= autoExposure.exposure;
    vec3 hdr = imageLoad(hdrImage, ivec2(p)).rgb;
    // UL_TONEMAP_NONE is encodeDisplay itself (exposure, clamp, sRGB): the seed's pixels exactly.
    if (kToneMap == UL_TONEMAP_NONE) c = encodeDisplay(hdr, exposure);
    else c = encodeDisplay(applyToneMap(hdr * exposure, kToneMap), 1.0);
  }
  displayWords[pixel] = packUnorm4x8(vec4(c, 1.0));
}
