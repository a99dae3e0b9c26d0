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
    pipeline_ = makeScenePipeline(ctx, shaders::vertex_vert, shaders::vertex_frag, {}, {ctx.hdrFormat}, true,
                                  VK_COMPARE_OP_GREATER);
  }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    VkCommandBuffer cmd = recorder.beginPass("raster+lighting");
    drawScenePass(cmd, ctx, pipeline_, true, true);
  }

  bool evaluatesAllLights() const override { return true; }

 private:
  gpu::Pipeline pipeline_;
};

}  // namespace

std::unique_ptr<Technique> createVertexTechnique() { return std::make_unique<VertexTechnique>(); }

}  // namespace unilight::techniques
