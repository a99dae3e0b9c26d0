// unified's fragment shader (unified.frag; unified_lights.frag defines UL_VARYING_LIGHTS): one
// pass for any number of lights. The normal map's normal is taken to world space
// here and the shader loops over every light in the lights buffer.
#extension GL_EXT_control_flow_attributes : require
#include "lighting.glsl"
#include "draw_constants.glsl"
#include "surface_varyings.glsl"
#include "first_lights.glsl"  // before surface_fragment.glsl: with UL_VARYING_LIGHTS, its inputs
#include "surface_fragment.glsl"

layout(location = 0) out vec4 outColor;

// Light k (< UL_MAX_UNROLLED_LIGHTS) as loadLight(k) reads it: from the flat varyings where they
// hold it, else from the uniform views (first_lights.glsl). k is a constant in the unrolled loop,
// so one side compiles away.
GpuPointLight loadFirstLight(uint k) {
  GpuPointLight l;
#ifdef UL_VARYING_LIGHTS
  if (kLightsInVaryings != 0u && k < uint(UL_MAX_VARYING_LIGHTS)) {
    vec4 colorA0 = vLights[2u * k + 1u], tails = vLightTails[k / 2u];
    l.positionRange = vLights[2u * k];
    l.color = vec4(colorA0.rgb, 0.0);
    l.attenuation = vec4(colorA0.a, (k & 1u) == 0u ? tails.xy : tails.zw, 0.0);
    l.direction = vec4(0.0);  // lights of these kinds read none of these (kLightsInVaryings)
    l.cone = vec4(0.0);
    l.kind = uvec4(0u);
    return l;
  }
#endif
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
