// The one point-light equation of unilight, shared word for word by every shader (through
// lighting.glsl) and by the C++ reference used in tests (src/core/lighting_reference.h).
//
// For a surface point P with normal N, and a light at Pl with colour x intensity c and attenuation
// factors A0, A1, A2 (the article, "Let There Be Light!", 2005):
//   d = |P - Pl|,  L = (P - Pl) / d,  att = 1 / (A0 + A1 d + A2 d^2),  C = att * max(N . -L, 0) * c
// Beyond the light's range it adds nothing: every technique applies this same cut-off, which is what
// lets the culled techniques reproduce the brute-force loop exactly. What the surface does with
// the light (Lambert, Blinn-Phong, glTF PBR) is brdf.h's.
#ifndef UNILIGHT_POINT_LIGHT_H
#define UNILIGHT_POINT_LIGHT_H

#ifdef __cplusplus
#define UL_FN inline
#define UL_INOUT(T) T&
#else
#define UL_FN
#define UL_INOUT(T) inout T
#endif

#include "brdf.h"

// toP: P - Pl, in any orthonormal frame in which the surface's N and V are also given (world
// space for the unified techniques, tangent space for normalmap). The light sample (direction to
// the light, incident radiance) goes to the surface response (brdf.h), which adds to the sums.
UL_FN void accumulatePointLight(vec3 toP, SurfaceBrdf surface, vec3 lightColor, vec4 attenuation,
                                float range, UL_INOUT(vec3) diffuse, UL_INOUT(vec3) specularSum) {
  float d = length(toP);
  if (!(d < range) || d <= 0.0f) return;
  vec3 L = toP / d;
  float att = 1.0f / (attenuation.x + attenuation.y * d + attenuation.z * d * d);
  vec3 radiance = lightColor * att;
  accumulateSurfaceResponse(surface, -L, radiance, diffuse, specularSum);
}

// A tangent-space normal-map texel (unorm rgb) to a unit normal; glTF conventions (+Y is green).
UL_FN vec3 decodeNormalTexel(vec3 texel, float normalScale) {
  vec3 n = texel * 2.0f - vec3(1.0f);
  n.x *= normalScale;
  n.y *= normalScale;
  return normalize(n);
}

// Tangent space to world: T, B = sign * cross(N, T), N (a right-handed MikkTSpace-style frame).
UL_FN vec3 tangentToWorld(vec3 nTangent, vec3 N, vec4 tangent) {
  vec3 T = vec3(tangent);
  vec3 B = cross(N, T) * tangent.w;
  return normalize(T * nTangent.x + B * nTangent.y + N * nTangent.z);
}

#endif

#ifndef UNILIGHT_OUTPUT_TRANSFORM
#define UNILIGHT_OUTPUT_TRANSFORM
// Display encoding of the final colour: exposure, clamp to [0, 1], sRGB transfer function.
UL_FN float linearToSrgb(float c) {
  c = clamp(c, 0.0f, 1.0f);
  return c <= 0.0031308f ? c * 12.92f : 1.055f * pow(c, 1.0f / 2.4f) - 0.055f;
}
UL_FN vec3 encodeDisplay(vec3 linearColor, float exposure) {
  vec3 c = linearColor * exposure;
  return vec3(linearToSrgb(c.x), linearToSrgb(c.y), linearToSrgb(c.z));
}
#endif
