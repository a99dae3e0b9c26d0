#version 460
// deferred's G-buffer without the PBR channels (albedo, normal, position): gbuffer.glsl.
#include "gbuffer.glsl"
