#version 460
// unified: one pass for any number of lights. The normal map's normal is taken to world space
// here and the shader loops over every light in the lights buffer.
#extension GL_EXT_control_flow_attributes : require
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "surface_fragment.glsl"

layout(location = 0) out vec4 outColor;

// CPU devices, at up to UL_MAX_UNROLLED_LIGHTS lights: the pipeline is made for the frame's exact
// count (unified.cpp) and the loop unrolled, so each light's words are read from the uniform views
// of the light buffers at constant offsets, with no loop to mask. Mesa 22.3's llvmpipe reads a
// storage buffer in a loop over the lanes with a branch per lane and word, even at a uniform
// index; a uniform buffer in a fragment shader by a gather of the lanes' words, without branches
// (seen in the JIT code). Same lights, same order, same sums.
layout(constant_id = UL_SPEC_UNROLLED_LIGHTS) const uint kUnrolledLights = 0u;
layout(std140, set = 0, binding = UL_BINDING_FIRST_LIGHTS) uniform FirstLightsBlock {
  vec4 firstLightPositions[UL_MAX_UNROLLED_LIGHTS];
};
layout(std140, set = 0, binding = UL_BINDING_FIRST_LIGHT_PARAMS) uniform FirstLightParamsBlock {
  GpuLightParams firstLightParams[UL_MAX_UNROLLED_LIGHTS];
};

// Light k (< UL_MAX_UNROLLED_LIGHTS) as loadLight(k) reads it, from the uniform views.
GpuPointLight loadFirstLight(uint k) {
  GpuPointLight l;
  UL_ASSEMBLE_LIGHT(l, firstLightPositions, firstLightParams, k, kLightKinds);
  return l;
}

void main() {
  FragmentLighting f = beginFragmentLighting();
  if (kUnrolledLights > 0u) {
    [[unroll]] for (uint k = 0u; k < min(kUnrolledLights, uint(UL_MAX_UNROLLED_LIGHTS)); ++k)
      accumulateLightAt(loadFirstLight(k), f.s.P, f.brdf, f.diffuse, f.specularSum);
  } else {
    uint count = frame.counts.x;
    for (uint i = 0u; i < count; ++i) accumulateLightWorld(i, f.s.P, f.brdf, f.diffuse, f.specularSum);
  }
  outColor = litColor(f);
}
