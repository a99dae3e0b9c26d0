// deferred — raster writes a G-buffer (albedo + shininess, world normal + specular strength,
// world position, metallic + roughness + occlusion, emissive, depth); compute bounds each 16x16 tile's depth and culls lights per tile (as tiled does); a
// compute pass then does all the per-pixel lighting, one workgroup per tile with the tile's
// lights staged in shared memory. On GPUs whose fragment units are a small slice of the chip
// (the H100's are on 2 of 66 TPCs) this keeps the light loop on every SM.
#include "embedded_shaders.h"
#include "techniques/scene_pass.h"
#include "techniques/technique_culler.h"

namespace unilight::techniques {
namespace {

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
    surface_ = gpu::createImageInLayout(device, desc, VK_IMAGE_LAYOUT_GENERAL, "G-buffer surface");
    emissive_ = gpu::createImageInLayout(device, desc, VK_IMAGE_LAYOUT_GENERAL, "G-buffer emissive");
    sampler_ = gpu::Sampler(device, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, false);
    // Its own set, read by the lighting pass: the culler's lists, depth, the G-buffer, the HDR target.
    constexpr VkDescriptorType kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
    constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
    std::vector<gpu::DescriptorBinding> bindings = TechniqueCuller::outputBindings(kCompute);
    for (uint32_t b : {UL_BINDING_DEPTH, UL_BINDING_GBUFFER_ALBEDO, UL_BINDING_GBUFFER_NORMAL, UL_BINDING_GBUFFER_POSITION,
                       UL_BINDING_GBUFFER_SURFACE, UL_BINDING_GBUFFER_EMISSIVE})
      bindings.push_back({b, kTex, 1, kCompute});
    bindings.push_back({UL_BINDING_HDR_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, kCompute});
    set_ = gpu::DescriptorSet(device, bindings);
    set_.writeImage(UL_BINDING_DEPTH, kTex, ctx.depth->view(), sampler_.handle(), VK_IMAGE_LAYOUT_GENERAL);
    set_.writeImage(UL_BINDING_GBUFFER_ALBEDO, kTex, albedo_.view(), sampler_.handle(), VK_IMAGE_LAYOUT_GENERAL);
    set_.writeImage(UL_BINDING_GBUFFER_NORMAL, kTex, normal_.view(), sampler_.handle(), VK_IMAGE_LAYOUT_GENERAL);
    set_.writeImage(UL_BINDING_GBUFFER_POSITION, kTex, position_.view(), sampler_.handle(), VK_IMAGE_LAYOUT_GENERAL);
    set_.writeImage(UL_BINDING_GBUFFER_SURFACE, kTex, surface_.view(), sampler_.handle(), VK_IMAGE_LAYOUT_GENERAL);
    set_.writeImage(UL_BINDING_GBUFFER_EMISSIVE, kTex, emissive_.view(), sampler_.handle(), VK_IMAGE_LAYOUT_GENERAL);
    set_.writeImage(UL_BINDING_HDR_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.hdr->view(), VK_NULL_HANDLE,
                    VK_IMAGE_LAYOUT_GENERAL);
    ctx.techniqueSet = &set_;

    culler_.create(ctx, CullMode::TilesWithDepth, set_);
    gbuffer_ = makeScenePipeline(ctx, shaders::surface_vert, shaders::gbuffer_frag, {},
                                 {desc.format, desc.format, positionDesc.format, desc.format, desc.format}, true, VK_COMPARE_OP_GREATER);
    lighting_ = gpu::Pipeline(device, shaders::deferred_lighting_comp, ctx.setLayouts(), 0,
                              {{UL_SPEC_COUNT_LIGHTS, ctx.countLights()}});
  }

  void prepare(RenderContext& ctx) override { culler_.prepare(ctx); }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    VkImageView targets[] = {albedo_.view(), normal_.view(), position_.view(), surface_.view(), emissive_.view()};
    drawScenePass(recorder.beginPass("raster"), ctx, gbuffer_, true, true, true, targets);  // G-buffer
    culler_.record(recorder.beginPass("cull"), ctx);
    VkCommandBuffer cmd = recorder.beginPass("lighting");
    gpu::dispatchCompute(cmd, lighting_, {{UL_FRAME_SET, ctx.frameSet->set()}, {UL_TECHNIQUE_SET, set_.set()}},
                         ctx.frame.cullGrid.x, ctx.frame.cullGrid.y, 1);  // one workgroup a tile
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
  gpu::Image albedo_, normal_, position_, surface_, emissive_;
  gpu::Sampler sampler_;
  gpu::DescriptorSet set_;
  gpu::Pipeline gbuffer_, lighting_;
};

}  // namespace

std::unique_ptr<LightingTechnique> createDeferredTechnique() { return std::make_unique<DeferredTechnique>(); }

}  // namespace unilight::techniques
