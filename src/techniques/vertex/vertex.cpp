// vertex — per-vertex lighting, the article's starting point. The vertex shader loops over every
// light with the vertex normal; the fragment shader multiplies the interpolated light by the
// albedo. Cheap per pixel, but a light near the middle of a large triangle is simply missed.
#include "embedded_shaders.h"
#include "gpu/frame_timer.h"
#include "techniques/technique.h"

namespace unilight::techniques {
namespace {

class VertexTechnique final : public Technique {
 public:
  void create(RenderContext& ctx) override {
    gpu::GraphicsPipelineDesc desc;
    desc.vertexShader = shaders::vertex_vert;
    desc.fragmentShader = shaders::vertex_frag;
    desc.colorFormats = {ctx.hdrFormat};
    desc.depthFormat = ctx.depthFormat;
    const auto sets = ctx.rasterSetLayouts();
    pipeline_ = gpu::Pipeline(*ctx.device, desc, sets, sizeof(gs::DrawConstants));
  }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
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

std::unique_ptr<Technique> createVertexTechnique() { return std::make_unique<VertexTechnique>(); }

}  // namespace unilight::techniques
