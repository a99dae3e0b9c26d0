// GpuLights' implementation, shared by the public class and the renderer (which records the copies
// inside its own upload pass, whose barriers cover them, and lets the culler animate).
#pragma once

#include <vector>

#include "gpu/device.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "shared_types.h"
#include "unilight/gpu_lights.h"

namespace unilight {

struct GpuLights::Impl {
  Impl(gpu::Device& device, size_t initialCapacity);

  // True when the buffers were replaced (descriptors naming them must be rewritten).
  bool ensureCapacity(size_t lightCount);
  // Stages what differs from the GPU's copy: the ranges `lights` changed since the revision staged
  // last (LightSet::changesSince), or everything for another set, another threshold or new buffers.
  // Validates only the lights it stages.
  void stage(const LightSet& lights, float threshold);
  void stageRange(const LightSet& lights, size_t first, size_t count, float threshold);
  void setTime(double timeSeconds);
  // The copies of what was staged (transfer), as one vkCmdCopyBuffer per buffer.
  void recordCopies(VkCommandBuffer cmd);
  // The animation pass: positions from the motion at the time set (compute). The copies must be
  // visible to compute reads; the caller orders the positions' writes before their readers.
  void recordAnimate(VkCommandBuffer cmd);
  void uploadCompleted();

  // What the culler's sphere pass needs to animate in its own dispatch instead of recordAnimate.
  gpu_shared::LightAnimationConstants animationConstants() const { return {time, count, 1u, 0u}; }
  // Positions and ranges at the time set, computed on the host from the staged motion with the
  // GPU's formula (for host-side culling: unified-culled); recomputed when the time or lights change.
  const std::vector<glm::vec4>& hostPositions();
  // Colour and attenuation of light i as staged.
  const gpu_shared::GpuLightParams& stagedParams(size_t i) const {
    return static_cast<const gpu_shared::GpuLightParams*>(paramsStaging.mapped())[i];
  }

  gpu::Device& device;
  // positions: written by the GPU (recordAnimate or the culler), never uploaded. motion and params:
  // device copies of the host mirrors motionStaging and paramsStaging, which hold every light.
  gpu::Buffer positions, motion, motionStaging, params, paramsStaging;
  gpu::DescriptorSet animateSet;
  gpu::Pipeline animatePipeline;
  size_t capacity = 0;
  uint32_t count = 0;
  float time = 0.0f;
  uint64_t gpuRevision = 0;     // LightSet::revision() on the GPU; 0: none
  uint64_t stagedRevision = 0;  // ... staged (on the GPU once the pending copies complete); 0: none
  float stagedThreshold = 0.0f;
  std::vector<LightRange> pending;  // what the next upload copies, sorted and merged
  uint64_t uploadBytes = 0;         // host-to-device bytes of the last upload: copies + push constants
  std::vector<glm::vec4> hostPositions_;
  bool hostPositionsValid_ = false;

 private:
  void stageLights(const LightSet& lights, LightRange range, float threshold);
  void addPending(LightRange range);
};

}  // namespace unilight
