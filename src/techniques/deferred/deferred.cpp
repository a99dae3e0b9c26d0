// deferred — raster writes a G-buffer (albedo + shininess, world normal + specular strength,
// world position, depth; with PBR shading or emission also metallic + roughness + occlusion, emissive); compute bounds each 16x16 tile's depth and culls lights per tile (as tiled
// does); then unilight::DeferredLighting, the public component (deferred_lighting.cpp), does all
// the per-pixel lighting, one workgroup per tile with the tile's lights staged in shared memory.
// On GPUs whose fragment units are a small slice of the chip (the H100's are on 2 of 66 TPCs) this
// keeps the light loop on every SM. alphaMode BLEND draws are left out of the G-buffer and drawn
// after the lighting, forward, back to front, with the brute-force loop (unified's fragment shader).
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include "embedded_shaders.h"
#include "techniques/deferred/deferred_lighting_internal.h"
#include "techniques/scene_pass.h"
#include "techniques/technique_culler.h"

namespace unilight::techniques {
namespace {

// Whether any material emits light (emission is texture x factor, so a zero factor emits nothing).
bool sceneEmits(const Scene& scene) {
  return std::any_of(scene.materials.begin(), scene.materials.end(),
                     [](const Material& m) { return m.emissiveFactor != glm::vec3(0.0f); });
}

class DeferredTechnique final : public LightingTechnique {
 public:
  void create(RenderContext& ctx) override {
    gpu::Device& device = *ctx.device;
    gpu::ImageDesc desc{ctx.options.width, ctx.options.height, 1, VK_FORMAT_R16G16B16A16_SFLOAT,
                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT};
    albedo_ = gpu::createImageInLayout(device, desc, VK_IMAGE_LAYOUT_GENERAL, "G-buffer albedo");
    normal_ = gpu::createImageInLayout(device, desc, VK_IMAGE_LAYOUT_GENERAL, "G-buffer normal");
    gpu::ImageDesc positionDesc = desc;
    positionDesc.format = VK_FORMAT_R32G32B32A32_SFLOAT;
    position_ = gpu::createImageInLayout(device, positionDesc, VK_IMAGE_LAYOUT_GENERAL, "G-buffer position");
    // The PBR channels only where a pixel's colour reads them: PBR shading, or emission.
    withSurface_ = ctx.options.shading == Shading::Pbr || sceneEmits(*ctx.scene);
    std::vector<VkFormat> formats = {desc.format, desc.format, positionDesc.format};
    if (withSurface_) {
      surface_ = gpu::createImageInLayout(device, desc, VK_IMAGE_LAYOUT_GENERAL, "G-buffer surface");
      emissive_ = gpu::createImageInLayout(device, desc, VK_IMAGE_LAYOUT_GENERAL, "G-buffer emissive");
      formats.insert(formats.end(), {desc.format, desc.format});
    }
    // No set of its own: the culler owns its set, and the lighting its own (DeferredLighting).
    culler_.create(ctx, CullMode::TilesWithDepth);
    gbuffer_ = makeScenePipeline(ctx, shaders::surface_vert,
                                 withSurface_ ? std::span<const uint32_t>(shaders::gbuffer_frag)
                                              : std::span<const uint32_t>(shaders::gbuffer_basic_frag),
                                 {}, formats, true, VK_COMPARE_OP_GREATER);
    // BLEND surfaces loop over every light: the tile lists were culled against the G-buffer's
    // depth, which a transparent surface in front of it lies outside of (README).
    blended_ = makeLitBlendedPipeline(ctx, shaders::surface_vert, shaders::unified_frag, {});
    lighting_ = std::make_unique<DeferredLighting::Impl>(
        device, DeferredLightingOptions{ctx.options.width, ctx.options.height, ctx.countLights() != 0},
        TechniqueCuller::tileShading(ctx));
  }

  void prepare(RenderContext& ctx) override { culler_.prepare(ctx); }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    VkImageView targets[] = {albedo_.view(), normal_.view(), position_.view(), surface_.view(), emissive_.view()};
    // G-buffer of the opaque draws (BLEND ones come after the lighting)
    drawScenePass(recorder.beginPass("raster"), ctx, gbuffer_, true, true, true,
                  std::span<const VkImageView>(targets, withSurface_ ? 5 : 3), {}, DrawSet::Opaque);
    culler_.record(recorder.beginPass("cull"), ctx);
    DeferredFrame frame;
    frame.gbuffer = {.depth = ctx.depth->view(), .position = position_.view(), .normal = normal_.view(),
                     .albedo = albedo_.view()};
    if (withSurface_) {
      frame.gbuffer.surface = surface_.view();
      frame.gbuffer.emissive = emissive_.view();
    }
    frame.target = ctx.hdr->view();
    frame.lists = culler_.output();
    for (uint32_t k = 0; k < ctx.frame.counts.y; ++k) directional_[k] = ctx.frame.directionalLights[k / 4][k % 4];
    frame.lights = {ctx.lightPositions->handle(), ctx.lightParams->handle(),
                    std::span<const uint32_t>(directional_.data(), ctx.frame.counts.y)};
    frame.shading = {glm::vec3(ctx.frame.cameraPosition), ctx.frame.shading.x,
                     (ctx.frame.flags.x & UL_FLAG_SPECULAR) != 0u, ctx.frame.flags.y == UL_SHADING_PBR};
    if (ctx.countLights()) frame.lightCounts = ctx.lightCountBuffer->handle();
    lighting_->record(recorder.beginPass("lighting"), frame, false, ctx.lightKinds);  // the pass carries the barriers
    // Transparents: forward, back to front over the lit image.
    if (sceneHasAlphaBlend(*ctx.scene)) drawBlendedPass(recorder.beginPass("raster+lighting"), ctx, blended_.get(ctx.lightKinds));
  }

  bool finishFrame(RenderContext& ctx, FrameStats& stats) override { return culler_.finishFrame(ctx, stats); }
  const TechniqueCuller* culler() const override { return &culler_; }
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const override {
    auto m = culler_.memoryUsage();
    m.push_back({"G-buffer", albedo_.bytes() + normal_.bytes() + position_.bytes() + surface_.bytes() + emissive_.bytes()});
    return m;
  }

 private:
  TechniqueCuller culler_;
  gpu::Image albedo_, normal_, position_, surface_, emissive_;  // surface_, emissive_: withSurface_ only
  bool withSurface_ = true;
  gpu::Pipeline gbuffer_;
  KindsPipeline blended_;
  std::unique_ptr<DeferredLighting::Impl> lighting_;
  std::array<uint32_t, UL_MAX_DIRECTIONAL_LIGHTS> directional_{};  // this frame's, from the frame uniforms
};

}  // namespace

TechniqueInfo describeDeferred() {
  return {.name = "deferred",
          .description = "G-buffer raster, then tiled culling and all lighting in compute (the fast path "
                         "where fragment units are scarce)",
          .culled = true,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return std::make_unique<DeferredTechnique>();
          }};
}

}  // namespace unilight::techniques
