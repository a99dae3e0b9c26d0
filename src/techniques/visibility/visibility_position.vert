#version 460
// visibility: positions only (the fragment shader needs no varyings).
#include "lighting.glsl"
#include "scene_vertex.glsl"

void main() { gl_Position = clipPosition(frame.clipFromWorld, inPosition); }
