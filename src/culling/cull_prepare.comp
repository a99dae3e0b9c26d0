#version 460
// Once a frame, one invocation per light: its culling sphere in view space, so the coarse and
// fine culling passes read one vec4 per test instead of transforming every light again.
#include "lighting.glsl"
#include "culling.glsl"

layout(local_size_x = UL_CULL_WORKGROUP) in;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < frame.counts.x) viewSpheres[i] = cullingSphere(lightPositions[i]);
}
