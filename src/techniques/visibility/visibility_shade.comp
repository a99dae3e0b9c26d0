#version 460
// visibility's shading pass: triangle ids from the visibility image (visibility_shade.glsl).
#include "visibility_shade.glsl"
