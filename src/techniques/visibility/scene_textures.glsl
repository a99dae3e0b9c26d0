// The scene's textures as one array, and the pixel-ray barycentrics of a triangle: what the passes
// that rebuild a surface from a triangle id need without a material set (visibility's shading
// pass; visibility-compute's raster, for alphaMode MASK's alpha test). Define UL_SCENE_TEXTURES_SET
// and UL_SCENE_TEXTURES_BINDING, where the includer binds the array, first.
#ifndef UNILIGHT_SCENE_TEXTURES_GLSL
#define UNILIGHT_SCENE_TEXTURES_GLSL

layout(set = UL_SCENE_TEXTURES_SET, binding = UL_SCENE_TEXTURES_BINDING) uniform sampler2D sceneTextures[UL_VIS_MAX_TEXTURES];

// Texture i of the scene. A switch over constant indices rather than sceneTextures[i]: Mesa
// 22.3's lavapipe fails to compile a variable index into a sampler array (LLVM 'Cannot emit
// physreg copy'); i is uniform across the workgroup, so the switch costs one branch.
#if UL_VIS_MAX_TEXTURES != 24
#error "sampleSceneTexture has one case per texture slot: update it with UL_VIS_MAX_TEXTURES"
#endif
vec4 sampleSceneTexture(uint i, vec2 uv, vec2 dx, vec2 dy) {
  switch (i) {
    case 0u: return textureGrad(sceneTextures[0], uv, dx, dy);
    case 1u: return textureGrad(sceneTextures[1], uv, dx, dy);
    case 2u: return textureGrad(sceneTextures[2], uv, dx, dy);
    case 3u: return textureGrad(sceneTextures[3], uv, dx, dy);
    case 4u: return textureGrad(sceneTextures[4], uv, dx, dy);
    case 5u: return textureGrad(sceneTextures[5], uv, dx, dy);
    case 6u: return textureGrad(sceneTextures[6], uv, dx, dy);
    case 7u: return textureGrad(sceneTextures[7], uv, dx, dy);
    case 8u: return textureGrad(sceneTextures[8], uv, dx, dy);
    case 9u: return textureGrad(sceneTextures[9], uv, dx, dy);
    case 10u: return textureGrad(sceneTextures[10], uv, dx, dy);
    case 11u: return textureGrad(sceneTextures[11], uv, dx, dy);
    case 12u: return textureGrad(sceneTextures[12], uv, dx, dy);
    case 13u: return textureGrad(sceneTextures[13], uv, dx, dy);
    case 14u: return textureGrad(sceneTextures[14], uv, dx, dy);
    case 15u: return textureGrad(sceneTextures[15], uv, dx, dy);
    case 16u: return textureGrad(sceneTextures[16], uv, dx, dy);
    case 17u: return textureGrad(sceneTextures[17], uv, dx, dy);
    case 18u: return textureGrad(sceneTextures[18], uv, dx, dy);
    case 19u: return textureGrad(sceneTextures[19], uv, dx, dy);
    case 20u: return textureGrad(sceneTextures[20], uv, dx, dy);
    case 21u: return textureGrad(sceneTextures[21], uv, dx, dy);
    case 22u: return textureGrad(sceneTextures[22], uv, dx, dy);
    case 23u: return textureGrad(sceneTextures[23], uv, dx, dy);
    default: return vec4(1.0);
  }
}

// Barycentrics (b1, b2) where the ray from the eye along world direction dir meets the plane of the
// triangle p0, p0 + e1, p0 + e2 (Moller-Trumbore without the range tests).
vec2 barycentricsOfRay(vec3 dir, vec3 p0, vec3 e1, vec3 e2) {
  vec3 origin = frame.cameraPosition.xyz;
  vec3 pv = cross(dir, e2);
  float invDet = 1.0 / dot(e1, pv);
  vec3 tv = origin - p0;
  vec3 qv = cross(tv, e1);
  return vec2(dot(tv, pv), dot(dir, qv)) * invDet;
}

#endif
