#version 460
// The per-pixel techniques' vertex shader: world position and the tangent frame go to the
// fragment shader (the article's unified technique), nothing is lit here.
#define UL_VERTEX_STAGE
#include "lighting.glsl"
#include "scene_vertex.glsl"
#include "surface_varyings.glsl"

void main() { emitSurfaceVertex(); }
