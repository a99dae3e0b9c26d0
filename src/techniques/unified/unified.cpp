// unified — the article's technique. One pass for any N: the vertex shader hands the tangent
// frame to the fragment shader, which takes the normal map's normal to world space and loops
// over every light in the lights buffer. The brute-force reference every other technique matches.
#include "embedded_shaders.h"
#include "techniques/scene_pass.h"

namespace unilight::techniques {
namespace {

class UnifiedTechnique final : public LightingTechnique {
 public:
  void create(RenderContext& ctx) override {
    // CPU devices unroll the loop at small counts (unified.frag): one pipeline per count met, up
    // to UL_MAX_UNROLLED_LIGHTS. GPUs read a uniform index from a storage buffer once a subgroup
    // anyway, so they keep the one loop.
    const bool unroll = ctx.unrollLights >= 0 ? ctx.unrollLights != 0 : ctx.device->isCpu();
    maxUnrolled_ = unroll ? UL_MAX_UNROLLED_LIGHTS : 0u;
    pipeline_ = makeLitScenePipeline(ctx, shaders::surface_vert, shaders::unified_frag, {}, {ctx.hdrFormat}, true,
                                     VK_COMPARE_OP_GREATER);
    blended_ = makeLitBlendedPipeline(ctx, shaders::surface_vert, shaders::unified_frag, {});
    // The unrolled pipelines take the material, the camera and the first point lights as flat
    // varyings (first_lights.glsl), where the device's shaders have that many input components.
    const uint32_t components = UL_VARYING_LOCATIONS_END * 4;
    varying_ = unroll && ctx.device->limits().maxFragmentInputComponents >= components &&
               ctx.device->limits().maxVertexOutputComponents >= components;
    if (varying_) {
      varyingPipeline_ = makeLitScenePipeline(ctx, shaders::unified_lights_vert, shaders::unified_lights_frag, {},
                                              {ctx.hdrFormat}, true, VK_COMPARE_OP_GREATER);
      varyingBlended_ = makeLitBlendedPipeline(ctx, shaders::unified_lights_vert, shaders::unified_lights_frag, {});
    }
  }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    const uint32_t unrolled = ctx.lightCount <= maxUnrolled_ ? ctx.lightCount : 0u;
    // Point lights of one falloff (first_lights.glsl's kLightsInVaryings): with spots or
    // directional lights, which stay in the uniform views, the varyings measured no faster on
    // lavapipe (docs/benchmarks.md, "lavapipe, 2026-12-15 20:15-20:30 UTC").
    const bool varying = unrolled > 0 && varying_ && UL_KINDS_POINTS_OF_ONE_FALLOFF(ctx.lightKinds & UL_LIGHT_KINDS_ALL) != 0u;
    KindsPipeline& pipeline = varying ? varyingPipeline_ : pipeline_;
    KindsPipeline& blended = varying ? varyingBlended_ : blended_;
    // One pass: raster and lighting are the same draw.
    drawForwardPass(recorder.beginPass("raster+lighting"), ctx, pipeline.get(ctx.lightKinds, unrolled),
                    blended.get(ctx.lightKinds, unrolled), true);
  }

  bool evaluatesAllLights() const override { return true; }

 private:
  uint32_t maxUnrolled_ = 0;
  bool varying_ = false;
  KindsPipeline pipeline_, blended_, varyingPipeline_, varyingBlended_;
};

}  // namespace

TechniqueInfo describeUnified() {
  return {.name = "unified",
          .description = "the article's unified per-pixel loop over every light in one pass (brute force)",
          .culled = false,
          .create = []() -> std::unique_ptr<LightingTechnique> { return std::make_unique<UnifiedTechnique>(); }};
}

}  // namespace unilight::techniques
