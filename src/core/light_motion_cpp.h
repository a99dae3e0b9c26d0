// The C++ twin of the GPU's light motion: shaders/common/light_motion.h compiled with glm, and the
// packing of a light's motion into the GpuLightMotion the GPU animates from.
#pragma once

#include <cmath>

#include <glm/glm.hpp>

#include "shared_types.h"
#include "unilight/lights.h"

namespace unilight::motion {
using namespace glm;
using gpu_shared::GpuLightMotion;
#include "light_motion.h"

// base: what moves (a position, or a light's culling sphere at its base position, whose centre moves
// with the light); moves false packs no motion (a directional light's sphere stays where it is).
inline GpuLightMotion packMotion(vec4 base, const LightMotion& m, bool moves = true) {
  if (!moves) return {base, vec4(0.0f), vec4(0.0f)};
  return {base, vec4(m.orbitRadius, m.orbitSpeed, m.orbitPhase, m.bobHeight),
          vec4(m.bobSpeed, m.bobPhase, 0.0f, 0.0f)};
}

}  // namespace unilight::motion
