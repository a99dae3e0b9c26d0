// unified — the article's technique. One pass for any N: the vertex shader hands the tangent
// frame to the fragment shader, which takes the normal map's normal to world space and loops
// over every light in the lights buffer. The brute-force reference every other technique matches.
#include "embedded_shaders.h"
#include "gpu/frame_timer.h"
#include "techniques/technique.h"

namespace unilight::techniques {
namespace {

class UnifiedTechnique final : public Technique {
 public:
  void create(RenderContext& ctx) override {
    gpu::GraphicsPipelineDesc desc;
    desc.vertexShader = shaders::surface_vert;
    desc.fragmentShader = shaders::unified_frag;
    desc.colorFormats = {ctx.hdrFormat};
    desc.depthFormat = ctx.depthFormat;
    const auto sets = ctx.rasterSetLayouts();
    pipeline_ = gpu::Pipeline(*ctx.device, desc, sets, sizeof(gs::DrawConstants));
  }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    // One pass: raster and lighting are the same fragment shader.
    VkCommandBuffer cmd = recorder.beginPass("raster+lighting");
    beginHdrRendering(cmd, ctx, true, true);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.handle());
    VkDescriptorSet set = ctx.globalSet->set();
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pipeline_.layout(), 0, 1, &set, 0, nullptr);
    bindSceneGeometry(cmd, ctx);
    drawSceneChunks(cmd, ctx, pipeline_.layout(), {});
    vkCmdEndRendering(cmd);
  }

  bool evaluatesAllLights() const override { return true; }

 private:
  gpu::Pipeline pipeline_;
};

}  // namespace

std::unique_ptr<Technique> createUnifiedTechnique() { return std::make_unique<UnifiedTechnique>(); }

}  // namespace unilight::techniques
