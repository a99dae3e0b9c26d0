// CPU light culling: the per-chunk culling of unified-culled, and the reference the tests hold
// the GPU's tile and cluster lists against. Same conservative tests, in double precision.
#pragma once

#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "shared_types.h"
#include "unilight/scene.h"

namespace unilight::core {

// Does the sphere (centre, radius) touch the box? (Closest point of the box within the radius.)
bool sphereTouchesBox(glm::vec3 centre, float radius, const Aabb& box);

// Appends, in light order, the indices of lights whose range sphere touches the box.
void appendLightsTouchingBox(const Aabb& box, const gpu_shared::GpuPointLight* lights, uint32_t count,
                             std::vector<uint32_t>& out);

}  // namespace unilight::core
