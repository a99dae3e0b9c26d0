// tiled (Forward+) — a depth pre-pass; compute then bounds each 16x16 tile's depth, culls lights
// per coarse tile and per tile (view-space box + 2.5D depth mask); the forward pass shades each
// pixel with its tile's list only, testing GREATER_OR_EQUAL against the pre-pass depth.
#include "embedded_shaders.h"
#include "techniques/light_culler.h"

namespace unilight::techniques {
namespace {

class TiledTechnique final : public Technique {
 public:
  void create(RenderContext& ctx) override {
    culler_.create(ctx, CullMode::TilesWithDepth);
    depthPrepass_ = makeScenePipeline(ctx, shaders::surface_vert, {}, {}, {}, true, VK_COMPARE_OP_GREATER);
    forward_ = makeScenePipeline(ctx, shaders::surface_vert, shaders::culled_forward_frag,
                                 {{UL_SPEC_CULL_MODE, 0u}, {UL_SPEC_COUNT_LIGHTS, ctx.countLights()}},
                                 {ctx.hdrFormat}, false, VK_COMPARE_OP_GREATER_OR_EQUAL);
  }

  void prepare(RenderContext& ctx) override { culler_.prepare(ctx); }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    VkDescriptorSet set = ctx.globalSet->set();
    VkCommandBuffer cmd = recorder.beginPass("raster");  // depth pre-pass
    beginHdrRendering(cmd, ctx, true, true, false);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depthPrepass_.handle());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, depthPrepass_.layout(), 0, 1, &set, 0, nullptr);
    bindSceneGeometry(cmd, ctx);
    drawSceneChunks(cmd, ctx, depthPrepass_.layout(), {});
    vkCmdEndRendering(cmd);

    culler_.record(recorder.beginPass("cull"), ctx);

    cmd = recorder.beginPass("raster+lighting");
    beginHdrRendering(cmd, ctx, true, false);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, forward_.handle());
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, forward_.layout(), 0, 1, &set, 0, nullptr);
    bindSceneGeometry(cmd, ctx);
    drawSceneChunks(cmd, ctx, forward_.layout(), {});
    vkCmdEndRendering(cmd);
  }

  bool finishFrame(RenderContext& ctx, FrameStats& stats) override { return culler_.finishFrame(ctx, stats); }
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const override { return culler_.memoryUsage(); }

 private:
  LightCuller culler_;
  gpu::Pipeline depthPrepass_, forward_;
};

}  // namespace

std::unique_ptr<Technique> createTiledTechnique() { return std::make_unique<TiledTechnique>(); }

}  // namespace unilight::techniques
