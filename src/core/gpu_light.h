// A light as the GPU sees it (shared_types.h's GpuPointLight): the culling sphere uploaded every
// frame, and the parameters uploaded when the light set changes. The one place a PointLight becomes
// GPU data: GpuLights' upload, the renderer's record of what it uploaded and the C++ lighting
// reference all pack lights here.
#pragma once

#include <cstdint>
#include <span>

#include <glm/glm.hpp>

#include "shared_types.h"
#include "unilight/lights.h"

namespace unilight::core {

// The sphere the culling passes test (UL_BINDING_LIGHTS' vec4: centre, radius) for a light at
// `position`: a point light's range sphere; for a spot, the smallest sphere around its cone (the
// apex and the cap at its range, "Cull that cone", Bart Wronski 2017), so a narrow spot reaches
// few tiles; a directional light is a point UL_UNCULLED_DISTANCE away that reaches none.
glm::vec4 gpuLightSphere(const PointLight& light, glm::vec3 position, float threshold);

// The parameters (UL_BINDING_LIGHT_PARAMS): colour x intensity, attenuation, unit direction, the
// spot's cone factor scale and offset (glTF's), its range and the sphere's offset, type, falloff.
gpu_shared::GpuLightParams gpuLightParams(const PointLight& light, float threshold);

// Writes the indices of the directional lights into frame.directionalLights and returns how many
// there are (frame.counts.y). Throws Error(InvalidArgument) for more than UL_MAX_DIRECTIONAL_LIGHTS.
uint32_t packDirectionalLights(std::span<const PointLight> lights, gpu_shared::FrameUniforms& frame);

// Both, assembled as the shaders' loadLight does.
gpu_shared::GpuPointLight gpuLight(const PointLight& light, glm::vec3 position, float threshold);
gpu_shared::GpuPointLight gpuLight(glm::vec4 sphere, const gpu_shared::GpuLightParams& params);

}  // namespace unilight::core
