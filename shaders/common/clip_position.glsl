// Every raster pass of a frame computes gl_Position with this same expression, so the depth
// pre-pass and later passes agree; later passes test GREATER_OR_EQUAL (reverse-Z) against it.
// The compute rasterizer's setup uses it too. ('invariant gl_Position' would say so as well, but
// glslang decorates a struct member with it, which the validation layer reports.)
#ifndef UNILIGHT_CLIP_POSITION_GLSL
#define UNILIGHT_CLIP_POSITION_GLSL
vec4 clipPosition(mat4 clipFromWorld, vec3 p) { return clipFromWorld * vec4(p, 1.0); }
#endif
