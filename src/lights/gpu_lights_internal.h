// GpuLights' implementation, shared by the public class and the renderer (which records the upload
// inside its own pass, whose barriers cover it).
#pragma once

#include <utility>
#include <vector>

#include "gpu/device.h"
#include "gpu/resources.h"
#include "shared_types.h"
#include "unilight/gpu_lights.h"

namespace unilight {

struct GpuLights::Impl {
  Impl(gpu::Device& device, size_t initialCapacity);

  // True when the buffers were replaced (descriptors naming them must be rewritten).
  bool ensureCapacity(size_t lightCount);
  void stage(const LightSet& lights, double timeSeconds, float threshold);
  void stageRange(const LightSet& lights, size_t first, size_t count, double timeSeconds, float threshold);
  void recordCopies(VkCommandBuffer cmd);
  void uploadCompleted();

  // Lights positions as staged this frame (host memory), and their colours and attenuation.
  const glm::vec4* stagedPositions() const { return static_cast<const glm::vec4*>(positionsStaging.mapped()); }

  gpu::Device& device;
  gpu::Buffer positions, positionsStaging, params, paramsStaging;
  size_t capacity = 0;
  uint32_t count = 0;
  uint64_t paramsRevision = 0;  // LightSet::revision() of the params on the GPU; 0: none
  uint64_t stagedRevision = 0;  // ... of the params staged (on the GPU once the upload completes)
  std::vector<gpu_shared::GpuLightParams> hostParams;  // what paramsStaging holds
  // What the next upload copies, in lights: [first, first + count) ranges.
  std::vector<std::pair<uint32_t, uint32_t>> positionRanges, paramRanges;
};

}  // namespace unilight
