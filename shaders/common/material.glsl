// Material sampling shared by the shading passes: a GpuMaterial's textures and factors to the
// surface's terms, with glTF 2.0's meaning of each. The raster passes sample their material's
// set; the visibility pass samples the scene's texture array (define UL_MATERIAL_TEXELS_ONLY
// there) and hands the texels to the same functions.
#ifndef UNILIGHT_MATERIAL_GLSL
#define UNILIGHT_MATERIAL_GLSL

// glTF metallicRoughnessTexture: roughness in g, metallic in b, each times its factor.
vec2 metallicRoughnessOf(GpuMaterial m, vec4 texel) { return vec2(texel.b * m.pbr.x, texel.g * m.pbr.y); }
// glTF occlusionTexture: 1 + strength (r - 1).
float occlusionOf(GpuMaterial m, vec4 texel) { return 1.0 + m.pbr.z * (texel.r - 1.0); }
vec3 emissiveOf(GpuMaterial m, vec4 texel) { return texel.rgb * m.emissive.rgb; }
// alphaMode MASK: the fragment is cut out below alphaCutoff.
bool maskedOut(GpuMaterial m, float alpha) { return m.modes.x == UL_ALPHA_MASK && alpha < m.params.w; }
// The alpha a forward pass writes: alphaMode BLEND's base-colour alpha, which its blended pipeline
// uses as coverage (scene_pass.h); 1 for OPAQUE and MASK (glTF: their alpha is ignored).
float coverageOf(GpuMaterial m, float alpha) { return m.modes.x == UL_ALPHA_BLEND ? alpha : 1.0; }

#ifndef UL_MATERIAL_TEXELS_ONLY
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_NORMAL) uniform sampler2D normalTexture;
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_METALLIC_ROUGHNESS) uniform sampler2D metallicRoughnessTexture;
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_OCCLUSION) uniform sampler2D occlusionTexture;
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_EMISSIVE) uniform sampler2D emissiveTexture;

vec4 sampleBaseColor(GpuMaterial m, vec2 uv) {
  return texture(baseColorTexture, uv) * m.baseColorFactor;
}

vec3 sampleTangentNormal(GpuMaterial m, vec2 uv) {
  return decodeNormalTexel(texture(normalTexture, uv).rgb, m.params.x);
}

vec2 sampleMetallicRoughness(GpuMaterial m, vec2 uv) { return metallicRoughnessOf(m, texture(metallicRoughnessTexture, uv)); }
float sampleOcclusion(GpuMaterial m, vec2 uv) { return occlusionOf(m, texture(occlusionTexture, uv)); }
vec3 sampleEmissive(GpuMaterial m, vec2 uv) { return emissiveOf(m, texture(emissiveTexture, uv)); }
#endif

#endif
