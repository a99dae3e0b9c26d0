// The scene's textures as one array, and the pixel-ray barycentrics of a triangle: what the passes
// that rebuild a surface from a triangle id need without a material set (visibility's shading
// pass; visibility-compute's raster, for alphaMode MASK's alpha test). Define UL_SCENE_TEXTURES_SET
// and UL_SCENE_TEXTURES_BINDING, where the includer binds the array, first.
#ifndef UNILIGHT_SCENE_TEXTURES_GLSL
#define UNILIGHT_SCENE_TEXTURES_GLSL

layout(set = UL_SCENE_TEXTURES_SET, binding = UL_SCENE_TEXTURES_BINDING) uniform sampler2D sceneTextures[UL_VIS_MAX_TEXTURES];

// Texture i of the scene. A switch over constant indices rather than sceneTextures[i]: Mesa
// 22.3's lavapipe fails to compile a variable index into a sampler array (LLVM 'Cannot emit
// physreg copy'), with or without nonuniformEXT; i is uniform across the workgroup, so on GPUs the
// switch is one branch. llvmpipe runs every case of it for every pixel (its branches are masks),
// so the cases past the scene's own textures (kSceneTextures, set by the pipeline's creator)
// compile away: the floor-four-boxes scene (2 textures) shaded 2.7 s a frame at 1280x720 with all
// 24 cases, five samples a pixel each, 0.37 s without. The H100 gained too (visibility-compute's
// lighting 0.519 -> 0.439 ms at 100k courtyard lights; docs/benchmarks.md, 2026-12-15).
layout(constant_id = UL_SPEC_SCENE_TEXTURES) const uint kSceneTextures = UL_VIS_MAX_TEXTURES;
#if UL_VIS_MAX_TEXTURES != 24
#error "sampleSceneTexture has one case per texture slot: update it with UL_VIS_MAX_TEXTURES"
#endif
vec4 sampleSceneTexture(uint i, vec2 uv, vec2 dx, vec2 dy) {
  switch (i) {
    case 0u: if (0u < kSceneTextures) return textureGrad(sceneTextures[0], uv, dx, dy); break;
    case 1u: if (1u < kSceneTextures) return textureGrad(sceneTextures[1], uv, dx, dy); break;
    case 2u: if (2u < kSceneTextures) return textureGrad(sceneTextures[2], uv, dx, dy); break;
    case 3u: if (3u < kSceneTextures) return textureGrad(sceneTextures[3], uv, dx, dy); break;
    case 4u: if (4u < kSceneTextures) return textureGrad(sceneTextures[4], uv, dx, dy); break;
    case 5u: if (5u < kSceneTextures) return textureGrad(sceneTextures[5], uv, dx, dy); break;
    case 6u: if (6u < kSceneTextures) return textureGrad(sceneTextures[6], uv, dx, dy); break;
    case 7u: if (7u < kSceneTextures) return textureGrad(sceneTextures[7], uv, dx, dy); break;
    case 8u: if (8u < kSceneTextures) return textureGrad(sceneTextures[8], uv, dx, dy); break;
    case 9u: if (9u < kSceneTextures) return textureGrad(sceneTextures[9], uv, dx, dy); break;
    case 10u: if (10u < kSceneTextures) return textureGrad(sceneTextures[10], uv, dx, dy); break;
    case 11u: if (11u < kSceneTextures) return textureGrad(sceneTextures[11], uv, dx, dy); break;
    case 12u: if (12u < kSceneTextures) return textureGrad(sceneTextures[12], uv, dx, dy); break;
    case 13u: if (13u < kSceneTextures) return textureGrad(sceneTextures[13], uv, dx, dy); break;
    case 14u: if (14u < kSceneTextures) return textureGrad(sceneTextures[14], uv, dx, dy); break;
    case 15u: if (15u < kSceneTextures) return textureGrad(sceneTextures[15], uv, dx, dy); break;
    case 16u: if (16u < kSceneTextures) return textureGrad(sceneTextures[16], uv, dx, dy); break;
    case 17u: if (17u < kSceneTextures) return textureGrad(sceneTextures[17], uv, dx, dy); break;
    case 18u: if (18u < kSceneTextures) return textureGrad(sceneTextures[18], uv, dx, dy); break;
    case 19u: if (19u < kSceneTextures) return textureGrad(sceneTextures[19], uv, dx, dy); break;
    case 20u: if (20u < kSceneTextures) return textureGrad(sceneTextures[20], uv, dx, dy); break;
    case 21u: if (21u < kSceneTextures) return textureGrad(sceneTextures[21], uv, dx, dy); break;
    case 22u: if (22u < kSceneTextures) return textureGrad(sceneTextures[22], uv, dx, dy); break;
    case 23u: if (23u < kSceneTextures) return textureGrad(sceneTextures[23], uv, dx, dy); break;
    default: break;
  }
  return vec4(1.0);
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
