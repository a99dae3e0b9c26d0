// visibility, shading half: everything after "which triangle" runs in compute, one 16x16 tile a
// workgroup. Compiled twice: visibility_shade.comp reads the triangle ids from the visibility
// image, visibility_compute/visibility_shade_buffer.comp from the compute rasterizer's buffer.
// Per pixel: the triangle's three vertices, barycentrics from the pixel's ray (so P and the attributes are what the rasterizer would interpolate), texture gradients from the
// neighbouring pixel rays of its 2x2 quad (as the fragment stage's derivatives are), the material
// sampled in a loop over the tile's materials (each index uniform across the workgroup, so no
// descriptor indexing feature is needed), and the tile's lights staged through shared memory.
#include "lighting.glsl"
#define UL_CULLING_SET UL_TECHNIQUE_SET  // this pass reads its culler's lists in the technique's set
#include "culling.glsl"
#include "light_lists.glsl"
#include "tile_light_loop.glsl"
#define UL_MATERIAL_TEXELS_ONLY  // the scene's textures are this pass's array, not a material set
#include "material.glsl"

layout(local_size_x = UL_TILE_SIZE, local_size_y = UL_TILE_SIZE) in;
layout(set = UL_TECHNIQUE_SET, binding = UL_BINDING_HDR_OUT, rgba16f) uniform writeonly image2D hdrOut;
layout(std430, set = UL_VIS_SET, binding = UL_VIS_BINDING_VERTICES) readonly buffer VertexBlock { float vertexFloats[]; };
layout(std430, set = UL_VIS_SET, binding = UL_VIS_BINDING_INDICES) readonly buffer IndexBlock { uint sceneIndices[]; };
layout(std430, set = UL_VIS_SET, binding = UL_VIS_BINDING_TRIANGLE_MATERIALS) readonly buffer TriMatBlock { uint triangleMaterials[]; };
layout(set = UL_VIS_SET, binding = UL_VIS_BINDING_VISIBILITY) uniform usampler2D visibilityImage;
#ifdef UL_VISIBILITY_FROM_BUFFER
// Triangle ids from the compute rasterizer's buffer (visibility-compute) instead of the image.
layout(std430, set = UL_TECHNIQUE_SET, binding = UL_BINDING_VISIBILITY_BUFFER) readonly buffer VisibilityBufferBlock { uvec2 visibilityBuffer[]; };
#endif
#define UL_SCENE_TEXTURES_SET UL_VIS_SET
#define UL_SCENE_TEXTURES_BINDING UL_VIS_BINDING_TEXTURES
#include "scene_textures.glsl"

shared uint sMaterialMask[UL_VIS_MAX_MATERIALS / 32];

vec3 vertexVec3(uint v, uint offset) {
  uint b = v * UL_VERTEX_FLOATS + offset;
  return vec3(vertexFloats[b], vertexFloats[b + 1u], vertexFloats[b + 2u]);
}
vec4 vertexVec4(uint v, uint offset) { return vec4(vertexVec3(v, offset), vertexFloats[v * UL_VERTEX_FLOATS + offset + 3u]); }
vec2 vertexUv(uint v) { uint b = v * UL_VERTEX_FLOATS + 10u; return vec2(vertexFloats[b], vertexFloats[b + 1u]); }

// Barycentrics (b1, b2) of the ray through a pixel position against the triangle's plane.
vec2 barycentricsAt(vec2 pixel, vec3 p0, vec3 e1, vec3 e2) {
  return barycentricsOfRay(mat3(frame.worldFromView) * viewRayAt(pixel), p0, e1, e2);
}

