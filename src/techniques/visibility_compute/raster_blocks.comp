#version 460
// Compute raster: one workgroup per 16x16 block of a piece's box, one invocation per pixel.
// Coverage by exact integer edge functions at the pixel centre with the top-left rule; the
// nearest surface wins through a 64-bit atomicMax of (reverse-Z depth bits << 32 | triangle + 1)
// (depth is positive, so its bits order as the floats do). A texel that alphaMode MASK cuts out
// does not take part, as the raster passes' alpha test (alpha_test.glsl) drops its fragment.
#extension GL_EXT_shader_atomic_int64 : require
#include "lighting.glsl"
#include "raster_common.glsl"
#define UL_MATERIAL_TEXELS_ONLY  // the scene's textures are this pass's array, not a material set
#include "material.glsl"
#define UL_SCENE_TEXTURES_SET UL_SWR_SET
#define UL_SCENE_TEXTURES_BINDING UL_SWR_BINDING_TEXTURES
#include "../visibility/scene_textures.glsl"

layout(local_size_x = UL_SWR_BLOCK, local_size_y = UL_SWR_BLOCK) in;
layout(std430, set = UL_SWR_SET, binding = UL_SWR_BINDING_VISIBILITY) buffer VisibilityBlock { uint64_t visibility[]; };

vec2 vertexUv(uint v) { uint b = v * UL_VERTEX_FLOATS + 10u; return vec2(vertexFloats[b], vertexFloats[b + 1u]); }

// The world direction of the ray through a pixel position (culling.glsl's viewRayAt, in world space).
vec3 pixelRay(vec2 pixel) {
  vec2 ndc = pixel * frame.viewport.zw * 2.0 - 1.0;
  vec4 v = frame.viewFromClip * vec4(ndc, 0.5, 1.0);
  return mat3(frame.worldFromView) * (v.xyz / v.w);
}

// Whether alphaMode MASK cuts the triangle out at this pixel. The texture coordinate and its
// gradients come from the pixel rays as visibility's shading pass takes them (the centre, and the
// 2x2 quad's top-left pixel and its neighbours: a fragment shader's coarse derivatives), so the
// mip level is the one the raster passes' implicit-LOD alpha test samples.
// Called only for pieces that setup marked MASK (RasterTriangle.info.z), so the other pixels
// read no material.
bool maskedOutAt(uint triangle, uvec2 pixel) {
  GpuMaterial m = materials[triangleMaterials[triangle]];
  uint i0 = sceneIndices[triangle * 3u], i1 = sceneIndices[triangle * 3u + 1u], i2 = sceneIndices[triangle * 3u + 2u];
  vec3 p0 = vertexPosition(i0), e1 = vertexPosition(i1) - p0, e2 = vertexPosition(i2) - p0;
  vec2 uv0 = vertexUv(i0), du1 = vertexUv(i1) - uv0, du2 = vertexUv(i2) - uv0;
  vec2 b = barycentricsOfRay(pixelRay(vec2(pixel) + 0.5), p0, e1, e2);
  vec2 quad = vec2(pixel & ~1u) + 0.5;
  vec2 bq = barycentricsOfRay(pixelRay(quad), p0, e1, e2);
  vec2 bx = barycentricsOfRay(pixelRay(quad + vec2(1.0, 0.0)), p0, e1, e2) - bq;
  vec2 by = barycentricsOfRay(pixelRay(quad + vec2(0.0, 1.0)), p0, e1, e2) - bq;
  vec2 uv = uv0 + du1 * b.x + du2 * b.y;
  float alpha = sampleSceneTexture(m.textures.x, uv, du1 * bx.x + du2 * bx.y, du1 * by.x + du2 * by.y).a *
                m.baseColorFactor.a;
  return maskedOut(m, alpha);
}

void main() {
  uint item = gl_WorkGroupID.y * uint(UL_SWR_DISPATCH_WIDTH) + gl_WorkGroupID.x;
  if (item >= min(rasterState.blocks, rasterState.blockCapacity)) return;
  uvec2 work = rasterBlocks[item];
  RasterTriangle t = pieces[work.x];
  ivec2 p0 = ivec2(t.xy2.z & 0xFFFF, t.xy2.z >> 16), p1 = ivec2(t.xy2.w & 0xFFFF, t.xy2.w >> 16);
  uint blocksX = t.info.y;
  ivec2 block = ivec2(work.y % blocksX, work.y / blocksX);
  ivec2 pixel = p0 + block * UL_SWR_BLOCK + ivec2(gl_LocalInvocationID.xy);
  if (any(greaterThan(pixel, p1))) return;
  const int one = 1 << UL_SWR_SUBPIXEL_BITS;
  ivec2 centre = pixel * one + one / 2;
  ivec2 a = t.xy01.xy, b = t.xy01.zw, c = t.xy2.xy;
  int64_t w0 = edgeFunction(b, c, centre), w1 = edgeFunction(c, a, centre), w2 = edgeFunction(a, b, centre);
  bool covered = (w0 > 0 || (w0 == 0 && isTopLeft(b, c))) && (w1 > 0 || (w1 == 0 && isTopLeft(c, a))) &&
                 (w2 > 0 || (w2 == 0 && isTopLeft(a, b)));
  if (!covered) return;
  float depth = (float(w0) * t.depth.x + float(w1) * t.depth.y + float(w2) * t.depth.z) * t.depth.w;
  depth = min(depth, 1.0);          // the near plane, up to rounding of the clipped vertices
  if (!(depth > 0.0)) return;       // at or beyond the far plane (0 is the clear value), or NaN
  if (kAlphaMask != 0u && t.info.z != 0u && maskedOutAt(t.info.x - 1u, uvec2(pixel))) return;
  uint64_t value = (uint64_t(floatBitsToUint(depth)) << 32) | uint64_t(t.info.x);
  atomicMax(visibility[uint(pixel.y) * uint(frame.viewport.x) + uint(pixel.x)], value);
}
