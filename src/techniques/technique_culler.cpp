#include "techniques/technique_culler.h"

namespace unilight::techniques {

std::vector<gpu::DescriptorBinding> TechniqueCuller::outputBindings(VkShaderStageFlags stages) {
  std::vector<gpu::DescriptorBinding> bindings;
  for (uint32_t b : {UL_BINDING_LIGHT_INDICES, UL_BINDING_LIGHT_GRID, UL_BINDING_LIST_STATE,
                     UL_BINDING_COARSE_LISTS, UL_BINDING_TILE_DEPTH, UL_BINDING_VIEW_SPHERES})
    bindings.push_back({b, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, stages});
  return bindings;
}

TileShading TechniqueCuller::tileShading(const RenderContext& ctx) {
  return {ctx.shadeLanes, int32_t(ctx.shadingSpecialization()), ctx.subgroupSkip};
}

std::vector<gpu::SpecializationValue> TechniqueCuller::tileShadingSpecialization(const RenderContext& ctx) {
  std::vector<gpu::SpecializationValue> out = tileShading(ctx).specialization(*ctx.device);
  out.push_back({UL_SPEC_COUNT_LIGHTS, ctx.countLights()});
  return out;
}

void TechniqueCuller::create(RenderContext& ctx, CullMode mode, gpu::DescriptorSet& outputs,
                             const gpu::Buffer* visibility) {
  outputs_ = &outputs;
  createCuller(ctx, mode, visibility);
}

void TechniqueCuller::create(RenderContext& ctx, CullMode mode) { createCuller(ctx, mode, nullptr); }

void TechniqueCuller::createCuller(RenderContext& ctx, CullMode mode, const gpu::Buffer* visibility) {
  const CullDepthSource source = mode == CullMode::Clusters ? CullDepthSource::None
                                 : visibility               ? CullDepthSource::VisibilityBuffer
                                                            : CullDepthSource::Image;
  culler_ = std::make_unique<unilight::LightCuller>(std::make_unique<unilight::LightCuller::Impl>(
      *ctx.device, CullerOptions{ctx.options.width, ctx.options.height}, source, ctx.initialListCapacity,
      ctx.cullGroup, ctx.cullScratchEntries, ctx.cullBlock, ctx.cullCellTest, ctx.cullBitmask,
      ctx.cullCoarseBitmask));
  if (source == CullDepthSource::Image) culler_->impl().setDepthImage(ctx.depth->view(), VK_IMAGE_LAYOUT_GENERAL);
  if (visibility) culler_->impl().setVisibilityBuffer(visibility->handle());
  if (outputs_) culler_->impl().bindOutputs(*outputs_);
}

void TechniqueCuller::prepare(RenderContext& ctx) {
  if (culler_->impl().prepare(ctx.lightCount) && outputs_) culler_->impl().bindOutputs(*outputs_);
  culler_->impl().writeGrid(ctx.frame);
}

void TechniqueCuller::record(VkCommandBuffer cmd, RenderContext& ctx) {
  const CullView view{ctx.frame.viewFromWorld, ctx.clipFromView, ctx.frame.projection.x,
                      ctx.frame.projection.y};
  // The sphere pass animates the renderer's lights (their positions are written there, for the
  // shading passes after it).
  const LightCuller::Impl::Animation animation{ctx.lightMotion->handle(), ctx.lightAnimation};
  culler_->impl().record(cmd, {ctx.lightPositions->handle(), ctx.lightCount}, view, false, ctx.recorder, &animation);
}

bool TechniqueCuller::finishFrame(RenderContext& ctx, FrameStats& stats) {
  const CullResult r = culler_->impl().finishFrame();
  stats.listEntries = r.entries;
  stats.longestList = r.longestList;
  stats.listsCulledTwice = r.listsCulledTwice;
  stats.listScratch = r.scratchEntries;
  if (!r.recordAgain) return false;
  if (outputs_) culler_->impl().bindOutputs(*outputs_);  // the grown lists
  prepare(ctx);
  ++stats.listGrowths;
  return true;
}

}  // namespace unilight::techniques
