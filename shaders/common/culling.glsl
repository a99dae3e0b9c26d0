// Light culling geometry shared by the culling passes and the shading passes that read the
// lists: view-space depth from reverse-Z, tile rays, and the conservative sphere tests.
#ifndef UNILIGHT_CULLING_GLSL
#define UNILIGHT_CULLING_GLSL

// The culler's passes read their lists in their own set 0; a technique's shading pass defines
// UL_CULLING_SET as UL_TECHNIQUE_SET, where it binds its culler's outputs.
#ifndef UL_CULLING_SET
#define UL_CULLING_SET 0
#endif

layout(std430, set = UL_CULLING_SET, binding = UL_BINDING_LIGHT_INDICES) buffer ListBlock { uint lightLists[]; };
layout(std430, set = UL_CULLING_SET, binding = UL_BINDING_LIGHT_GRID) buffer GridBlock { uint lightListCounts[]; };
layout(std430, set = UL_CULLING_SET, binding = UL_BINDING_LIST_STATE) buffer StateBlock { ListState listState; };
layout(std430, set = UL_CULLING_SET, binding = UL_BINDING_COARSE_LISTS) buffer CoarseBlock { uint coarseData[]; };
layout(std430, set = UL_CULLING_SET, binding = UL_BINDING_VIEW_SPHERES) buffer SphereBlock { vec4 viewSpheres[]; };
// The packed lists (LightCuller's CullOutput): list i holds lightListCounts[i] lights, from entry
// lightListCounts[lists + i] of lightLists on, lists = tiles x tiles y x slices (cullGrid).
uint listCount() { return frame.cullGrid.x * frame.cullGrid.y * frame.cullGrid.z; }
uint listFirstEntry(uint list) { return lightListCounts[listCount() + list]; }
// Fine tiles' TileDepth (4 uints each), then coarse minimum, then coarse maximum depth bits.
layout(std430, set = UL_CULLING_SET, binding = UL_BINDING_TILE_DEPTH) buffer TileDepthBlock { uint tileDepthData[]; };

// View-space depth (positive, metres) of a pixel centre with reverse-Z depth value d.
float viewDepthFromDepth(vec2 pixelCentre, float d) {
  vec2 ndc = pixelCentre * frame.viewport.zw * 2.0 - 1.0;
  vec4 v = frame.viewFromClip * vec4(ndc, d, 1.0);
  return -v.z / v.w;
}

// View-space position of a pixel centre with reverse-Z depth d.
vec3 viewPositionFromDepth(vec2 pixelCentre, float d) {
  vec2 ndc = pixelCentre * frame.viewport.zw * 2.0 - 1.0;
  vec4 v = frame.viewFromClip * vec4(ndc, d, 1.0);
  return v.xyz / v.w;
}

// The view-space ray through a pixel position, scaled to view depth 1.
vec3 viewRayAt(vec2 pixel) {
  vec2 ndc = pixel * frame.viewport.zw * 2.0 - 1.0;
  vec4 v = frame.viewFromClip * vec4(ndc, 0.5, 1.0);
  vec3 p = v.xyz / v.w;
  return p / -p.z;
}

// A light's sphere, grown a little so rounding between the culling and shading passes (depth
// reconstruction vs interpolated positions) can never drop a light that touches a pixel.
vec4 cullingSphere(vec4 positionRange) {
  vec3 c = (frame.viewFromWorld * vec4(positionRange.xyz, 1.0)).xyz;
  float r = positionRange.w;
  r = r * 1.001 + 1e-4 * abs(c.z) + 1e-5;
  return vec4(c, r);
}

