// unified on CPU devices, at up to UL_MAX_UNROLLED_LIGHTS lights (unified.cpp): the pipeline is
// made for the frame's exact count (UL_SPEC_UNROLLED_LIGHTS) and its loop unrolled, so each light
// is read at constant offsets from the uniform views of the light buffers below, with no loop to
// mask. Mesa 22.3's llvmpipe reads a storage buffer in a loop over the lanes with a branch per
// lane and word, even at a uniform index; a uniform buffer in a fragment shader by a gather of the
// lanes' words (a fragment shader never takes its scalar path: invocation_0_must_be_active in
// gallivm's lp_bld_nir_soa.c is false for that stage); a flat varying by one broadcast load. So
// up to UL_MAX_VARYING_LIGHTS point lights of one falloff (three vec4 each) are read by the
// vertex shader, where a uniform load is scalar, and reach the fragment shader as flat varyings
// (unified_lights.vert, unified_lights.frag). Same lights, same words, same order, same sums.
#ifndef UNILIGHT_FIRST_LIGHTS_GLSL
#define UNILIGHT_FIRST_LIGHTS_GLSL
layout(constant_id = UL_SPEC_UNROLLED_LIGHTS) const uint kUnrolledLights = 0u;
layout(std140, set = 0, binding = UL_BINDING_FIRST_LIGHTS) uniform FirstLightsBlock {
  vec4 firstLightPositions[UL_MAX_UNROLLED_LIGHTS];
};
layout(std140, set = 0, binding = UL_BINDING_FIRST_LIGHT_PARAMS) uniform FirstLightParamsBlock {
  GpuLightParams firstLightParams[UL_MAX_UNROLLED_LIGHTS];
};
// The lights as flat varyings: light k is vLights[3k .. 3k + 2] (sphere, colour, attenuation).
#ifdef UL_VARYING_LIGHTS
#ifdef UL_VERTEX_STAGE
layout(location = UL_VARYING_LIGHTS_LOCATION) flat out vec4 vLights[3 * UL_MAX_VARYING_LIGHTS];
#else
layout(location = UL_VARYING_LIGHTS_LOCATION) flat in vec4 vLights[3 * UL_MAX_VARYING_LIGHTS];
#endif
#endif
#endif
