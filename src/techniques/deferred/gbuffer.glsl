// deferred, raster half: the G-buffer. The fragment shader only samples the material and takes
// the normal map's normal to world space; no light is touched here. Two shaders include it:
// gbuffer.frag writes the PBR channels too (UL_GBUFFER_SURFACE), gbuffer_basic.frag only the
// three targets a Lambert or Blinn-Phong scene without emission reads (on lavapipe the two
// targets fewer cost 37 of 113 CPU ms of the courtyard's raster; docs/benchmarks.md, branch cpu3).
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "surface_fragment.glsl"

layout(location = 0) out vec4 outAlbedo;  // rgb: base colour, a: shininess
layout(location = 1) out vec4 outNormal;  // xyz: world normal, w: specular strength
// The interpolated world position, kept exactly: a position rebuilt from depth differs in the
// last bits, which moves a pixel across a light's range cut-off now and then.
layout(location = 2) out vec4 outPosition;
#ifdef UL_GBUFFER_SURFACE
layout(location = 3) out vec4 outSurface;   // x: metallic, y: roughness, z: occlusion (pbr)
layout(location = 4) out vec4 outEmissive;  // rgb: emissive radiance
#endif

void main() {
  SurfacePoint s = surfacePoint();
  outAlbedo = vec4(s.albedo, s.shininess);
  outNormal = vec4(s.N, s.specularStrength);
  outPosition = vec4(s.P, 1.0);
#ifdef UL_GBUFFER_SURFACE
  outSurface = vec4(s.metallic, s.roughness, s.occlusion, 0.0);
  outEmissive = vec4(s.emissive, 0.0);
#endif
}
