#version 460
// Compute raster, setup: one invocation per scene triangle. Clip space as every raster pass
// computes it (clipPosition), clipped against the near plane and a guard band when it crosses
// them, projected to window coordinates and snapped to the subpixel grid; each piece with
// pixels is appended with its depth plane and its 16x16 blocks.
#include "lighting.glsl"
#include "clip_position.glsl"
#include "raster_common.glsl"

layout(local_size_x = UL_SWR_SETUP_WORKGROUP) in;
layout(push_constant) uniform SetupConstants { uint triangleCount; } pc;

// A piece's block entries are written by its own invocation when there are few; a larger piece's
// are queued here and written by the whole workgroup after the barrier, so that one big triangle
// (a floor: thousands of blocks) does not hold its workgroup, and the pass, for as many serial
// stores. A triangle makes at most 6 pieces.
const uint kSerialBlocks = 8u;
shared uvec3 sharedBigPieces[UL_SWR_SETUP_WORKGROUP * 6];  // (piece, first block entry, block count)
shared uint sharedBigPieceCount;

// Clip planes as dot(plane, clip) >= 0: near (reverse-Z: z <= w), then the guard band in x, y.
vec4 clipPlane(int i, vec2 guard) {
  if (i == 0) return vec4(0.0, 0.0, -1.0, 1.0);
  if (i == 1) return vec4(1.0, 0.0, 0.0, guard.x);
  if (i == 2) return vec4(-1.0, 0.0, 0.0, guard.x);
  if (i == 3) return vec4(0.0, 1.0, 0.0, guard.y);
  return vec4(0.0, -1.0, 0.0, guard.y);
}

// masked: the triangle's material is alphaMode MASK (the raster tests its alpha per pixel).
void emitPiece(vec4 c0, vec4 c1, vec4 c2, uint triangle, bool masked) {
  const float scale = float(1 << UL_SWR_SUBPIXEL_BITS);
  vec2 size = frame.viewport.xy;
  vec3 w = vec3(c0.w, c1.w, c2.w);
  vec3 x = vec3(c0.x, c1.x, c2.x) / w, y = vec3(c0.y, c1.y, c2.y) / w, z = vec3(c0.z, c1.z, c2.z) / w;
  // Viewport transform as the fixed-function stage writes it (x * w/2 + w/2), then round to the
  // subpixel grid.
  vec2 halfSize = size * 0.5;
  ivec3 fx = ivec3(roundEven((x * halfSize.x + halfSize.x) * scale));  // ties as the hardware: to even
  ivec3 fy = ivec3(roundEven((y * halfSize.y + halfSize.y) * scale));
  ivec2 a = ivec2(fx.x, fy.x), b = ivec2(fx.y, fy.y), c = ivec2(fx.z, fy.z);
  int64_t area = edgeFunction(a, b, c);
  if (area == 0) return;
  // Vulkan's front face here is counter-clockwise in framebuffer coordinates (y down), which is a
  // negative edge function: a positive one is a back face, not drawn for a single-sided material
  // (the raster passes' VK_CULL_MODE_BACK_BIT). Clipping keeps the winding of its triangle.
  if (area > 0 && ((backFaceCull[triangle >> 5u] >> (triangle & 31u)) & 1u) != 0u) return;
  if (area < 0) {  // give every piece the winding whose edge functions are positive inside
    area = -area;
    ivec2 t = b; b = c; c = t;
    float tz = z.y; z.y = z.z; z.z = tz;
  }
  // Pixels whose centres (p + 0.5) lie within the snapped box.
  const int halfPixel = 1 << (UL_SWR_SUBPIXEL_BITS - 1);
  ivec2 lo = min(min(a, b), c), hi = max(max(a, b), c);
  ivec2 p0 = max((lo - halfPixel + (1 << UL_SWR_SUBPIXEL_BITS) - 1) >> UL_SWR_SUBPIXEL_BITS, ivec2(0));
  ivec2 p1 = min((hi - halfPixel) >> UL_SWR_SUBPIXEL_BITS, ivec2(size) - 1);
  if (any(greaterThan(p0, p1))) return;
  if (any(isnan(z)) || any(isinf(z))) return;

  uvec2 blocks = uvec2(p1 - p0) / uint(UL_SWR_BLOCK) + 1u;
  uint blockCount = blocks.x * blocks.y;
  uint piece = atomicAdd(rasterState.pieces, 1u);
  uint first = atomicAdd(rasterState.blocks, blockCount);
  if (first > 0xFFFFFFFFu - blockCount) atomicMax(rasterState.dispatch.w, 1u);  // the counter wrapped
  if (piece >= rasterState.pieceCapacity || first > 0xFFFFFFFFu - blockCount ||
      first + blockCount > rasterState.blockCapacity)
    return;  // counted: the host grows the buffers and runs the frame again (or reports the wrap)
  RasterTriangle t;
  t.xy01 = ivec4(a, b);
  t.xy2 = ivec4(c, p0.x | (p0.y << 16), p1.x | (p1.y << 16));
  // Depth comes from the exact edge functions: their weights are never negative inside, so the
  // sum has no cancellation, whatever the triangle's size or shape.
  t.depth = vec4(z, 1.0 / float(area));
  t.info = uvec4(triangle + 1u, blocks.x, masked ? 1u : 0u, 0u);
  pieces[piece] = t;
  if (blockCount <= kSerialBlocks) {
    for (uint k = 0u; k < blockCount; ++k) rasterBlocks[first + k] = uvec2(piece, k);
  } else {
    sharedBigPieces[atomicAdd(sharedBigPieceCount, 1u)] = uvec3(piece, first, blockCount);
  }
}

