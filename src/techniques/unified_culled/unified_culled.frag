#version 460
// unified-culled: the unified loop over this draw's own light list, which the CPU built from the
// lights whose range sphere touches the draw's bounding box.
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "surface_fragment.glsl"

layout(std430, set = UL_TECHNIQUE_SET, binding = UL_BINDING_LIGHT_INDICES) readonly buffer ListBlock { uint chunkLightLists[]; };
layout(constant_id = UL_SPEC_COUNT_LIGHTS) const uint kCountLights = 0u;
layout(std430, set = 0, binding = UL_BINDING_LIGHT_COUNT) buffer CountBlock { uint lightCounts[]; };
// Occluded fragments must not run: the light-count view writes from here.
layout(early_fragment_tests) in;
layout(location = 0) out vec4 outColor;

void main() {
  FragmentLighting f = beginFragmentLighting();
  accumulateDirectionalLights(f.s.P, f.brdf, f.diffuse, f.specularSum);
  for (uint k = 0u; k < draw.lightCount; ++k)
    accumulateListLightWorld(chunkLightLists[draw.firstLight + k], f.s.P, f.brdf, f.diffuse, f.specularSum);
  if (kCountLights != 0u) {
    uvec2 pixel = uvec2(gl_FragCoord.xy);
    // The draw's list and the directional lights every pixel adds.
    lightCounts[pixel.y * uint(frame.viewport.x) + pixel.x] = draw.lightCount + frame.counts.y;
  }
  outColor = litColor(f);
}
