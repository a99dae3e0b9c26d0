// The C++ twin of the GPU's light motion: shaders/common/light_motion.h compiled with glm, and the
// packing of a PointLight into the GpuLightMotion the GPU animates from.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

#include "shared_types.h"
#include "unilight/lights.h"

namespace unilight::motion {
using namespace glm;
using gpu_shared::GpuLightMotion;
#include "light_motion.h"

inline GpuLightMotion packMotion(const PointLight& l, float range) {
  const LightMotion& m = l.motion;
  return {vec4(l.position, range), vec4(m.orbitRadius, m.orbitSpeed, m.orbitPhase, m.bobHeight),
          vec4(m.bobSpeed, m.bobPhase, 0.0f, 0.0f)};
}

}  // namespace unilight::motion
