// Vertex inputs (the scene's Vertex layout, bound by gpu::Pipeline) for vertex shaders.
#ifndef UNILIGHT_SCENE_VERTEX_GLSL
#define UNILIGHT_SCENE_VERTEX_GLSL
#include "draw_constants.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv;

// Every raster pass of a frame computes gl_Position with this same expression, so the depth
// pre-pass and later passes agree; later passes test GREATER_OR_EQUAL (reverse-Z) against it.
// ('invariant gl_Position' would say so too, but glslang decorates a struct member with it,
// which the validation layer reports.)
vec4 clipPosition(mat4 clipFromWorld, vec3 p) { return clipFromWorld * vec4(p, 1.0); }

#endif
