// Vertex inputs (the scene's Vertex layout, bound by gpu::Pipeline) for vertex shaders.
#ifndef UNILIGHT_SCENE_VERTEX_GLSL
#define UNILIGHT_SCENE_VERTEX_GLSL
#include "draw_constants.glsl"
#include "clip_position.glsl"

layout(location = 0) in vec3 inPosition;
layout(location = 1) in vec3 inNormal;
layout(location = 2) in vec4 inTangent;
layout(location = 3) in vec2 inUv;


#endif