void setupTriangle() {
  // A 2D grid of workgroups (rows of UL_SWR_DISPATCH_WIDTH), within every device's dispatch limit.
  uint group = gl_WorkGroupID.y * uint(UL_SWR_DISPATCH_WIDTH) + gl_WorkGroupID.x;
  uint tri = group * uint(UL_SWR_SETUP_WORKGROUP) + gl_LocalInvocationIndex;
  if (tri >= pc.triangleCount) return;
  uint material = triangleMaterials[tri];
  if (material == UL_SWR_UNDRAWN_TRIANGLE) return;  // the raster passes draw only the scene's draws
  // alphaMode BLEND is drawn after the shading, forward (visibility.cpp): it hides nothing here.
  uint alphaMode = materials[material].modes.x;
  if (alphaMode == UL_ALPHA_BLEND) return;
  bool masked = alphaMode == UL_ALPHA_MASK;
  vec4 c[3];
  for (int k = 0; k < 3; ++k) {
    c[k] = clipPosition(frame.clipFromWorld, vertexPosition(sceneIndices[tri * 3u + uint(k)]));
    if (any(isnan(c[k])) || any(isinf(c[k]))) return;  // a position that overflows: nothing to draw
  }
  vec2 guard = 1.0 + 2.0 * UL_SWR_GUARD_BAND / frame.viewport.xy;
  bool inside = true;
  for (int i = 0; i < 5; ++i) {
    vec4 pl = clipPlane(i, guard);
    if (dot(pl, c[0]) < 0.0 || dot(pl, c[1]) < 0.0 || dot(pl, c[2]) < 0.0) inside = false;
  }
  if (inside) {
    emitPiece(c[0], c[1], c[2], tri, masked);
    return;
  }
  // Sutherland-Hodgman against the five planes: at most 8 vertices, a fan of 6 pieces.
  vec4 poly[8], next[8];
  poly[0] = c[0]; poly[1] = c[1]; poly[2] = c[2];
  int n = 3;
  for (int i = 0; i < 5 && n > 0; ++i) {
    vec4 pl = clipPlane(i, guard);
    int m = 0;
    for (int k = 0; k < n; ++k) {
      vec4 p = poly[k], q = poly[(k + 1) % n];
      float dp = dot(pl, p), dq = dot(pl, q);
      if (dp >= 0.0 && m < 8) next[m++] = p;
      // Always from the inside vertex to the outside one, so two triangles sharing this edge
      // compute the same clipped vertex (no crack between them).
      if ((dp >= 0.0) != (dq >= 0.0) && m < 8)
        next[m++] = dp >= 0.0 ? mix(p, q, dp / (dp - dq)) : mix(q, p, dq / (dq - dp));
    }
    n = m;
    for (int k = 0; k < n; ++k) poly[k] = next[k];
  }
  for (int k = 1; k + 1 < n; ++k) emitPiece(poly[0], poly[k], poly[k + 1], tri, masked);
}

void main() {
  if (gl_LocalInvocationIndex == 0u) sharedBigPieceCount = 0u;
  barrier();
  setupTriangle();
  barrier();
  for (uint i = 0u; i < sharedBigPieceCount; ++i) {
    uvec3 big = sharedBigPieces[i];
    for (uint k = gl_LocalInvocationIndex; k < big.z; k += uint(UL_SWR_SETUP_WORKGROUP))
      rasterBlocks[big.y + k] = uvec2(big.x, k);
  }
}
