// What every forward per-pixel fragment shader starts with: the material, the normal map's
// normal taken to world space through the interpolated tangent frame, and the view vector.
#ifndef UNILIGHT_SURFACE_FRAGMENT_GLSL
#define UNILIGHT_SURFACE_FRAGMENT_GLSL
#include "material.glsl"

struct SurfacePoint {
  vec3 P;
  vec3 N;
  vec3 V;
  vec3 albedo;
  float shininess;
  float specularStrength;
};

SurfacePoint surfacePoint() {
  GpuMaterial m = materials[draw.materialIndex];
  SurfacePoint s;
  s.P = vWorldPosition;
  vec3 N = normalize(vNormal);
  vec4 T = vec4(normalize(vTangent.xyz), vTangent.w < 0.0 ? -1.0 : 1.0);
  s.N = tangentToWorld(sampleTangentNormal(m, vUv), N, T);
  s.V = normalize(frame.cameraPosition.xyz - s.P);
  s.albedo = sampleBaseColor(m, vUv).rgb;
  s.shininess = m.params.y;
  s.specularStrength = m.params.z;
  return s;
}
#endif
