#version 460
// GpuLights' animation pass: once a frame, one invocation per light, its world position and range
// at the frame's time from the motion uploaded once (light_motion.h, the formula LightSet::positionAt
// runs on the host). The renderer's culled techniques do this inside the culler's sphere pass
// instead (src/culling/cull_prepare.comp); this pass serves the others and the public GpuLights.
#include "shared_types.h"
#include "light_motion.h"

layout(local_size_x = UL_ANIMATE_WORKGROUP) in;

layout(std430, set = 0, binding = UL_BINDING_LIGHTS) writeonly buffer LightBlock { vec4 lightPositions[]; };
layout(std430, set = 0, binding = UL_BINDING_LIGHT_MOTION) readonly buffer MotionBlock { GpuLightMotion lightMotion[]; };
layout(push_constant) uniform AnimationBlock { LightAnimationConstants animation; };

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i < animation.lightCount) lightPositions[i] = lightPositionAt(lightMotion[i], animation.timeSeconds);
}
