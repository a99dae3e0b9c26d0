#version 460
// The per-pixel vertex shader (shaders/passes/surface.vert) that also hands the draw's material,
// the camera, the ambient term and (point lights of one falloff) the frame's first lights to
// unified_lights.frag as flat varyings (first_lights.glsl): read here, where llvmpipe loads a
// uniform once for all lanes, instead of gathered per fragment.
#extension GL_EXT_control_flow_attributes : require
#define UL_VERTEX_STAGE
#define UL_VARYING_LIGHTS
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "scene_vertex.glsl"
#include "surface_varyings.glsl"
#include "first_lights.glsl"

void main() {
  emitSurfaceVertex();
  if (kLightsInVaryings != 0u) {
    [[unroll]] for (uint k = 0u; k < min(kUnrolledLights, uint(UL_MAX_VARYING_LIGHTS)); ++k) {
      GpuLightParams p = firstLightParams[k];
      vLights[2u * k] = firstLightPositions[k];
      vLights[2u * k + 1u] = vec4(p.color.rgb, p.attenuation.x);
      if ((k & 1u) == 0u) vLightTails[k / 2u].xy = p.attenuation.yz;
      else vLightTails[k / 2u].zw = p.attenuation.yz;
    }
  }
  GpuMaterial m = draw.material;
  vMaterial[0] = m.baseColorFactor;
  vMaterial[1] = m.params;
  vMaterial[2] = m.pbr;
  vMaterial[3] = m.emissive;
  vMaterialModes = m.modes;
  vCameraAmbient = vec4(frame.cameraPosition.xyz, frame.shading.x);
}
