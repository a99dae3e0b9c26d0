#version 460
// visibility-compute's shading pass: visibility's (visibility/visibility_shade.glsl), with the
// triangle ids read from the compute rasterizer's buffer in the technique's set.
#define UL_VISIBILITY_FROM_BUFFER
#include "../visibility/visibility_shade.glsl"
