// DeferredLighting's implementation, shared by the public unilight::DeferredLighting and the
// renderer's deferred technique (which calls exactly this code, inside its own pass whose
// barriers and timestamps cover it). It owns its descriptor set (set UL_DEFERRED_SET: its
// uniforms, the light buffers, the culler's lists, the G-buffer, the target), its sampler and its
// pipeline; the shader is deferred_lighting.comp beside it.
#pragma once

#include <array>
#include <vector>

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
  // lightKinds: UL_LIGHT_KINDS_* bits the frame's lights may have (the renderer knows its set;
  // the public class does not); the directional bit follows frame.lights.directional.
  void record(VkCommandBuffer cmd, const DeferredFrame& frame, bool ownBarriers,
              uint32_t lightKinds = UL_LIGHT_KINDS_ALL);

  gpu::Device& device;
  DeferredLightingOptions options;

 private:
  void check(const DeferredFrame& frame) const;
  // The pipeline for these light kinds and G-buffer channels, compiled on first use (a set's
  // kinds change rarely).
  const gpu::Pipeline& pipelineFor(uint32_t lightKinds, bool surface);

  uint32_t tilesX_ = 0, tilesY_ = 0;
  gpu::Buffer uniforms_;
  gpu::Buffer unusedCounts_;  // without countLights: what the (compiled-out) count binding names
  gpu::Sampler sampler_;
  gpu::DescriptorSet set_;
  std::vector<gpu::SpecializationValue> specialization_;  // all but UL_SPEC_LIGHT_KINDS
  // By the G-buffer's PBR channels (0 none, 1 surface and emissive), then UL_LIGHT_KINDS_* bits.
  std::array<std::array<gpu::Pipeline, UL_LIGHT_KINDS_ALL + 1>, 2> pipelines_;
};

}  // namespace unilight
