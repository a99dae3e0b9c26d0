// Reading the culled light lists in shading passes: which list a pixel uses, and the optional
// lights-evaluated-per-pixel count of the light-count view.
#ifndef UNILIGHT_LIGHT_LISTS_GLSL
#define UNILIGHT_LIGHT_LISTS_GLSL

layout(constant_id = UL_SPEC_COUNT_LIGHTS) const uint kCountLights = 0u;
layout(std430, set = 0, binding = UL_BINDING_LIGHT_COUNT) buffer CountBlock { uint lightCounts[]; };

// The tile (viewDepth ignored) or cluster list index of a pixel.
uint listIndexOf(uvec2 pixel, float viewDepth, bool clustered) {
  uvec2 tile = pixel / frame.cullGrid.w;
  uint slice = clustered ? sliceOfDepth(viewDepth) : 0u;
  return (slice * frame.cullGrid.y + tile.y) * frame.cullGrid.x + tile.x;
}

void recordLightCount(uvec2 pixel, uint count) {
  if (kCountLights != 0u) lightCounts[pixel.y * uint(frame.viewport.x) + pixel.x] = count;
}
#endif
