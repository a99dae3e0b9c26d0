// Material sampling shared by the raster passes: base colour and the normal map taken to world space.
#ifndef UNILIGHT_MATERIAL_GLSL
#define UNILIGHT_MATERIAL_GLSL

layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_NORMAL) uniform sampler2D normalTexture;

vec4 sampleBaseColor(GpuMaterial m, vec2 uv) {
  return texture(baseColorTexture, uv) * m.baseColorFactor;
}

vec3 sampleTangentNormal(GpuMaterial m, vec2 uv) {
  return decodeNormalTexel(texture(normalTexture, uv).rgb, m.params.x);
}

#endif
