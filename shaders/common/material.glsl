// Material sampling shared by the raster passes: base colour and the normal map taken to world space.
#ifndef UNILIGHT_MATERIAL_GLSL
#define UNILIGHT_MATERIAL_GLSL

layout(set = 0, binding = UL_BINDING_TEXTURES) uniform sampler2D materialTextures[UL_MAX_TEXTURES];

vec4 sampleBaseColor(GpuMaterial m, vec2 uv) {
  return texture(materialTextures[m.textures.x], uv) * m.baseColorFactor;
}

vec3 sampleTangentNormal(GpuMaterial m, vec2 uv) {
  return decodeNormalTexel(texture(materialTextures[m.textures.y], uv).rgb, m.params.x);
}

#endif
