#version 460
// deferred, raster half: the G-buffer. The fragment shader only samples the material and takes
// the normal map's normal to world space; no light is touched here.
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "surface_fragment.glsl"

layout(location = 0) out vec4 outAlbedo;  // rgb: base colour, a: shininess
layout(location = 1) out vec4 outNormal;  // xyz: world normal, w: specular strength
// The interpolated world position, kept exactly: a position rebuilt from depth differs in the
// last bits, which moves a pixel across a light's range cut-off now and then.
layout(location = 2) out vec4 outPosition;
layout(location = 3) out vec4 outSurface;   // x: metallic, y: roughness, z: occlusion (pbr)
layout(location = 4) out vec4 outEmissive;  // rgb: emissive radiance

void main() {
  SurfacePoint s = surfacePoint();
  outAlbedo = vec4(s.albedo, s.shininess);
  outNormal = vec4(s.N, s.specularStrength);
  outPosition = vec4(s.P, 1.0);
  outSurface = vec4(s.metallic, s.roughness, s.occlusion, 0.0);
  outEmissive = vec4(s.emissive, 0.0);
}