// The view-space bounding box of the sub-frustum of screen rectangle [p0, p1] (pixels) between
// view depths z0..z1. Computed once per tile; tested per light by sphereTouchesBox.
struct TileBox { vec3 lo; vec3 hi; };
// The rectangle's corner rays' bounds (tileBox's first half, kept where one rectangle's box is
// wanted over several depth ranges).
TileBox tileRays(vec2 p0, vec2 p1) {
  vec3 r00 = viewRayAt(p0), r11 = viewRayAt(p1);
  vec3 r01 = viewRayAt(vec2(p0.x, p1.y)), r10 = viewRayAt(vec2(p1.x, p0.y));
  return TileBox(min(min(r00, r11), min(r01, r10)), max(max(r00, r11), max(r01, r10)));
}
TileBox boxOfRays(TileBox rays, float z0, float z1) {
  TileBox b;
  b.lo = min(rays.lo * z0, rays.lo * z1);
  b.hi = max(rays.hi * z0, rays.hi * z1);
  b.lo.z = -z1;
  b.hi.z = -z0;
  return b;
}
TileBox tileBox(vec2 p0, vec2 p1, float z0, float z1) { return boxOfRays(tileRays(p0, p1), z0, z1); }
// Conservative: the box contains the sub-frustum, so a sphere missing the box misses the tile.
bool sphereTouchesBox(vec4 s, TileBox b) {
  vec3 q = clamp(s.xyz, b.lo, b.hi) - s.xyz;
  return dot(q, q) < s.w * s.w;
}

// The four side planes through the eye and the edges of [p0, p1] (normals pointing inwards),
// computed once per coarse tile; sphereTouchesFrustum adds the depth range.
struct FrustumPlanes { vec3 n[4]; };
FrustumPlanes frustumPlanes(vec2 p0, vec2 p1) {
  vec3 a = viewRayAt(p0), b = viewRayAt(vec2(p1.x, p0.y)), c = viewRayAt(p1), d = viewRayAt(vec2(p0.x, p1.y));
  vec3 centre = (a + b + c + d) * 0.25;
  vec3 edges[5] = vec3[5](a, b, c, d, a);
  FrustumPlanes f;
  for (int i = 0; i < 4; ++i) {
    vec3 n = normalize(cross(edges[i], edges[i + 1]));
    f.n[i] = dot(n, centre) < 0.0 ? -n : n;
  }
  return f;
}
bool sphereTouchesSidePlanes(vec4 s, FrustumPlanes f) {
  for (int i = 0; i < 4; ++i)
    if (dot(f.n[i], s.xyz) < -s.w) return false;
  return true;
}
bool sphereTouchesFrustum(vec4 s, FrustumPlanes f, float z0, float z1) {
  float z = -s.z;
  if (z + s.w < z0 || z - s.w > z1) return false;
  return sphereTouchesSidePlanes(s, f);
}

