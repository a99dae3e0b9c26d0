#version 460
// Once a frame, one invocation per light: its culling sphere in view space, so the coarse and
// fine culling passes read one vec4 per test instead of transforming every light again. For the
// renderer's lights (animation.animate = 1) it first places the light at the frame's time from
// its motion (light_motion.h) and writes that position for the shading passes: the animation
// costs no pass of its own. Otherwise the positions buffer is the caller's, read as given.
#include "shared_types.h"
#include "light_motion.h"

layout(std140, set = 0, binding = UL_BINDING_FRAME) uniform FrameBlock { FrameUniforms frame; };
layout(std430, set = 0, binding = UL_BINDING_LIGHTS) buffer LightBlock { vec4 lightPositions[]; };
layout(std430, set = 0, binding = UL_BINDING_LIGHT_MOTION) readonly buffer MotionBlock { GpuLightMotion lightMotion[]; };
layout(push_constant) uniform AnimationBlock { LightAnimationConstants animation; };

#include "culling.glsl"

layout(local_size_x = UL_CULL_WORKGROUP) in;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= frame.counts.x) return;
  vec4 positionRange;
  if (animation.animate != 0u) {
    positionRange = lightPositionAt(lightMotion[i], animation.timeSeconds);
    lightPositions[i] = positionRange;
  } else {
    positionRange = lightPositions[i];
  }
  viewSpheres[i] = cullingSphere(positionRange);
}
