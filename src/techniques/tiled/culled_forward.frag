#version 460
// Forward shading over culled lists (tiled: the pixel's 16x16 tile; clustered: its 32x32 tile x
// depth slice). The loop is the unified loop, over the pixel's list instead of every light.
#include "lighting.glsl"
#define UL_CULLING_SET UL_TECHNIQUE_SET  // this pass reads its culler's lists in the technique's set
#include "culling.glsl"
#include "light_lists.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "surface_fragment.glsl"

layout(constant_id = UL_SPEC_CULL_MODE) const uint kCullMode = 0u;
// Occluded fragments must not run: the light-count view writes from here.
layout(early_fragment_tests) in;
layout(location = 0) out vec4 outColor;

void main() {
  FragmentLighting f = beginFragmentLighting();
  uvec2 pixel = uvec2(gl_FragCoord.xy);
  float viewDepth = -(frame.viewFromWorld * vec4(f.s.P, 1.0)).z;
  uint list = listIndexOf(pixel, viewDepth, kCullMode == 1u);
  uint count = lightListCounts[list];
  uint base = listFirstEntry(list);
  accumulateDirectionalLights(f.s.P, f.brdf, f.diffuse, f.specularSum);
  for (uint k = 0u; k < count; ++k)
    accumulateListLightWorld(lightLists[base + k], f.s.P, f.brdf, f.diffuse, f.specularSum);
  recordLightCount(pixel, count + frame.counts.y);  // the list and the directional lights every pixel adds
  outColor = litColor(f);
}
