// The surface response of unilight: how a surface point answers one light that arrives from
// direction L (unit, towards the light) with incident radiance E (before the cosine). Shared word
// for word by every shader (through point_light.h) and by the C++ reference (lighting_reference.h).
// The light half (where L and E come from: point, spot, directional) is point_light.h's; the two
// meet at one call, accumulateSurfaceResponse.
//
// Three models (FrameUniforms.flags.y):
//   lambert      the seed's model: diffuse sum of E max(N.L, 0); colour = albedo (ambient + diffuse)
//   blinn-phong  the seed's optional specular: adds E (N.H)^shininess where N.L > 0, x strength
//   pbr          glTF 2.0 metallic-roughness (specification, Appendix B): Lambert diffuse
//                (1 - F) c_diff / pi plus the specular lobe F D Vis, with Schlick's Fresnel F,
//                the GGX (Trowbridge-Reitz) distribution D and the height-correlated Smith
//                visibility Vis (Heitz 2014, as the Khronos glTF Sample Viewer's V_GGX),
//                c_diff = base (1 - metallic), f0 = mix(0.04, base, metallic), alpha = roughness^2.
// The sums keep the split of the seed: 'diffuse' gathers what the diffuse colour multiplies later
// (E N.L, and for pbr also x (1 - F)), 'specularSum' what is added as is, so the per-vertex
// technique can interpolate the sums and apply the textured colour per pixel.
#ifndef UNILIGHT_BRDF_H
#define UNILIGHT_BRDF_H

#ifdef __cplusplus
#ifndef UL_FN
#define UL_FN inline
#define UL_INOUT(T) T&
#endif
#else
#ifndef UL_FN
#define UL_FN
#define UL_INOUT(T) inout T
#endif
#endif

#ifndef UL_SHADING_PBR
#error "include shared_types.h (the UL_SHADING_* model numbers) before brdf.h"
#endif

#define UL_PI 3.14159265358979f
// The least perceptual roughness shaded: at 0 the GGX lobe is a Dirac (D = 0/0 at N = H). The
// value is Filament's desktop MIN_PERCEPTUAL_ROUGHNESS, which also keeps alpha^2 inside fp16.
#define UL_MIN_ROUGHNESS 0.045f
#define UL_DIELECTRIC_F0 0.04f

// What the surface response needs of a point, in any orthonormal frame that also holds L.
struct SurfaceBrdf {
  vec3 N;           // unit shading normal (flipped towards the eye on a double-sided back face)
  vec3 V;           // unit vector to the eye
  vec3 f0;          // pbr: reflectance at normal incidence
  float alpha;      // pbr: GGX alpha, roughness^2
  float shininess;  // blinn-phong: the exponent
  uint model;       // UL_SHADING_*
};

UL_FN SurfaceBrdf makeSurfaceBrdf(uint model, vec3 N, vec3 V, vec3 baseColor, float metallic, float roughness,
                                  float shininess) {
  SurfaceBrdf s;
  s.N = N;
  s.V = V;
  s.f0 = mix(vec3(UL_DIELECTRIC_F0), baseColor, metallic);
  float r = clamp(roughness, UL_MIN_ROUGHNESS, 1.0f);
  s.alpha = r * r;
  s.shininess = shininess;
  s.model = model;
  return s;
}

// Schlick's Fresnel at the half vector.
UL_FN vec3 fresnelSchlick(vec3 f0, float vDotH) {
  float m = clamp(1.0f - vDotH, 0.0f, 1.0f);
  float m2 = m * m;
  return f0 + (vec3(1.0f) - f0) * (m2 * m2 * m);
}

// GGX / Trowbridge-Reitz normal distribution.
UL_FN float distributionGgx(float nDotH, float alpha) {
  float a2 = alpha * alpha;
  float f = nDotH * nDotH * (a2 - 1.0f) + 1.0f;
  return a2 / (UL_PI * f * f);
}

// Height-correlated Smith visibility, G / (4 N.L N.V).
UL_FN float visibilitySmithGgxCorrelated(float nDotL, float nDotV, float alpha) {
  float a2 = alpha * alpha;
  float ggxV = nDotL * sqrt(nDotV * nDotV * (1.0f - a2) + a2);
  float ggxL = nDotV * sqrt(nDotL * nDotL * (1.0f - a2) + a2);
  float ggx = ggxV + ggxL;
  return ggx > 0.0f ? 0.5f / ggx : 0.0f;
}

// Adds one light's contribution: L unit towards the light, E its incident radiance.
UL_FN void accumulateSurfaceResponse(SurfaceBrdf s, vec3 L, vec3 E, UL_INOUT(vec3) diffuse,
                                     UL_INOUT(vec3) specularSum) {
  float nDotL = max(dot(s.N, L), 0.0f);
  if (s.model != UL_SHADING_PBR) {
    diffuse += E * nDotL;
    if (s.model == UL_SHADING_BLINN_PHONG && nDotL > 0.0f) {
      vec3 H = normalize(s.V + L);
      specularSum += E * pow(max(dot(s.N, H), 0.0f), s.shininess);
    }
    return;
  }
  if (!(nDotL > 0.0f)) return;
  vec3 H = normalize(s.V + L);
  float nDotV = max(dot(s.N, s.V), 0.0f);
  float nDotH = max(dot(s.N, H), 0.0f);
  float vDotH = max(dot(s.V, H), 0.0f);
  vec3 F = fresnelSchlick(s.f0, vDotH);
  vec3 En = E * nDotL;
  diffuse += En * (vec3(1.0f) - F);
  specularSum += En * F * (distributionGgx(nDotH, s.alpha) * visibilitySmithGgxCorrelated(nDotL, nDotV, s.alpha));
}

// The seed's composition: albedo x (ambient + diffuse) + specular strength x specular.
UL_FN vec3 composeSurface(vec3 albedo, float ambient, vec3 diffuse, vec3 specularSum,
                          float specularStrength) {
  return albedo * (vec3(ambient) + diffuse) + specularSum * specularStrength;
}

// Final linear colour of a lit point. lambert / blinn-phong: composeSurface (the seed) + emissive.
// pbr: c_diff / pi x diffuse + specular + ambient x base colour x occlusion + emissive; the ambient
// term is a uniform environment's diffuse share only (no image-based lighting).
UL_FN vec3 composeShaded(uint model, vec3 baseColor, float metallic, float occlusion, vec3 emissive,
                         float ambient, vec3 diffuse, vec3 specularSum, float specularStrength) {
  if (model != UL_SHADING_PBR) return composeSurface(baseColor, ambient, diffuse, specularSum, specularStrength) + emissive;
  vec3 cDiff = baseColor * (1.0f - metallic);
  return cDiff * (1.0f / UL_PI) * diffuse + specularSum + baseColor * (ambient * occlusion) + emissive;
}

#endif
