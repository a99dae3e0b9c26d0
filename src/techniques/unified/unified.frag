#version 460
// unified's fragment shader (unified_fragment.glsl): the lights from the light buffers.
#include "unified_fragment.glsl"
