// The one light equation of unilight, shared word for word by every shader (through
// lighting.glsl) and by the C++ reference used in tests (src/core/lighting_reference.h).
//
// It is two functions, so that the seam between them is one call: sampleLight, what a light gives
// a surface point (the direction towards the light and the radiance arriving from it), and
// accumulateLightSample, the surface's response to it.
//
// A point light at Pl with colour x intensity c lights P at distance d = |P - Pl| with c x att(d):
//   the article's attenuation ("Let There Be Light!", 2005): att = 1 / (A0 + A1 d + A2 d^2), or
//   glTF's inverse square with its recommended window: att = clamp(1 - (d / range)^4, 0, 1)^2 / d^2
//   (KHR_lights_punctual; intensity in candela).
// A spot light is a point light times glTF's cone factor clamp(cos(angle) * scale + offset, 0, 1)^2,
// angle between its direction and P - Pl: 1 within the inner cone, 0 beyond the outer one, smooth
// between. A directional light gives c (glTF: lux) along its direction everywhere.
// Beyond a light's range it adds nothing: every technique applies this same cut-off, which is what
// lets the culled techniques reproduce the brute-force loop exactly. The surface's response
// (Lambert, Blinn-Phong, glTF PBR) is brdf.h's accumulateSurfaceResponse.
#ifndef UNILIGHT_POINT_LIGHT_H
#define UNILIGHT_POINT_LIGHT_H

#ifdef __cplusplus
#define UL_FN inline
#define UL_INOUT(T) T&
using ::unilight::gpu_shared::GpuPointLight;  // include shared_types.h first
#else
#define UL_FN
#define UL_INOUT(T) inout T
#endif

#include "brdf.h"

// What a light gives a surface point: the unit vector from the point towards the light, and the
// radiance arriving along it (zero beyond the range, outside a spot's cone, or at the light).
struct LightSample {
  vec3 toLight;
  vec3 radiance;
};

// The kinds of light the functions below can meet (UL_LIGHT_KINDS_* bits, a superset of the
// lights they are given): the internal shaders make it their UL_SPEC_LIGHT_KINDS constant
// (lighting.glsl), so a kind no light has compiles away; everyone else gets all kinds.
#ifndef UL_LIGHT_KINDS
#define UL_LIGHT_KINDS UL_LIGHT_KINDS_ALL
#endif
UL_FN bool mayBeSpot(uint kinds, GpuPointLight l) {
  return (kinds & UL_LIGHT_KINDS_SPOT) != 0u && l.kind.x == UL_LIGHT_SPOT;
}

// A light's own position and range (its positionRange is the culling sphere: for a spot, the
// bounding sphere of its cone, centred cone.w along its direction).
UL_FN vec3 lightPositionOfKinds(GpuPointLight l, uint kinds) {
  return mayBeSpot(kinds, l) ? vec3(l.positionRange) - vec3(l.direction) * l.cone.w : vec3(l.positionRange);
}
UL_FN float lightRangeOfKinds(GpuPointLight l, uint kinds) {
  return mayBeSpot(kinds, l) ? l.cone.z : l.positionRange.w;
}
UL_FN vec3 lightPosition(GpuPointLight l) { return lightPositionOfKinds(l, UL_LIGHT_KINDS); }
UL_FN float lightRange(GpuPointLight l) { return lightRangeOfKinds(l, UL_LIGHT_KINDS); }

