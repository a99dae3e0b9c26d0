// Per-draw push constants, shared by every raster pass's vertex and fragment shaders.
#ifndef UNILIGHT_DRAW_CONSTANTS_GLSL
#define UNILIGHT_DRAW_CONSTANTS_GLSL
layout(push_constant) uniform DrawBlock { DrawConstants draw; };
#endif
