// World-space surface varyings shared by the per-pixel techniques' vertex and fragment shaders.
#ifndef UNILIGHT_SURFACE_VARYINGS_GLSL
#define UNILIGHT_SURFACE_VARYINGS_GLSL
#ifdef UL_VERTEX_STAGE
#define UL_VARYING out
#else
#define UL_VARYING in
#endif
layout(location = 0) UL_VARYING vec3 vWorldPosition;
layout(location = 1) UL_VARYING vec3 vNormal;
layout(location = 2) UL_VARYING vec4 vTangent;
layout(location = 3) UL_VARYING vec2 vUv;
#endif