// toP: P - lightPosition(l); axis: the light's direction; both in one orthonormal frame (world
// space, or tangent space for normalmap). Directional lights read only axis. kinds: what l may
// be (UL_LIGHT_KINDS_*); the branches of the others fold away.
UL_FN LightSample sampleLightOfKinds(GpuPointLight l, vec3 toP, vec3 axis, uint kinds) {
  LightSample s;
  s.toLight = vec3(0.0f);
  s.radiance = vec3(0.0f);
  if ((kinds & UL_LIGHT_KINDS_DIRECTIONAL) != 0u && l.kind.x == UL_LIGHT_DIRECTIONAL) {
    s.toLight = -axis;
    s.radiance = vec3(l.color);
    return s;
  }
  if ((kinds & (UL_LIGHT_KINDS_ATTENUATION | UL_LIGHT_KINDS_WINDOW)) == 0u) return s;  // directional only
  float d = length(toP);
  float range = lightRangeOfKinds(l, kinds);
  if (!(d < range) || d <= 0.0f) return s;
  s.toLight = -toP / d;
  float att;
  bool window = (kinds & UL_LIGHT_KINDS_WINDOW) != 0u &&
                ((kinds & UL_LIGHT_KINDS_ATTENUATION) == 0u || l.kind.y == UL_FALLOFF_WINDOW);
  if (window) {
    float x = d / range;
    float w = clamp(1.0f - x * x * x * x, 0.0f, 1.0f);
    att = w * w / (d * d);
  } else {
    att = 1.0f / (l.attenuation.x + l.attenuation.y * d + l.attenuation.z * d * d);
  }
  if (mayBeSpot(kinds, l)) {
    float cone = clamp(dot(axis, -s.toLight) * l.cone.x + l.cone.y, 0.0f, 1.0f);
    att *= cone * cone;
  }
  s.radiance = vec3(l.color) * att;
  return s;
}
UL_FN LightSample sampleLight(GpuPointLight l, vec3 toP, vec3 axis) {
  return sampleLightOfKinds(l, toP, axis, UL_LIGHT_KINDS);
}

// The surface's response to a light sample (brdf.h: Lambert, Blinn-Phong or glTF PBR).
UL_FN void accumulateLightSample(LightSample s, SurfaceBrdf surface, UL_INOUT(vec3) diffuse,
                                 UL_INOUT(vec3) specularSum) {
  accumulateSurfaceResponse(surface, s.toLight, s.radiance, diffuse, specularSum);
}

// A light's terms at a surface point, added to diffuse and specularSum (toP and axis as sampleLight's).
// A point beyond the range (or at the light) skips the whole evaluation, not only the radiance:
// most entries of a culled list lie beyond the range at a given pixel (about 70% at 1M courtyard
// lights), and with only sampleLight's zero sample the GPU compilers evaluated the surface
// response for each of them too. The sums are the same either way (adding a zero term).
UL_FN void accumulateLightOfKinds(GpuPointLight l, vec3 toP, vec3 axis, uint kinds, SurfaceBrdf surface,
                                  UL_INOUT(vec3) diffuse, UL_INOUT(vec3) specularSum) {
  bool directional = (kinds & UL_LIGHT_KINDS_DIRECTIONAL) != 0u && l.kind.x == UL_LIGHT_DIRECTIONAL;
  if (!directional) {
    float d = length(toP);
    if (!(d < lightRangeOfKinds(l, kinds)) || d <= 0.0f) return;
  }
  accumulateLightSample(sampleLightOfKinds(l, toP, axis, kinds), surface, diffuse, specularSum);
}
UL_FN void accumulateLight(GpuPointLight l, vec3 toP, vec3 axis, SurfaceBrdf surface, UL_INOUT(vec3) diffuse,
                           UL_INOUT(vec3) specularSum) {
  accumulateLightOfKinds(l, toP, axis, UL_LIGHT_KINDS, surface, diffuse, specularSum);
}

// The seed's point light with the article's attenuation and surface response (Lambert, with
// Blinn-Phong when `specular`), from its parts (toP = P - Pl): for callers that keep their own
// light arrays (unilight/glsl/lights.glsl's users, examples/).
UL_FN void accumulatePointLight(vec3 toP, vec3 N, vec3 V, vec3 lightColor, vec4 attenuation,
                                float range, bool specular, float shininess,
                                UL_INOUT(vec3) diffuse, UL_INOUT(vec3) specularSum) {
  GpuPointLight l;
  l.positionRange = vec4(0.0f, 0.0f, 0.0f, range);
  l.color = vec4(lightColor, 0.0f);
  l.attenuation = attenuation;
  l.direction = vec4(0.0f);
  l.cone = vec4(0.0f);
  l.kind = uvec4(UL_LIGHT_POINT, UL_FALLOFF_ATTENUATION, 0u, 0u);
  SurfaceBrdf surface = makeSurfaceBrdf(specular ? UL_SHADING_BLINN_PHONG : UL_SHADING_LAMBERT, N, V, vec3(1.0f),
                                        0.0f, 1.0f, shininess);
  accumulateLight(l, toP, vec3(0.0f), surface, diffuse, specularSum);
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
