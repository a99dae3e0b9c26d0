#version 460
// normalmap: classic tangent-space normal mapping. Each light's vector is taken into tangent
// space here and handed to the fragment shader through interpolators: K lights a pass (the
// interpolator budget), so N lights take ceil(N / K) additive passes. Spot and directional lights'
// directions reach the fragment shader through the tangent frame (three more interpolators).
#include "lighting.glsl"
#include "scene_vertex.glsl"

layout(constant_id = UL_SPEC_LIGHTS_PER_PASS) const uint K = UL_DEFAULT_LIGHTS_PER_PASS;

layout(location = 0) out vec2 vUv;
layout(location = 1) out vec3 vViewTangent;   // camera - P, tangent space, unnormalized
layout(location = 2) out vec3 vToPTangent[UL_MAX_LIGHTS_PER_PASS];  // P - Pl, tangent space
layout(location = 2 + UL_MAX_LIGHTS_PER_PASS) out vec3 vTangentFrame[3];  // world T, B, N: tangentFromWorld's rows

void main() {
  vec3 N = normalize(inNormal);
  vec3 T = normalize(inTangent.xyz);
  vec3 B = cross(N, T) * (inTangent.w < 0.0 ? -1.0 : 1.0);
  mat3 tangentFromWorld = transpose(mat3(T, B, N));
  for (uint k = 0u; k < K; ++k) {
    uint i = draw.firstLight + k;
    vToPTangent[k] = k < draw.lightCount ? tangentFromWorld * (inPosition - lightPositionOf(i)) : vec3(0.0);
  }
  vTangentFrame = vec3[3](T, B, N);
  vViewTangent = tangentFromWorld * (frame.cameraPosition.xyz - inPosition);
  vUv = inUv;
  gl_Position = clipPosition(frame.clipFromWorld, inPosition);
}
