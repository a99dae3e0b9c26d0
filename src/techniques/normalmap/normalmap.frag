#version 460
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "material.glsl"

layout(constant_id = UL_SPEC_LIGHTS_PER_PASS) const uint K = UL_DEFAULT_LIGHTS_PER_PASS;

layout(location = 0) in vec2 vUv;
layout(location = 1) in vec3 vViewTangent;
layout(location = 2) in vec3 vToPTangent[UL_MAX_LIGHTS_PER_PASS];
layout(location = 2 + UL_MAX_LIGHTS_PER_PASS) in vec3 vTangentFrame[3];
layout(location = 0) out vec4 outColor;

void main() {
  GpuMaterial m = draw.material;
  vec4 base = sampleBaseColor(m, vUv);
  if (maskedOut(m, base.a)) discard;
  vec3 n = sampleTangentNormal(m, vUv);   // stays in tangent space: the lights came to it
  if (!gl_FrontFacing && m.modes.y != 0u) n = -n;  // glTF doubleSided: the back face's normal
  vec3 V = normalize(vViewTangent);
  vec2 mr = sampleMetallicRoughness(m, vUv);
  SurfaceBrdf brdf = makeSurfaceBrdf(shadingModel(), n, V, base.rgb, mr.x, mr.y, m.params.y);
  vec3 diffuse = vec3(0.0), specularSum = vec3(0.0);
  for (uint k = 0u; k < K; ++k) {
    if (k >= draw.lightCount) break;
    GpuPointLight l = loadLight(draw.firstLight + k);
    // The light's direction in this fragment's tangent frame (spot and directional lights only:
    // this pass runs once per K lights over the whole scene, so point lights skip the work).
    vec3 axis = vec3(0.0);
    if (l.kind.x != UL_LIGHT_POINT)
      axis = normalize(vec3(dot(vTangentFrame[0], l.direction.xyz), dot(vTangentFrame[1], l.direction.xyz),
                            dot(vTangentFrame[2], l.direction.xyz)));
    accumulateLight(l, vToPTangent[k], axis, brdf, diffuse, specularSum);
  }
  // The first pass also carries the ambient and emissive terms; later passes add only their lights.
  bool first = (draw.drawFlags & 1u) != 0u;
  float ambient = first ? frame.shading.x : 0.0;
  vec3 emissive = first ? sampleEmissive(m, vUv) : vec3(0.0);
  outColor = vec4(composeShaded(shadingModel(), base.rgb, mr.x, sampleOcclusion(m, vUv), emissive, ambient, diffuse,
                                specularSum, m.params.z), coverageOf(m, base.a));
}