// Coarse list entries (shared_types.h): a light index and the rectangle of its coarse tile's
// cells (cell: cullGrid.w pixels, a fine tile or a cluster tile) that its sphere may reach, found
// from the sphere's tangents through the eye, so that the fine pass reads the sphere only of
// lights that may reach its tile. The columns a sphere reaches are those whose side planes it
// touches (planes through the eye and a vertical screen line: the test in the xz plane is exact),
// so the rectangle, widened by far more than float rounding, holds every cell whose side-plane
// test (sphereTouchesSidePlanes) passes.
const uint kCoarseIndexMask = (1u << UL_COARSE_ENTRY_INDEX_BITS) - 1u;
const uint kCellMask = (1u << UL_COARSE_ENTRY_CELL_BITS) - 1u;
// The cells [first, last] (as reals) the sphere's tangent slopes (x or y per unit depth) span, for
// the coordinate (x or y) c of a centre at depth d; s0: the slope at the coarse tile's first
// edge, perCell: the slope's change per cell.
vec2 tangentCells(float c, float d, float r, float s0, float perCell, float cells) {
  if (!(d > r * 1.001 + 1.0e-6)) return vec2(-1.0, cells);  // the eye within reach in this plane: every cell
  float den = d * d - r * r;
  float root = r * sqrt(c * c + den);
  float t0 = (c * d - root) / den, t1 = (c * d + root) / den;
  float margin = 1.0e-4 * (abs(t0) + abs(t1)) + 1.0e-6;
  float u0 = (t0 - margin - s0) / perCell, u1 = (t1 + margin - s0) / perCell;
  vec2 u = vec2(min(u0, u1), max(u0, u1));
  if (!(u.x <= u.y)) return vec2(-1.0, cells);  // NaN
  return u;
}
// A coarse tile's cell slopes (computed once a workgroup): x, y at its first pixel edge, z, w
// their change per cell.
vec4 coarseCellSlopes(vec2 tileP0) {
  float cellPx = float(frame.cullGrid.w);
  vec3 r0 = viewRayAt(tileP0), rx = viewRayAt(tileP0 + vec2(cellPx, 0.0)), ry = viewRayAt(tileP0 + vec2(0.0, cellPx));
  return vec4(r0.x, r0.y, rx.x - r0.x, ry.y - r0.y);
}
uint packCoarseEntry(uint light, vec4 s, vec4 slopes) {
  float cells = float(UL_COARSE_TILE_SIZE / frame.cullGrid.w);
  float d = -s.z;
  vec2 ux = tangentCells(s.x, d, s.w, slopes.x, slopes.z, cells);
  vec2 uy = tangentCells(s.y, d, s.w, slopes.y, slopes.w, cells);
  uvec4 cell = uvec4(clamp(floor(vec4(ux.x, ux.y, uy.x, uy.y) + vec4(-0.01, 0.01, -0.01, 0.01)), 0.0, cells - 1.0));
  const uint b = UL_COARSE_ENTRY_INDEX_BITS, w = UL_COARSE_ENTRY_CELL_BITS;
  return light | (cell.x << b) | (cell.y << (b + w)) | (cell.z << (b + 2u * w)) | (cell.w << (b + 3u * w));
}
uint coarseEntryLight(uint entry) { return entry & kCoarseIndexMask; }
// Whether the entry's rectangle meets the cells [lo, hi] (inclusive) of its coarse tile.
bool coarseEntryMeetsCells(uint entry, uvec2 lo, uvec2 hi) {
  const uint b = UL_COARSE_ENTRY_INDEX_BITS, w = UL_COARSE_ENTRY_CELL_BITS;
  uvec4 r = uvec4(entry >> b, entry >> (b + w), entry >> (b + 2u * w), entry >> (b + 3u * w)) & kCellMask;
  return r.x <= hi.x && r.y >= lo.x && r.z <= hi.y && r.w >= lo.y;
}

// Depth slice bounds of clustered shading: exponential between near and far.
float sliceNear(uint slice) { return frame.clusterDepth.y * exp(float(slice) * frame.clusterDepth.x); }
uint sliceOfDepth(float z) {
  float s = log(max(z, frame.clusterDepth.y) / frame.clusterDepth.y) * frame.clusterDepth.z;
  return min(uint(max(s, 0.0)), uint(UL_CLUSTER_SLICES - 1));
}

// 2.5D culling: the depth bins of [z0, z1] within a tile's [zMin, zMax].
uint depthBinOf(float z, float zMin, float zMax) {
  float t = (z - zMin) / max(zMax - zMin, 1e-6);
  return uint(clamp(int(floor(t * float(UL_DEPTH_MASK_BINS))), 0, UL_DEPTH_MASK_BINS - 1));
}
// The depths bins [first, last] of a tile's [zMin, zMax] cover, widened by far more than the
// rounding of depthBinOf (a pixel in bin b lies in it).
vec2 depthBinsRange(uint first, uint last, float zMin, float zMax) {
  float w = max(zMax - zMin, 1e-6) / float(UL_DEPTH_MASK_BINS);
  float slack = 1.0e-3 * w + 1.0e-5 * zMax;
  return vec2(max(zMin + float(first) * w - slack, zMin), min(zMin + float(last + 1u) * w + slack, zMax));
}
uint depthMaskOfRange(float z0, float z1, float zMin, float zMax) {
  uint b0 = depthBinOf(z0, zMin, zMax), b1 = depthBinOf(z1, zMin, zMax);
  uint width = b1 - b0 + 1u;
  return width >= 32u ? 0xFFFFFFFFu : (((1u << width) - 1u) << b0);
}

#endif
