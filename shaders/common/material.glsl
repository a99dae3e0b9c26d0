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
// 0 where the scene has no alphaMode MASK material (UL_SPEC_ALPHA_MASK, set by scene_pass.cpp's
// makeScenePipeline and the compute raster): the passes then compile their cut-out test away.
layout(constant_id = UL_SPEC_ALPHA_MASK) const uint kAlphaMask = 1u;
// The alpha a forward pass writes: alphaMode BLEND's base-colour alpha, which its blended pipeline
// uses as coverage (scene_pass.h); 1 for OPAQUE and MASK (glTF: their alpha is ignored).
float coverageOf(GpuMaterial m, float alpha) { return m.modes.x == UL_ALPHA_BLEND ? alpha : 1.0; }

// The slots some material of the scene fills with a texture of its own (UL_SPEC_MATERIAL_TEXTURES,
// set by scene_pass.cpp's makeScenePipeline and for visibility's shading pass). Where every material leaves a slot at its 1x1
// default (scene.h: white; the normal map's (128, 128, 255)), that texel is read as a constant (binding: UL_MATERIAL_BINDING_*, the slot):
// llvmpipe spent about 2 ms a sample at 1280x720 on those 1x1 textures.
layout(constant_id = UL_SPEC_MATERIAL_TEXTURES) const uint kMaterialTextures = UL_MATERIAL_TEXTURES_ALL;
bool materialSlotSampled(uint binding) { return (kMaterialTextures & (1u << binding)) != 0u; }
const vec4 kDefaultTexel = vec4(1.0);
const vec3 kDefaultNormalTexel = vec3(128.0 / 255.0, 128.0 / 255.0, 1.0);

#ifndef UL_MATERIAL_TEXELS_ONLY
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_BASE_COLOR) uniform sampler2D baseColorTexture;
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_NORMAL) uniform sampler2D normalTexture;
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_METALLIC_ROUGHNESS) uniform sampler2D metallicRoughnessTexture;
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_OCCLUSION) uniform sampler2D occlusionTexture;
layout(set = UL_MATERIAL_SET, binding = UL_MATERIAL_BINDING_EMISSIVE) uniform sampler2D emissiveTexture;

vec4 sampleBaseColor(GpuMaterial m, vec2 uv) {
  vec4 texel = materialSlotSampled(UL_MATERIAL_BINDING_BASE_COLOR) ? texture(baseColorTexture, uv) : kDefaultTexel;
  return texel * m.baseColorFactor;
}

vec3 sampleTangentNormal(GpuMaterial m, vec2 uv) {
  vec3 texel = materialSlotSampled(UL_MATERIAL_BINDING_NORMAL) ? texture(normalTexture, uv).rgb : kDefaultNormalTexel;
  return decodeNormalTexel(texel, m.params.x);
}

vec2 sampleMetallicRoughness(GpuMaterial m, vec2 uv) {
  bool sampled = materialSlotSampled(UL_MATERIAL_BINDING_METALLIC_ROUGHNESS);
  return metallicRoughnessOf(m, sampled ? texture(metallicRoughnessTexture, uv) : kDefaultTexel);
}
float sampleOcclusion(GpuMaterial m, vec2 uv) {
  return occlusionOf(m, materialSlotSampled(UL_MATERIAL_BINDING_OCCLUSION) ? texture(occlusionTexture, uv) : kDefaultTexel);
}
vec3 sampleEmissive(GpuMaterial m, vec2 uv) {
  return emissiveOf(m, materialSlotSampled(UL_MATERIAL_BINDING_EMISSIVE) ? texture(emissiveTexture, uv) : kDefaultTexel);
}
#endif

#endif
