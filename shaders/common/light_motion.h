// How a light moves: the one formula, compiled as GLSL (GpuLights' animation pass and the culler's
// sphere pass) and as C++ (LightSet::positionAt), so the CPU and the GPU place a light alike.
// The light circles its base position in the horizontal plane and bobs vertically (LightMotion).
//
// Precision. Everything is 32-bit float, the time included. An angle phase + speed * t is rounded
// twice, so it carries an error of about |speed * t| * 2^-23 rad; the position, of the orbit radius
// (or bob height) times that: at t = 1 h and 1.2 rad/s about 5e-4 rad, 1.2 mm on a 2.4 m orbit; at
// t = 1 day, 3 cm. The wrap to [-pi, pi] keeps sin and cos inside the range where Vulkan bounds
// their error (2^-11 absolute): that bound, times the radius, is how far the GPU may place a light
// from the C++ formula at any t (the multiply and add are correctly rounded on both, and `precise`
// keeps the GPU from fusing them). Runs longer than hours: restart the clock.
#ifndef UNILIGHT_LIGHT_MOTION_H
#define UNILIGHT_LIGHT_MOTION_H

#ifdef __cplusplus
#define UL_MOTION_FN inline
#define UL_PRECISE
#else
#define UL_MOTION_FN
#define UL_PRECISE precise
#endif

// a - 2 pi round(a / 2 pi): the same angle in [-pi, pi].
UL_MOTION_FN float wrapAngle(float a) {
  UL_PRECISE float turns = floor(a * 0.15915494309189535f + 0.5f);
  UL_PRECISE float wrapped = a - turns * 6.2831853071795865f;
  return wrapped;
}

// World position (xyz) and range (w) of a light at time t (seconds).
UL_MOTION_FN vec4 lightPositionAt(GpuLightMotion m, float t) {
  UL_PRECISE float orbitAngle = m.orbit.z + m.orbit.y * t;
  UL_PRECISE float bobAngle = m.bob.y + m.bob.x * t;
  float orbit = wrapAngle(orbitAngle), bob = wrapAngle(bobAngle);
  vec3 offset = vec3(m.orbit.x * cos(orbit), m.orbit.w * sin(bob), m.orbit.x * sin(orbit));
  return vec4(vec3(m.basePositionRange) + offset, m.basePositionRange.w);
}

#endif
