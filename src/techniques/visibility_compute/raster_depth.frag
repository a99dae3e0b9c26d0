#version 460
// visibility-compute's depth resolve, for the forward pass of alphaMode BLEND surfaces after the
// shading: the compute raster's nearest depth at each pixel (the high word of its visibility
// word; 0, the far plane, where nothing is drawn) written to the depth buffer, so the blended
// draws test against the opaque surfaces as they do in the other techniques.
#include "lighting.glsl"

layout(std430, set = UL_TECHNIQUE_SET, binding = UL_BINDING_VISIBILITY_BUFFER) readonly buffer VisibilityBufferBlock {
  uvec2 visibilityBuffer[];  // x: triangle + 1, y: reverse-Z depth bits
};

void main() {
  uvec2 pixel = uvec2(gl_FragCoord.xy);
  gl_FragDepth = uintBitsToFloat(visibilityBuffer[pixel.y * uint(frame.viewport.x) + pixel.x].y);
}
