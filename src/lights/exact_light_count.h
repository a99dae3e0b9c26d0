// The exact light count of a rendered frame (bench's "exact ideal"): per pixel, the lights that
// reach its surface point (point: within range; spot: within range and its outer cone;
// directional: always), counted by brute force on the GPU (every light against every
// pixel, in chunks of lights a submission). Slow by design; a diagnostic, never part of a frame.
#pragma once

#include <cstdint>

#include "gpu/device.h"
#include "gpu/resources.h"
#include "unilight/renderer.h"

namespace unilight {

struct ExactCountInputs {
  const gpu::Buffer* frameUniforms = nullptr;  // the frame's FrameUniforms (its matrices and viewport)
  const gpu::Buffer* positions = nullptr;      // vec4 a light: the frame's positions + ranges
  const gpu::Buffer* params = nullptr;         // GpuLightParams a light: type, direction, cone
  uint32_t lightCount = 0;
  const gpu::Image* depth = nullptr;  // the frame's reverse-Z depth (D32), in GENERAL
  VkSampler sampler = VK_NULL_HANDLE; // nearest
  uint32_t width = 0, height = 0;
};

// Mean and max over all pixels (those without a surface count 0) and the total of
// (pixel, light) pairs in range.
LightCountStats countLightsInRange(gpu::Device& device, const ExactCountInputs& in);

}  // namespace unilight
