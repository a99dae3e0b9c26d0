#version 460
// The caller's own lighting pass: each pixel adds the directional lights and then loops over its
// tile's culled lights through the installed include, with unilight's light equation.
#define UL_LIGHTS_SET 0
#define UL_LIGHTS_BINDING_POSITIONS 0
#define UL_LIGHTS_BINDING_PARAMS 1
#define UL_LIGHTS_BINDING_LISTS 2
#define UL_LIGHTS_BINDING_COUNTS 3
#define UL_LIGHTS_BINDING_GRID 4
#define UL_LIGHTS_BINDING_DIRECTIONAL 9
#include "unilight/glsl/lights.glsl"

layout(set = 0, binding = 5, rgba32f) uniform readonly image2D gPosition;
layout(set = 0, binding = 6, rgba32f) uniform readonly image2D gNormal;
layout(set = 0, binding = 7, rgba32f) uniform readonly image2D gAlbedo;
layout(std430, set = 0, binding = 8) writeonly buffer Shaded { vec4 shaded[]; };
layout(push_constant) uniform Constants { uvec2 size; uint directionalCount; } pc;
layout(local_size_x = 8, local_size_y = 8) in;

void main() {
  uvec2 p = gl_GlobalInvocationID.xy;
  if (p.x >= pc.size.x || p.y >= pc.size.y) return;
  vec4 P = imageLoad(gPosition, ivec2(p));
  vec3 color = vec3(0.0);
  if (P.w > 0.0) {
    vec3 N = imageLoad(gNormal, ivec2(p)).xyz;
    vec3 diffuse = vec3(0.0), specular = vec3(0.0);
    ulAccumulateDirectionalLights(pc.directionalCount, P.xyz, N, N, false, 1.0, diffuse, specular);
    ulAccumulateLights(ulListOf(p, 0.0), P.xyz, N, N, false, 1.0, diffuse, specular);
    color = imageLoad(gAlbedo, ivec2(p)).rgb * diffuse;
  }
  shaded[p.y * pc.size.x + p.x] = vec4(color, 1.0);
}
