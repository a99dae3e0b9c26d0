// How the renderer's culled techniques (tiled, clustered, deferred, visibility, visibility-compute)
// use the public unilight::LightCuller: this holds one, feeds it the renderer's light positions,
// depth and camera, and binds its lists into the technique's own set (UL_TECHNIQUE_SET), where
// the technique's shading pass reads them. The culling
// itself is the public culler's code (src/culling/), with the renderer's passes carrying the
// barriers and GPU timestamp marks.
#pragma once

#include <memory>

#include "culling/culler_internal.h"
#include "techniques/technique.h"
#include "techniques/tile_shading.h"

namespace unilight::techniques {

class TechniqueCuller {
 public:
  // The bindings of the culler's outputs, for the technique to put in its own set.
  static std::vector<gpu::DescriptorBinding> outputBindings(VkShaderStageFlags stages);
  // A shading pass that loops over the lists with tile_light_loop.glsl: its lanes (ctx.shadeLanes,
  // tests) and the renderer's fixed specular; with the light-count view, its specialization.
  static TileShading tileShading(const RenderContext& ctx);
  static std::vector<gpu::SpecializationValue> tileShadingSpecialization(const RenderContext& ctx);
  // outputs: the technique's set, holding outputBindings(); the culler keeps it written (the
  // lists move when they grow). visibility: TilesWithDepth reads the compute rasterizer's
  // buffer, not the depth image.
  void create(RenderContext& ctx, CullMode mode, gpu::DescriptorSet& outputs,
              const gpu::Buffer* visibility = nullptr);
  // For a technique that reads the lists through output() (deferred, through DeferredLighting).
  void create(RenderContext& ctx, CullMode mode);
  // The public culler's output: the lists of the last record(), moved by growth.
  const CullOutput& output() const { return culler_->output(); }
  // Sizes the culler for this frame's lights and sets the grid and capacities in ctx.frame (call
  // before the frame uniforms are uploaded).
  void prepare(RenderContext& ctx);
  // Records the culling dispatches (tile depth first in TilesWithDepth mode) into cmd.
  void record(VkCommandBuffer cmd, RenderContext& ctx);
  // After the frame: true if a list overflowed (capacities grew; run the frame again).
  bool finishFrame(RenderContext& ctx, FrameStats& stats);
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const { return culler_->impl().memoryUsage(); }
  CullingSnapshot snapshot(gpu::Device& device) const { return culler_->impl().snapshot(device); }

 private:
  void createCuller(RenderContext& ctx, CullMode mode, const gpu::Buffer* visibility);
  std::unique_ptr<unilight::LightCuller> culler_;
  gpu::DescriptorSet* outputs_ = nullptr;
};

}  // namespace unilight::techniques
