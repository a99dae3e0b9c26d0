// What every forward per-pixel fragment shader starts with: the material, the normal map's
// normal taken to world space through the interpolated tangent frame (flipped on the back face of
// a double-sided material), the view vector, and the surface response's inputs (brdf.h).
// A fragment that alphaMode MASK cuts out is discarded here; coverage is the alpha it is blended
// with (alphaMode BLEND's base-colour alpha, else 1: coverageOf).
#ifndef UNILIGHT_SURFACE_FRAGMENT_GLSL
#define UNILIGHT_SURFACE_FRAGMENT_GLSL
#include "material.glsl"
#include "surface_point.glsl"

// The draw's material, the camera and the ambient term, as a fragment reads them: from the push
// constants and the frame's uniforms, unless the shader brings them another way (unified's flat
// varyings on CPU devices, src/techniques/unified/first_lights.glsl).
#ifndef UL_FRAGMENT_MATERIAL
#define UL_FRAGMENT_MATERIAL draw.material
#define UL_FRAGMENT_CAMERA frame.cameraPosition.xyz
#define UL_FRAGMENT_AMBIENT frame.shading.x
#endif

// A fragment shader that may discard keeps its depth test late (after the shader ran), so the
// cut-out is compiled in only for a scene with an alphaMode MASK material (kAlphaMask,
// material.glsl): in any other scene an occluded fragment is rejected before shading.
SurfacePoint surfacePoint(out float coverage) {
  GpuMaterial m = UL_FRAGMENT_MATERIAL;
  SurfacePoint s;
  vec4 base = sampleBaseColor(m, vUv);
  if (kAlphaMask != 0u && maskedOut(m, base.a)) discard;
  coverage = coverageOf(m, base.a);
  s.P = vWorldPosition;
  vec3 N = normalize(vNormal);
  vec4 T = vec4(normalize(vTangent.xyz), vTangent.w < 0.0 ? -1.0 : 1.0);
  s.N = tangentToWorld(sampleTangentNormal(m, vUv), N, T);
  // glTF doubleSided: a back face is lit with the (normal-mapped) normal reversed.
  if (!gl_FrontFacing && m.modes.y != 0u) s.N = -s.N;
  s.V = normalize(UL_FRAGMENT_CAMERA - s.P);
  s.albedo = base.rgb;
  vec2 mr = sampleMetallicRoughness(m, vUv);
  s.metallic = mr.x;
  s.roughness = mr.y;
  s.occlusion = sampleOcclusion(m, vUv);
  s.emissive = sampleEmissive(m, vUv);
  s.shininess = m.params.y;
  s.specularStrength = m.params.z;
  return s;
}

SurfacePoint surfacePoint() {
  float coverage;
  return surfacePoint(coverage);
}

// A forward fragment's lighting: its surface point, its surface response's inputs, its coverage,
// and the light sums its loop adds to (beginFragmentLighting); litColor is its output.
struct FragmentLighting {
  SurfacePoint s;
  SurfaceBrdf brdf;
  float coverage;
  vec3 diffuse;
  vec3 specularSum;
};

FragmentLighting beginFragmentLighting() {
  FragmentLighting f;
  f.s = surfacePoint(f.coverage);
  f.brdf = surfaceBrdf(f.s);
  f.diffuse = vec3(0.0);
  f.specularSum = vec3(0.0);
  return f;
}

vec4 litColor(FragmentLighting f) {
  return vec4(shadeSurface(f.s, UL_FRAGMENT_AMBIENT, f.diffuse, f.specularSum), f.coverage);
}

#endif
