#include "core/gpu_light.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "unilight/error.h"

namespace unilight::core {
namespace {

namespace gs = gpu_shared;

glm::vec3 unitDirection(const PointLight& light) {
  const glm::dvec3 d(light.direction);
  const double length = std::sqrt(glm::dot(d, d));
  return length > 0.0 ? glm::vec3(d / length) : glm::vec3(0.0f, -1.0f, 0.0f);
}

// Distance from the apex to the centre of the cone's bounding sphere, and its radius, for a cone
// of half-angle `outer` cut by the sphere of radius `range` around the apex. Wide cones (over 45
// degrees): the circle where the cone meets that sphere is a great circle of the bound; narrow
// ones: the apex and that circle lie on it. Both contain the cap between the circle and the axis.
glm::dvec2 coneBound(double outer, double range) {
  constexpr double kQuarterPi = 0.78539816339744831;
  if (outer > kQuarterPi) return {range * std::cos(outer), range * std::sin(outer)};
  const double r = range / (2.0 * std::cos(outer));
  return {r, r};
}

}  // namespace

glm::vec4 gpuLightSphere(const PointLight& light, glm::vec3 position, float threshold) {
  switch (light.type) {
    case LightType::Directional:
      return glm::vec4(float(UL_UNCULLED_DISTANCE), 0.0f, 0.0f, 0.0f);
    case LightType::Spot: {
      const float range = effectiveRange(light, threshold);
      const glm::dvec2 bound = coneBound(light.outerConeAngle, range);
      return glm::vec4(position + unitDirection(light) * float(bound.x), float(bound.y));
    }
    case LightType::Point:
      break;
  }
  return glm::vec4(position, effectiveRange(light, threshold));
}

gs::GpuLightParams gpuLightParams(const PointLight& light, float threshold) {
  gs::GpuLightParams p{};
  p.color = glm::vec4(light.color * light.intensity, 0.0f);
  p.attenuation = glm::vec4(light.attenuation, 0.0f);
  p.direction = glm::vec4(unitDirection(light), 0.0f);
  p.kind = glm::uvec4(uint32_t(light.type), uint32_t(light.falloff), 0u, 0u);
  if (light.type == LightType::Spot) {
    // glTF's: cone factor = clamp(cos * scale + offset, 0, 1)^2, 1 at the inner cone, 0 at the outer.
    const double cosOuter = std::cos(double(light.outerConeAngle));
    const double scale = 1.0 / std::max(1e-3, std::cos(double(light.innerConeAngle)) - cosOuter);
    const float range = effectiveRange(light, threshold);
    p.cone = glm::vec4(float(scale), float(-cosOuter * scale), range,
                       float(coneBound(light.outerConeAngle, range).x));
  }
  return p;
}

uint32_t packDirectionalLights(std::span<const PointLight> lights, gs::FrameUniforms& frame) {
  uint32_t count = 0;
  for (size_t i = 0; i < lights.size(); ++i) {
    if (lights[i].type != LightType::Directional) continue;
    if (count == UL_MAX_DIRECTIONAL_LIGHTS)
      throw Error(ErrorKind::InvalidArgument,
                  fmt::format("light {}: more than {} directional lights (they light every pixel; the frame "
                              "carries at most {})",
                              i, UL_MAX_DIRECTIONAL_LIGHTS, UL_MAX_DIRECTIONAL_LIGHTS));
    frame.directionalLights[count / 4][count % 4] = uint32_t(i);
    ++count;
  }
  return count;
}

gs::GpuPointLight gpuLight(glm::vec4 sphere, const gs::GpuLightParams& p) {
  return {sphere, p.color, p.attenuation, p.direction, p.cone, p.kind};
}

gs::GpuPointLight gpuLight(const PointLight& light, glm::vec3 position, float threshold) {
  return gpuLight(gpuLightSphere(light, position, threshold), gpuLightParams(light, threshold));
}

}  // namespace unilight::core
