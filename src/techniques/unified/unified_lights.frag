#version 460
// unified's fragment shader with the frame's first lights as flat varyings (first_lights.glsl):
// CPU devices, at up to UL_MAX_VARYING_LIGHTS point lights of one falloff.
#define UL_VARYING_LIGHTS
#include "unified_fragment.glsl"
