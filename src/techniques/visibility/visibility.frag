#version 460
// visibility, raster half: each pixel keeps only which triangle covers it (index + 1; 0 is sky).
#include "lighting.glsl"
#include "draw_constants.glsl"

layout(location = 0) out uint outTriangle;

void main() { outTriangle = draw.firstTriangle + uint(gl_PrimitiveID) + 1u; }
