#version 460
// Compute raster: one workgroup per 16x16 block of a piece's box, one invocation per pixel.
// Coverage by exact integer edge functions at the pixel centre with the top-left rule; the
// nearest surface wins through a 64-bit atomicMax of (reverse-Z depth bits << 32 | triangle + 1)
// (depth is positive, so its bits order as the floats do).
#extension GL_EXT_shader_atomic_int64 : require
#include "lighting.glsl"
#include "raster_common.glsl"

layout(local_size_x = UL_SWR_BLOCK, local_size_y = UL_SWR_BLOCK) in;
layout(std430, set = UL_SWR_SET, binding = UL_SWR_BINDING_VISIBILITY) buffer VisibilityBlock { uint64_t visibility[]; };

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
  uint64_t value = (uint64_t(floatBitsToUint(depth)) << 32) | uint64_t(t.info.x);
  atomicMax(visibility[uint(pixel.y) * uint(frame.viewport.x) + uint(pixel.x)], value);
}
