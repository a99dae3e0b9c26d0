#version 460
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "material.glsl"

layout(location = 0) in vec3 vDiffuse;
layout(location = 1) in vec3 vSpecular;
layout(location = 2) in vec2 vUv;
layout(location = 0) out vec4 outColor;

void main() {
  GpuMaterial m = draw.material;
  vec4 base = sampleBaseColor(m, vUv);
  if (maskedOut(m, base.a)) discard;
  float metallic = sampleMetallicRoughness(m, vUv).x;
  outColor = vec4(composeShaded(shadingModel(), base.rgb, metallic, sampleOcclusion(m, vUv), sampleEmissive(m, vUv),
                                frame.shading.x, vDiffuse, vSpecular, 1.0), coverageOf(m, base.a));
}
