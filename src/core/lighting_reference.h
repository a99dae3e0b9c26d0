// The C++ twin of the shaders' lighting: the same source (shaders/common/point_light.h and the
// surface response it calls, brdf.h) compiled as C++ with glm, so tests compare rendered pixels
// against the very equation the GPU runs.
#pragma once

#include <algorithm>
#include <cmath>

#include <glm/glm.hpp>

#include "core/gpu_light.h"
#include "shared_types.h"
#include "unilight/lights.h"

namespace unilight::reference {
using namespace glm;
using gpu_shared::GpuPointLight;
#include "point_light.h"

// The linear colour of a surface point lit by 'lights' at time t (no textures: albedo given).
inline vec3 shadePoint(vec3 P, vec3 N, vec3 V, vec3 albedo, const LightSet& lights, double t,
                       float threshold, float ambient, bool specular, float shininess,
                       float specularStrength) {
  const SurfaceBrdf surface = makeSurfaceBrdf(specular ? UL_SHADING_BLINN_PHONG : UL_SHADING_LAMBERT, N, V, albedo,
                                              0.0f, 1.0f, shininess);
  vec3 diffuse(0.0f), spec(0.0f);
  for (size_t i = 0; i < lights.size(); ++i) {
    const vec3 position = lights.positionAt(i, t);
    const GpuPointLight l = core::gpuLight(lights[i], position, threshold);
    accumulateLight(l, P - position, vec3(l.direction), surface, diffuse, spec);
  }
  return composeSurface(albedo, ambient, diffuse, spec, specularStrength);
}

// 8-bit display value of a linear colour, as the resolve pass writes it.
inline glm::u8vec3 toDisplay8(vec3 linearColor, float exposure) {
  vec3 e = encodeDisplay(linearColor, exposure);
  return glm::u8vec3(glm::round(glm::clamp(e, 0.0f, 1.0f) * 255.0f));
}

}  // namespace unilight::reference
