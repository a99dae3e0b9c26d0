// DeferredLighting's implementation, shared by the public unilight::DeferredLighting and the
// renderer's deferred technique (which calls exactly this code, inside its own pass whose
// barriers and timestamps cover it). It owns its descriptor set (set UL_DEFERRED_SET: its
// uniforms, the light buffers, the culler's lists, the G-buffer, the target), its sampler and its
// pipeline; the shader is deferred_lighting.comp beside it.
#pragma once

#include "gpu/device.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "techniques/tile_shading.h"
#include "unilight/deferred_lighting.h"

namespace unilight {

struct DeferredLighting::Impl {
  // Throws Error (InvalidArgument) for a 0 or oversized size. shading: the renderer's deferred
  // technique fixes specular (and tests the lanes); the public class takes the device's pick.
  Impl(gpu::Device& device, const DeferredLightingOptions& options, const techniques::TileShading& shading = {});

  // Checks frame (Error naming what is wrong), points the set at it, writes the uniforms and
  // records the dispatch. ownBarriers: the public contract's leading and trailing barriers.
  void record(VkCommandBuffer cmd, const DeferredFrame& frame, bool ownBarriers);

  gpu::Device& device;
  DeferredLightingOptions options;

 private:
  void check(const DeferredFrame& frame) const;

  uint32_t tilesX_ = 0, tilesY_ = 0;
  gpu::Buffer uniforms_;
  gpu::Buffer unusedCounts_;  // without countLights: what the (compiled-out) count binding names
  gpu::Sampler sampler_;
  gpu::DescriptorSet set_;
  gpu::Pipeline pipeline_;
};

}  // namespace unilight
