#version 460
// visibility's raster for scenes with alphaMode MASK materials: visibility.frag with the
// material's alpha test first, so a cut-out pixel keeps the triangle behind it.
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "alpha_test.glsl"

layout(location = 0) out uint outTriangle;

void main() {
  alphaTest();
  outTriangle = draw.firstTriangle + uint(gl_PrimitiveID) + 1u;
}