void main() {
  uvec2 pixel = tilePixel();
  bool inside = pixel.x < uint(frame.viewport.x) && pixel.y < uint(frame.viewport.y);
  uint vis = 0u;
  if (inside)
#ifdef UL_VISIBILITY_FROM_BUFFER
    vis = visibilityBuffer[pixel.y * uint(frame.viewport.x) + pixel.x].x;
#else
    vis = texelFetch(visibilityImage, ivec2(pixel), 0).r;
#endif
  bool covered = vis != 0u;
  if (gl_LocalInvocationIndex < UL_VIS_MAX_MATERIALS / 32) sMaterialMask[gl_LocalInvocationIndex] = 0u;
  barrier();

  vec3 P = vec3(0.0), N = vec3(0.0, 0.0, 1.0), T = vec3(1.0, 0.0, 0.0), V = vec3(0.0, 0.0, 1.0);
  bool backFace = false;
  float tangentSign = 1.0;
  vec2 uv = vec2(0.0), uvDx = vec2(0.0), uvDy = vec2(0.0);
  uint material = 0u;
  if (covered) {
    uint tri = vis - 1u;
    uint i0 = sceneIndices[tri * 3u], i1 = sceneIndices[tri * 3u + 1u], i2 = sceneIndices[tri * 3u + 2u];
    vec3 p0 = vertexVec3(i0, 0u), p1 = vertexVec3(i1, 0u), p2 = vertexVec3(i2, 0u);
    vec3 e1 = p1 - p0, e2 = p2 - p0;
    vec2 centre = vec2(pixel) + 0.5;
    vec2 b = barycentricsAt(centre, p0, e1, e2);
    vec3 w = vec3(1.0 - b.x - b.y, b.x, b.y);
    P = p0 * w.x + p1 * w.y + p2 * w.z;
    N = normalize(vertexVec3(i0, 3u) * w.x + vertexVec3(i1, 3u) * w.y + vertexVec3(i2, 3u) * w.z);
    vec4 t = vertexVec4(i0, 6u) * w.x + vertexVec4(i1, 6u) * w.y + vertexVec4(i2, 6u) * w.z;
    T = normalize(t.xyz);
    tangentSign = t.w < 0.0 ? -1.0 : 1.0;
    vec2 uv0 = vertexUv(i0), uv1 = vertexUv(i1), uv2 = vertexUv(i2);
    uv = uv0 * w.x + uv1 * w.y + uv2 * w.z;
    // Gradients across the pixel's 2x2 quad, as a fragment shader's coarse derivatives are (one
    // pair per quad, from its top-left pixel: what implicit-LOD sampling uses on lavapipe).
    vec2 quad = vec2(pixel & ~1u) + 0.5;
    vec2 bq = barycentricsAt(quad, p0, e1, e2);
    vec2 bx0 = bq, bx1 = barycentricsAt(quad + vec2(1.0, 0.0), p0, e1, e2);
    vec2 by0 = bq, by1 = barycentricsAt(quad + vec2(0.0, 1.0), p0, e1, e2);
    uvDx = (uv1 - uv0) * (bx1.x - bx0.x) + (uv2 - uv0) * (bx1.y - bx0.y);
    uvDy = (uv1 - uv0) * (by1.x - by0.x) + (uv2 - uv0) * (by1.y - by0.y);
    backFace = dot(cross(e1, e2), frame.cameraPosition.xyz - P) < 0.0;  // counter-clockwise is the front
    material = min(triangleMaterials[tri], uint(UL_VIS_MAX_MATERIALS - 1));
    atomicOr(sMaterialMask[material / 32u], 1u << (material % 32u));
    V = normalize(frame.cameraPosition.xyz - P);
  }
  barrier();

  // Materials present in the tile, one at a time: the index is the same for the whole workgroup.
  SurfacePoint s = SurfacePoint(P, N, V, vec3(0.0), 0.0, 1.0, 1.0, vec3(0.0), 1.0, 0.0);
  for (uint word = 0u; word < UL_VIS_MAX_MATERIALS / 32; ++word) {
    uint bits = sMaterialMask[word];
    while (bits != 0u) {
      uint m = word * 32u + uint(findLSB(bits));
      bits &= bits - 1u;
      if (covered && material == m) {
        GpuMaterial gm = materials[m];
        // A slot no material of the scene fills reads its default texel (material.glsl).
#define UL_SCENE_TEXEL(slot, texture) \
  (materialSlotSampled(slot) ? sampleSceneTexture(texture, uv, uvDx, uvDy) : kDefaultTexel)
        s.albedo = (UL_SCENE_TEXEL(UL_MATERIAL_BINDING_BASE_COLOR, gm.textures.x) * gm.baseColorFactor).rgb;
        vec3 nt = materialSlotSampled(UL_MATERIAL_BINDING_NORMAL) ? sampleSceneTexture(gm.textures.y, uv, uvDx, uvDy).rgb
                                                                   : kDefaultNormalTexel;
        nt = decodeNormalTexel(nt, gm.params.x);
        s.N = tangentToWorld(nt, N, vec4(T, tangentSign));
        if (backFace && gm.modes.y != 0u) s.N = -s.N;  // glTF doubleSided
        vec2 mr = metallicRoughnessOf(gm, UL_SCENE_TEXEL(UL_MATERIAL_BINDING_METALLIC_ROUGHNESS, gm.textures.z));
        s.metallic = mr.x;
        s.roughness = mr.y;
        s.occlusion = occlusionOf(gm, UL_SCENE_TEXEL(UL_MATERIAL_BINDING_OCCLUSION, gm.textures.w));
        s.emissive = emissiveOf(gm, UL_SCENE_TEXEL(UL_MATERIAL_BINDING_EMISSIVE, gm.modes.z));
        s.shininess = gm.params.y;
        s.specularStrength = gm.params.z;
      }
    }
  }

  vec3 c = shadeTilePixel(inside, covered, pixel, s);
  if (inside) imageStore(hdrOut, ivec2(pixel), vec4(c, 1.0));
}
