#version 460
// deferred's G-buffer with the PBR channels (metallic, roughness, occlusion; emissive): gbuffer.glsl.
#define UL_GBUFFER_SURFACE 1
#include "gbuffer.glsl"
