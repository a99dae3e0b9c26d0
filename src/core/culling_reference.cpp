#include "core/culling_reference.h"

namespace unilight::core {

bool sphereTouchesBox(glm::vec3 centre, float radius, const Aabb& box) {
  glm::dvec3 c(centre);
  glm::dvec3 q = glm::clamp(c, glm::dvec3(box.min), glm::dvec3(box.max)) - c;
  double r = double(radius);
  return glm::dot(q, q) < r * r;
}

void appendLightsTouchingBox(const Aabb& box, const gpu_shared::GpuPointLight* lights, uint32_t count,
                             std::vector<uint32_t>& out) {
  for (uint32_t i = 0; i < count; ++i) {
    const glm::vec4& pr = lights[i].positionRange;
    if (sphereTouchesBox(glm::vec3(pr), pr.w, box)) out.push_back(i);
  }
}

}  // namespace unilight::core
