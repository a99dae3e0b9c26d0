#version 460
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "material.glsl"

layout(location = 0) in vec3 vDiffuse;
layout(location = 1) in vec3 vSpecular;
layout(location = 2) in vec2 vUv;
layout(location = 0) out vec4 outColor;

void main() {
  vec3 albedo = sampleBaseColor(materials[draw.materialIndex], vUv).rgb;
  outColor = vec4(composeSurface(albedo, frame.shading.x, vDiffuse, vSpecular, 1.0), 1.0);
}
