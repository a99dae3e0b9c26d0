#include "techniques/technique_culler.h"

namespace unilight::techniques {

void TechniqueCuller::create(RenderContext& ctx, CullMode mode, const gpu::Buffer* visibility) {
  const CullDepthSource source = mode == CullMode::Clusters ? CullDepthSource::None
                                 : visibility               ? CullDepthSource::VisibilityBuffer
                                                            : CullDepthSource::Image;
  culler_ = std::make_unique<unilight::LightCuller>(std::make_unique<unilight::LightCuller::Impl>(
      *ctx.device, CullerOptions{ctx.options.width, ctx.options.height}, source, ctx.initialListCapacity));
  // tile_depth.comp declares both sources: the depth image is bound with the visibility buffer too.
  if (source != CullDepthSource::None) culler_->impl().setDepthImage(ctx.depth->view(), VK_IMAGE_LAYOUT_GENERAL);
  if (visibility) culler_->impl().setVisibilityBuffer(visibility->handle());
  culler_->impl().bindOutputs(*ctx.globalSet);
}

void TechniqueCuller::prepare(RenderContext& ctx) {
  if (culler_->impl().prepare(ctx.lightCount)) culler_->impl().bindOutputs(*ctx.globalSet);
  culler_->impl().writeGrid(ctx.frame);
}

void TechniqueCuller::record(VkCommandBuffer cmd, RenderContext& ctx) {
  const CullView view{ctx.frame.viewFromWorld, ctx.frame.clipFromView, ctx.frame.projection.x,
                      ctx.frame.projection.y};
  culler_->impl().record(cmd, {ctx.lightPositions->handle(), ctx.lightCount}, view, false, ctx.recorder);
}

bool TechniqueCuller::finishFrame(RenderContext& ctx, FrameStats& stats) {
  const CullResult r = culler_->impl().finishFrame();
  stats.listEntries = r.entries;
  if (!r.recordAgain) return false;
  culler_->impl().bindOutputs(*ctx.globalSet);  // the grown lists
  prepare(ctx);
  ++stats.listGrowths;
  return true;
}

}  // namespace unilight::techniques
