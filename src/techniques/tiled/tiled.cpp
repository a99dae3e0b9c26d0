// tiled (Forward+) — a depth pre-pass; compute then bounds each 16x16 tile's depth, culls lights
// per coarse tile and per tile (view-space box + 2.5D depth mask); the forward pass shades each
// pixel with its tile's list only, testing GREATER_OR_EQUAL against the pre-pass depth. BLEND draws
// are left out of the pre-pass and drawn last, back to front, with the brute-force loop.
#include "embedded_shaders.h"
#include "techniques/scene_pass.h"
#include "techniques/technique_culler.h"

namespace unilight::techniques {
namespace {

class TiledTechnique final : public LightingTechnique {
 public:
  void create(RenderContext& ctx) override {
    // Its own set: the culler's lists, read by the forward pass.
    set_ = gpu::DescriptorSet(*ctx.device, TechniqueCuller::outputBindings(VK_SHADER_STAGE_FRAGMENT_BIT));
    ctx.techniqueSet = &set_;
    culler_.create(ctx, CullMode::TilesWithDepth, set_);
    // Depth only; with alphaMode MASK materials the pre-pass must cut out what shading cuts out.
    depthPrepass_ = makeScenePipeline(ctx, shaders::surface_vert,
                                      sceneHasAlphaMask(*ctx.scene) ? std::span<const uint32_t>(shaders::depth_prepass_masked_frag)
                                                                    : std::span<const uint32_t>(),
                                      {}, {}, true, VK_COMPARE_OP_GREATER);
    forward_ = makeLitScenePipeline(ctx, shaders::surface_vert, shaders::culled_forward_frag,
                                    {{UL_SPEC_CULL_MODE, 0u}, {UL_SPEC_COUNT_LIGHTS, ctx.countLights()}},
                                    {ctx.hdrFormat}, false, VK_COMPARE_OP_GREATER_OR_EQUAL);
    // BLEND surfaces loop over every light: the tile lists were culled against the opaque depth,
    // which a transparent surface in front of it lies outside of (README).
    forwardBlended_ = makeLitBlendedPipeline(ctx, shaders::surface_vert, shaders::unified_frag, {});
  }

  void prepare(RenderContext& ctx) override { culler_.prepare(ctx); }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    // Depth pre-pass of the opaque draws: BLEND surfaces hide nothing behind them.
    drawScenePass(recorder.beginPass("raster"), ctx, depthPrepass_, true, true, false, {}, {}, DrawSet::Opaque);
    culler_.record(recorder.beginPass("cull"), ctx);
    drawForwardPass(recorder.beginPass("raster+lighting"), ctx, forward_, forwardBlended_, false);
  }

  bool finishFrame(RenderContext& ctx, FrameStats& stats) override { return culler_.finishFrame(ctx, stats); }
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const override { return culler_.memoryUsage(); }
  const TechniqueCuller* culler() const override { return &culler_; }

 private:
  TechniqueCuller culler_;
  gpu::DescriptorSet set_;
  gpu::Pipeline depthPrepass_;
  KindsPipeline forward_, forwardBlended_;
};

}  // namespace

TechniqueInfo describeTiled() {
  return {.name = "tiled",
          .description = "Forward+: depth pre-pass, lights culled per 16x16 tile (depth bounds, 2.5D "
                         "mask) in compute",
          .culled = true,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return std::make_unique<TiledTechnique>();
          }};
}

}  // namespace unilight::techniques
