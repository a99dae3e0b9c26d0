// clustered — screen tiles of 32x32 pixels x 24 exponential depth slices. Compute assigns lights
// to clusters (coarse tiles first, then each cluster's view-space box) with no depth pre-pass;
// the forward pass finds its pixel's cluster from its view depth and loops over that list.
// Shares its fragment shader with tiled (src/techniques/tiled/culled_forward.frag, mode 1).
#include "embedded_shaders.h"
#include "techniques/scene_pass.h"
#include "techniques/technique_culler.h"

namespace unilight::techniques {
namespace {

class ClusteredTechnique final : public LightingTechnique {
 public:
  void create(RenderContext& ctx) override {
    // Its own set: the culler's lists, read by the forward pass.
    set_ = gpu::DescriptorSet(*ctx.device, TechniqueCuller::outputBindings(VK_SHADER_STAGE_FRAGMENT_BIT));
    ctx.techniqueSet = &set_;
    culler_.create(ctx, CullMode::Clusters, set_);
    forward_ = makeLitScenePipeline(ctx, shaders::surface_vert, shaders::culled_forward_frag,
                                    {{UL_SPEC_CULL_MODE, 1u}, {UL_SPEC_COUNT_LIGHTS, ctx.countLights()}},
                                    {ctx.hdrFormat}, true, VK_COMPARE_OP_GREATER);
    forwardBlended_ = makeLitBlendedPipeline(ctx, shaders::surface_vert, shaders::culled_forward_frag,
                                             {{UL_SPEC_CULL_MODE, 1u}, {UL_SPEC_COUNT_LIGHTS, ctx.countLights()}});
  }

  void prepare(RenderContext& ctx) override { culler_.prepare(ctx); }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    culler_.record(recorder.beginPass("cull"), ctx);
    drawForwardPass(recorder.beginPass("raster+lighting"), ctx, forward_, forwardBlended_, true);
  }

  bool finishFrame(RenderContext& ctx, FrameStats& stats) override { return culler_.finishFrame(ctx, stats); }
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const override { return culler_.memoryUsage(); }
  const TechniqueCuller* culler() const override { return &culler_; }

 private:
  TechniqueCuller culler_;
  gpu::DescriptorSet set_;
  KindsPipeline forward_, forwardBlended_;  // opaque and MASK draws; BLEND ones, back to front
};

}  // namespace

TechniqueInfo describeClustered() {
  return {.name = "clustered",
          .description = "lights culled per 32x32 tile x 24 exponential depth slices in compute; no "
                         "depth pre-pass",
          .culled = true,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return std::make_unique<ClusteredTechnique>();
          }};
}

}  // namespace unilight::techniques
