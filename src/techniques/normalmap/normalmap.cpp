// normalmap — classic tangent-space normal mapping. The vertex shader takes K lights into
// tangent space (K: a specialization constant, default 4, the SM3.0-era interpolator budget);
// N > K lights take ceil(N / K) additive passes over the whole scene. The first pass lays down
// depth; the others test GREATER_OR_EQUAL (reverse-Z) against it and add their K lights. BLEND
// draws come after, one at a time back to front, each taking all its passes before the next: its
// first pass blends "over" what is drawn (a * colour + (1 - a) * behind), later ones add
// a * colour, so together they make the "over" of its whole lit colour.
#include <algorithm>

#include "embedded_shaders.h"
#include "gpu/frame_timer.h"
#include "techniques/kinds_pipeline.h"
#include "techniques/scene_pass.h"

namespace unilight::techniques {
namespace {

class NormalMapTechnique final : public LightingTechnique {
 public:
  void create(RenderContext& ctx) override {
    lightsPerPass_ = ctx.options.lightsPerPass;
    gpu::GraphicsPipelineDesc desc;
    desc.vertexShader = shaders::normalmap_vert;
    desc.fragmentShader = shaders::normalmap_frag;
    desc.specialization = {{UL_SPEC_LIGHTS_PER_PASS, lightsPerPass_}, {UL_SPEC_SPECULAR, ctx.shadingSpecialization()}};
    desc.colorFormats = {ctx.hdrFormat};
    desc.depthFormat = ctx.depthFormat;
    // Each pipeline per light kinds (kinds_pipeline.h).
    auto lit = [&ctx](gpu::GraphicsPipelineDesc d) {
      return KindsPipeline(d.specialization, [&ctx, d](std::vector<gpu::SpecializationValue> spec) {
        gpu::GraphicsPipelineDesc withKinds = d;
        withKinds.specialization = std::move(spec);
        const auto sets = ctx.rasterSetLayouts();
        return gpu::Pipeline(*ctx.device, withKinds, sets, sizeof(gs::DrawConstants));
      });
    };
    // The first pass overwrites (nearer fragments replace farther ones) and lays down depth;
    // blending it would keep the light of surfaces drawn before the nearer ones hid them.
    firstPass_ = lit(desc);
    desc.blend = gpu::Blend::Add;  // RGBA16F target: passes add without 8-bit rounding each time
    desc.depthWrite = false;
    desc.depthCompare = VK_COMPARE_OP_GREATER_OR_EQUAL;
    laterPasses_ = lit(desc);
    if (!sceneHasAlphaBlend(*ctx.scene)) return;
    // BLEND draws lay down no depth: every pass of theirs tests in front of the opaque depth.
    desc.depthCompare = VK_COMPARE_OP_GREATER;
    desc.blend = gpu::Blend::Over;
    blendedFirstPass_ = lit(desc);
    desc.blend = gpu::Blend::AddCovered;
    blendedLaterPasses_ = lit(desc);
  }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    VkCommandBuffer cmd = recorder.beginPass("raster+lighting");
    beginHdrRendering(cmd, ctx, true, true);
    bindSceneGeometry(cmd, ctx);
    const std::vector<uint32_t> opaque = drawsOf(ctx, DrawSet::Opaque);
    const uint32_t kinds = ctx.lightKinds;
    drawPasses(cmd, ctx, firstPass_.get(kinds), laterPasses_.get(kinds), opaque);
    for (uint32_t blended : blendedDrawsBackToFront(ctx))
      drawPasses(cmd, ctx, blendedFirstPass_.get(kinds), blendedLaterPasses_.get(kinds),
                 std::span<const uint32_t>(&blended, 1));
    vkCmdEndRendering(cmd);
  }

  bool evaluatesAllLights() const override { return true; }

 private:
  // The ceil(N / K) passes over the given draws: the first with `first`, the others with `later`.
  void drawPasses(VkCommandBuffer cmd, const RenderContext& ctx, const gpu::Pipeline& first,
                  const gpu::Pipeline& later, std::span<const uint32_t> draws) const {
    const uint32_t passes = std::max(1u, (ctx.lightCount + lightsPerPass_ - 1) / lightsPerPass_);
    for (uint32_t pass = 0; pass < passes; ++pass) {
      const gpu::Pipeline& p = pass == 0 ? first : later;
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.handle());
      ctx.bindFrameSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout());
      gs::DrawConstants dc{};
      dc.firstLight = pass * lightsPerPass_;
      dc.lightCount = std::min(lightsPerPass_, ctx.lightCount - std::min(ctx.lightCount, dc.firstLight));
      dc.drawFlags = pass == 0 ? 1u : 0u;
      drawSceneChunkList(cmd, ctx, p.layout(), dc, draws);
    }
  }

  uint32_t lightsPerPass_ = UL_DEFAULT_LIGHTS_PER_PASS;
  KindsPipeline firstPass_, laterPasses_;
  KindsPipeline blendedFirstPass_, blendedLaterPasses_;  // only for a scene with BLEND draws
};

}  // namespace

TechniqueInfo describeNormalmap() {
  return {.name = "normalmap",
          .description = "tangent-space normal mapping, K lights a pass in interpolators, ceil(N/K) "
                         "additive passes",
          .culled = false,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return std::make_unique<NormalMapTechnique>();
          }};
}

}  // namespace unilight::techniques
