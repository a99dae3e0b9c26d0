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

#ifdef UL_VERTEX_STAGE
// The per-pixel techniques' vertex work (include scene_vertex.glsl and lighting.glsl first): the
// world position and the tangent frame to the fragment shader, and the clip position.
void emitSurfaceVertex() {
  vWorldPosition = inPosition;
  vNormal = inNormal;
  vTangent = inTangent;
  vUv = inUv;
  gl_Position = clipPosition(frame.clipFromWorld, inPosition);
}
#endif
#endif
