// unified on CPU devices, at up to UL_MAX_UNROLLED_LIGHTS lights (unified.cpp): the pipeline is
// made for the frame's exact count (UL_SPEC_UNROLLED_LIGHTS) and its loop unrolled, so each light
// is read at constant offsets from the uniform views of the light buffers below, with no loop to
// mask. Mesa 22.3's llvmpipe reads a storage buffer in a loop over the lanes with a branch per
// lane and word, even at a uniform index; a uniform buffer (push constants too) in a fragment
// shader by a gather of the lanes' words (a fragment shader never takes its scalar path:
// invocation_0_must_be_active in gallivm's lp_bld_nir_soa.c is false for that stage); a flat
// varying by one broadcast load. So the vertex shader, where a uniform load outside control flow
// is scalar, reads the draw's material, the camera and the ambient term, and, where the lights are
// points of one falloff, the first UL_MAX_VARYING_LIGHTS of them, and hands them to the fragment
// shader as flat varyings (unified_lights.vert, unified_lights.frag, UL_VARYING_LIGHTS); the
// fragment shader reads the other lights from the uniform views. Same words, same order, same sums.
#ifndef UNILIGHT_FIRST_LIGHTS_GLSL
#define UNILIGHT_FIRST_LIGHTS_GLSL
layout(constant_id = UL_SPEC_UNROLLED_LIGHTS) const uint kUnrolledLights = 0u;
layout(std140, set = 0, binding = UL_BINDING_FIRST_LIGHTS) uniform FirstLightsBlock {
  vec4 firstLightPositions[UL_MAX_UNROLLED_LIGHTS];
};
layout(std140, set = 0, binding = UL_BINDING_FIRST_LIGHT_PARAMS) uniform FirstLightParamsBlock {
  GpuLightParams firstLightParams[UL_MAX_UNROLLED_LIGHTS];
};

#ifdef UL_VARYING_LIGHTS
// 1 where this pipeline's lights fit the varyings (sphere, colour, attenuation: point lights of one
// falloff, which need no direction, cone or kind), else 0.
const uint kLightsInVaryings = UL_KINDS_POINTS_OF_ONE_FALLOFF(kLightKinds);
// Light k: vLights[2k] its sphere, vLights[2k + 1] its colour (rgb) and A0, and A1, A2 in the xy
// (k even) or zw (k odd) of vLightTails[k / 2]. Then the material's four vec4 (baseColorFactor,
// params, pbr, emissive), its modes and the camera position with the ambient term in w.
#ifdef UL_VERTEX_STAGE
#define UL_FLAT_VARYING flat out
#else
#define UL_FLAT_VARYING flat in
#endif
layout(location = UL_VARYING_LIGHTS_LOCATION) UL_FLAT_VARYING vec4 vLights[2 * UL_MAX_VARYING_LIGHTS];
layout(location = UL_VARYING_TAILS_LOCATION) UL_FLAT_VARYING vec4 vLightTails[UL_MAX_VARYING_LIGHTS / 2];
layout(location = UL_VARYING_MATERIAL_LOCATION) UL_FLAT_VARYING vec4 vMaterial[4];
layout(location = UL_VARYING_MATERIAL_LOCATION + 4) UL_FLAT_VARYING uvec4 vMaterialModes;
layout(location = UL_VARYING_MATERIAL_LOCATION + 5) UL_FLAT_VARYING vec4 vCameraAmbient;
#ifndef UL_VERTEX_STAGE
// surface_fragment.glsl's inputs, from the varyings (the texture indices: the raster passes bind
// their textures per material, so no fragment reads them).
#define UL_FRAGMENT_MATERIAL GpuMaterial(vMaterial[0], vMaterial[1], uvec4(0u), vMaterial[2], vMaterial[3], vMaterialModes)
#define UL_FRAGMENT_CAMERA vCameraAmbient.xyz
#define UL_FRAGMENT_AMBIENT vCameraAmbient.w
#endif
#endif
#endif
