#version 460
// Resolve: the HDR lighting result to display-ready 8-bit sRGB (exposure, the tone curve, the
// sRGB transfer function), or, in the light-count view, the lights evaluated per pixel as a heat
// map (0 .. full scale). It writes packed RGBA8 words to a buffer, which the pass then copies into
// the display image (a storage-image store costs lavapipe several times a buffer store).
// Each invocation resolves UL_RESOLVE_PIXELS_X pixels of a row and stores their words at once:
// llvmpipe stores a buffer lane by lane, so one store of four words costs little more than one.
#include "shared_types.h"
#include "point_light.h"
#include "heatmap.h"
#include "tonemap.h"

layout(local_size_x = UL_RESOLVE_WORKGROUP, local_size_y = UL_RESOLVE_WORKGROUP) in;
layout(set = 0, binding = UL_RESOLVE_BINDING_HDR, rgba16f) uniform readonly image2D hdrImage;
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_COUNT) readonly buffer CountBlock { uint lightCounts[]; };
// The auto-exposure result as a uniform: llvmpipe reads a storage buffer lane by lane, a uniform once.
layout(std140, set = 0, binding = UL_RESOLVE_BINDING_EXPOSURE_UNIFORM) uniform ExposureBlock { ExposureState autoExposure; };
// Rows of UL_RESOLVE_PIXELS_X-word groups (a row's last group padded past the width).
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_DISPLAY_WORDS) writeonly buffer DisplayBlock { uvec4 displayWords[]; };
layout(std140, set = 0, binding = UL_RESOLVE_BINDING_SRGB_TABLE) uniform SrgbTableBlock { uvec4 srgbTable[UL_SRGB_TABLE_SIZE / 4]; };
// The same table as a storage buffer, for GPUs: a uniform read at an index that differs across a
// subgroup is serialized per distinct address on NVIDIA (the resolve took 0.08 to 0.25 ms at
// 1920x1080 on the H100 by how varied the image was, against 3b1970a's 0.024 with pow);
// llvmpipe reads a storage buffer lane by lane, a uniform in one gather.
layout(std430, set = 0, binding = UL_RESOLVE_BINDING_SRGB_TABLE_STORAGE) readonly buffer SrgbTableStorage { uvec4 srgbTableStorage[]; };
layout(constant_id = UL_SPEC_SRGB_TABLE_STORAGE) const uint kTableInStorage = 0u;
layout(push_constant) uniform Push { ResolveConstants pc; };
layout(constant_id = UL_SPEC_TONEMAP) const uint kToneMap = UL_TONEMAP_NONE;
layout(constant_id = UL_SPEC_AUTO_EXPOSURE) const uint kAutoExposure = 0u;
layout(constant_id = UL_SPEC_HEATMAP) const uint kHeatmap = 0u;
// GPUs store the display image directly: the words and their copy cost the H100 0.10 of the
// pass's 0.13 ms at 1920x1080 (docs/benchmarks.md, 2026-12-15); CPU devices keep the words.
layout(constant_id = UL_SPEC_RESOLVE_TO_IMAGE) const uint kToImage = 0u;
layout(set = 0, binding = UL_RESOLVE_BINDING_DISPLAY_IMAGE, rgba8) uniform writeonly image2D displayImage;

uint srgb8(float c) {
  uint bucket = srgbTableBucket(c);
  uint entry = kTableInStorage == 1u ? srgbTableStorage[bucket >> 2][bucket & 3u] : srgbTable[bucket >> 2][bucket & 3u];
  return srgb8FromTable(c, bucket, entry);
}

// The display word of pixel p (inside the image).
uint displayWord(ivec2 p, float exposure) {
  if (kHeatmap == 1u)
    return packUnorm4x8(vec4(heatColor(float(lightCounts[p.y * pc.sizeModeScale.x + p.x]) / float(pc.sizeModeScale.w)), 1.0));
  vec3 hdr = imageLoad(hdrImage, p).rgb;
  // UL_TONEMAP_NONE is the exposed colour itself, which the encoding clamps (the seed's transform).
  vec3 c = kToneMap == UL_TONEMAP_NONE ? hdr * exposure : applyToneMap(hdr * exposure, kToneMap);
  return srgb8(c.r) | (srgb8(c.g) << 8) | (srgb8(c.b) << 16) | 0xFF000000u;
}

void main() {
  uvec2 group = gl_GlobalInvocationID.xy;
  uint groupsPerRow = (pc.sizeModeScale.x + UL_RESOLVE_PIXELS_X - 1) / UL_RESOLVE_PIXELS_X;
  if (group.x >= groupsPerRow || group.y >= pc.sizeModeScale.y) return;
  float exposure = pc.exposure.x;
  if (kAutoExposure == 1u) exposure *= autoExposure.exposure;
  if (kToImage == 1u) {  // the word as the UNORM8 store gives it back exactly (k / 255 -> k)
    for (int i = 0; i < UL_RESOLVE_PIXELS_X; ++i) {
      ivec2 p = ivec2(int(group.x) * UL_RESOLVE_PIXELS_X + i, int(group.y));
      if (p.x < int(pc.sizeModeScale.x)) imageStore(displayImage, p, unpackUnorm4x8(displayWord(p, exposure)));
    }
    return;
  }
  uvec4 words;
  for (int i = 0; i < UL_RESOLVE_PIXELS_X; ++i) {
    // Padding past the width repeats the last pixel (the copy to the display image skips it).
    int x = min(int(group.x) * UL_RESOLVE_PIXELS_X + i, int(pc.sizeModeScale.x) - 1);
    words[i] = displayWord(ivec2(x, group.y), exposure);
  }
  displayWords[group.y * groupsPerRow + group.x] = words;
}
