#version 460
// vertex: the classic per-vertex loop. Every light is evaluated at the vertex with the vertex
// normal; the fragment shader only interpolates. Coarse triangles miss lights near their middle.
// With pbr the vertex takes its material's factors (no textures: those are per pixel) for the
// Fresnel and the lobe, and the fragment shader applies the textured colour: an approximation.
#include "lighting.glsl"
#include "scene_vertex.glsl"

layout(location = 0) out vec3 vDiffuse;
layout(location = 1) out vec3 vSpecular;
layout(location = 2) out vec2 vUv;

void main() {
  GpuMaterial m = draw.material;
  vec3 N = normalize(inNormal);
  vec3 V = normalize(frame.cameraPosition.xyz - inPosition);
  // glTF doubleSided: a vertex seen from behind is lit on that side (per vertex, as the rest).
  if (m.modes.y != 0u && dot(N, V) < 0.0) N = -N;
  SurfaceBrdf brdf = makeSurfaceBrdf(shadingModel(), N, V, m.baseColorFactor.rgb, m.pbr.x, m.pbr.y, m.params.y);
  vec3 diffuse = vec3(0.0), specularSum = vec3(0.0);
  uint count = frame.counts.x;
  for (uint i = 0u; i < count; ++i) accumulateLightWorld(i, inPosition, brdf, diffuse, specularSum);
  vDiffuse = diffuse;
  vSpecular = specularSum * (shadingModel() == UL_SHADING_PBR ? 1.0 : m.params.z);
  vUv = inUv;
  gl_Position = clipPosition(frame.clipFromWorld, inPosition);
}
