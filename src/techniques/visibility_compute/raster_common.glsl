// The compute rasterizer's descriptor set (UL_SWR_SET) and the visibility buffer it writes.
#ifndef UNILIGHT_RASTER_COMMON_GLSL
#define UNILIGHT_RASTER_COMMON_GLSL
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

layout(std430, set = UL_SWR_SET, binding = UL_SWR_BINDING_VERTICES) readonly buffer VertexBlock { float vertexFloats[]; };
layout(std430, set = UL_SWR_SET, binding = UL_SWR_BINDING_INDICES) readonly buffer IndexBlock { uint sceneIndices[]; };
layout(std430, set = UL_SWR_SET, binding = UL_SWR_BINDING_TRIANGLES) buffer TriangleBlock { RasterTriangle pieces[]; };
layout(std430, set = UL_SWR_SET, binding = UL_SWR_BINDING_BLOCKS) buffer BlockBlock { uvec2 rasterBlocks[]; };
layout(std430, set = UL_SWR_SET, binding = UL_SWR_BINDING_STATE) buffer StateBlock { RasterState rasterState; };
layout(std430, set = UL_SWR_SET, binding = UL_SWR_BINDING_BACK_FACE_CULL) readonly buffer BackFaceCullBlock { uint backFaceCull[]; };
layout(std430, set = UL_SWR_SET, binding = UL_SWR_BINDING_TRIANGLE_MATERIALS) readonly buffer TriangleMaterialBlock { uint triangleMaterials[]; };

vec3 vertexPosition(uint v) {
  uint b = v * UL_VERTEX_FLOATS;
  return vec3(vertexFloats[b], vertexFloats[b + 1u], vertexFloats[b + 2u]);
}

// Edge function of a -> b at p (subpixels): positive on the inside of a piece in setup's winding
// (clockwise on screen, y down). Exact: coordinates stay within 2^24, so products fit in 64 bits.
int64_t edgeFunction(ivec2 a, ivec2 b, ivec2 p) {
  return int64_t(b.x - a.x) * int64_t(p.y - a.y) - int64_t(b.y - a.y) * int64_t(p.x - a.x);
}
// Top-left rule (as D3D, NVIDIA and llvmpipe): a pixel centre exactly on an edge belongs to the
// triangle only if the edge is a top edge (horizontal, interior below) or a left edge.
bool isTopLeft(ivec2 a, ivec2 b) { return (b.y == a.y && b.x > a.x) || b.y < a.y; }
#endif
