#version 460
// tiled's depth pre-pass for scenes with alphaMode MASK materials: depth only where the surface is
// not cut out (scenes without them draw the pre-pass with no fragment shader at all).
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "alpha_test.glsl"

void main() { alphaTest(); }
