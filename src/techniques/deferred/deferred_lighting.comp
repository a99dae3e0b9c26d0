#version 460
// deferred, lighting half: all per-pixel lighting in compute, one 16x16 workgroup per tile. The
// tile's list is staged through shared memory UL_SHADE_BATCH lights at a time, so each light is
// read from memory once per tile and evaluated by all 256 pixels from on-chip storage.
// Every binding is in the one set of unilight::DeferredLighting (UL_DEFERRED_SET, shared_types.h).
#include "lighting.glsl"
#define UL_CULLING_SET UL_DEFERRED_SET  // the culler's lists, as the caller passes them
#include "culling.glsl"
#include "light_lists.glsl"
#include "tile_light_loop.glsl"

layout(local_size_x = UL_TILE_SIZE, local_size_y = UL_TILE_SIZE) in;
layout(set = UL_DEFERRED_SET, binding = UL_BINDING_DEPTH) uniform sampler2D depthImage;
layout(set = UL_DEFERRED_SET, binding = UL_BINDING_GBUFFER_ALBEDO) uniform sampler2D gbufferAlbedo;
layout(set = UL_DEFERRED_SET, binding = UL_BINDING_GBUFFER_NORMAL) uniform sampler2D gbufferNormal;
layout(set = UL_DEFERRED_SET, binding = UL_BINDING_GBUFFER_POSITION) uniform sampler2D gbufferPosition;
// The PBR channels, read where the G-buffer has them (DeferredGBuffer::surface): a specialization
// constant, since llvmpipe would fetch them even behind a uniform branch.
layout(constant_id = UL_SPEC_GBUFFER_SURFACE) const uint kGBufferSurface = 1u;
layout(set = UL_DEFERRED_SET, binding = UL_BINDING_GBUFFER_SURFACE) uniform sampler2D gbufferSurface;
layout(set = UL_DEFERRED_SET, binding = UL_BINDING_GBUFFER_EMISSIVE) uniform sampler2D gbufferEmissive;
layout(set = UL_DEFERRED_SET, binding = UL_BINDING_HDR_OUT, rgba16f) uniform writeonly image2D hdrOut;

void main() {
  uvec2 pixel = tilePixel();
  bool inside = pixel.x < uint(frame.viewport.x) && pixel.y < uint(frame.viewport.y);
  float d = inside ? texelFetch(depthImage, ivec2(pixel), 0).r : 0.0;
  bool covered = d > 0.0;
  SurfacePoint s = SurfacePoint(vec3(0.0), vec3(0.0, 0.0, 1.0), vec3(0.0, 0.0, 1.0), vec3(0.0), 0.0, 1.0, 1.0,
                                vec3(0.0), 1.0, 0.0);
  if (covered) {
    ivec2 p = ivec2(pixel);
    s.P = texelFetch(gbufferPosition, p, 0).xyz;
    vec4 a = texelFetch(gbufferAlbedo, p, 0);
    vec4 n = texelFetch(gbufferNormal, p, 0);
    s.albedo = a.rgb;
    s.shininess = a.a;
    s.N = normalize(n.xyz);
    s.specularStrength = n.w;
    if (kGBufferSurface != 0u) {
      vec4 m = texelFetch(gbufferSurface, p, 0);
      s.metallic = m.x;
      s.roughness = m.y;
      s.occlusion = m.z;
      s.emissive = texelFetch(gbufferEmissive, p, 0).rgb;
    }
    s.V = normalize(frame.cameraPosition.xyz - s.P);
  }
  vec3 c = shadeTilePixel(inside, covered, pixel, s);
  if (inside) imageStore(hdrOut, ivec2(pixel), vec4(c, 1.0));
}
