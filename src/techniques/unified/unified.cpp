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
    pipeline_ = makeScenePipeline(ctx, shaders::surface_vert, shaders::unified_frag, {}, {ctx.hdrFormat}, true,
                                  VK_COMPARE_OP_GREATER);
  }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    // One pass: raster and lighting are the same fragment shader.
    VkCommandBuffer cmd = recorder.beginPass("raster+lighting");
    drawScenePass(cmd, ctx, pipeline_, true, true);
  }

  bool evaluatesAllLights() const override { return true; }

 private:
  gpu::Pipeline pipeline_;
};

}  // namespace

std::unique_ptr<Technique> createUnifiedTechnique() { return std::make_unique<UnifiedTechnique>(); }

}  // namespace unilight::techniques
