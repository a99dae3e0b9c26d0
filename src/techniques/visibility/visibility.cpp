// visibility — a visibility buffer: raster writes only the triangle index of each pixel (and
// depth), the cheapest fragment work there is; compute then bounds tile depths and culls lights
// as tiled does, and one compute pass rebuilds each pixel's surface (vertices, barycentrics from
// the pixel ray, texture gradients from its quad), samples the material and lights it. On GPUs
// whose graphics units are a small slice of the chip (the H100's: 2 of 66 TPCs) this leaves the
// fragment stage almost nothing to do. visibility-compute goes further: the same technique with
// the raster itself in compute (visibility_compute/compute_rasterizer.h), so no pass of the frame
// runs on the graphics units at all (its own file: visibility_compute/visibility_compute.cpp).
// alphaMode BLEND: both leave BLEND draws out of their raster and draw them after the shading,
// forward, back to front with the brute-force loop (unified's fragment shader); visibility-compute
// first writes its compute raster's depth into the depth buffer for them to test against.
#include <algorithm>

#include <fmt/format.h>

#include "embedded_shaders.h"
#include "techniques/scene_pass.h"
#include "techniques/technique_culler.h"
#include "techniques/visibility/visibility_technique.h"
#include "techniques/visibility_compute/compute_rasterizer.h"

namespace unilight::techniques {
namespace {

constexpr VkDescriptorType kBuf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
constexpr VkDescriptorType kTex = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;

class VisibilityTechnique final : public LightingTechnique {
 public:
  explicit VisibilityTechnique(bool computeRaster) : computeRaster_(computeRaster) {}

  void create(RenderContext& ctx) override {
    gpu::Device& device = *ctx.device;
    const Scene& scene = *ctx.scene;
    if (scene.textures.size() > UL_VIS_MAX_TEXTURES || scene.materials.size() > UL_VIS_MAX_MATERIALS)
      throw Error(ErrorKind::Unsupported,
                  fmt::format("visibility shades in one compute pass with at most {} textures and {} materials; "
                              "this scene has {} and {} (use deferred)",
                              UL_VIS_MAX_TEXTURES, UL_VIS_MAX_MATERIALS, scene.textures.size(), scene.materials.size()));
    gpu::ImageDesc desc{ctx.options.width, ctx.options.height, 1, VK_FORMAT_R32_UINT,
                        VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_SAMPLED_BIT};
    visibility_ = gpu::createImageInLayout(device, desc, VK_IMAGE_LAYOUT_GENERAL, "visibility buffer");

    std::vector<uint32_t> triangleMaterials(scene.indices.size() / 3, 0);
    for (const DrawChunk& d : scene.draws)
      std::fill_n(triangleMaterials.begin() + d.firstIndex / 3, d.indexCount / 3, d.material);
    triangleMaterials_ = gpu::createBufferWithData(device, triangleMaterials.data(), triangleMaterials.size() * 4,
                                                   VK_BUFFER_USAGE_STORAGE_BUFFER_BIT, "triangle materials");
    pointSampler_ = gpu::Sampler(device, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, false);

    const gpu::DescriptorBinding bindings[] = {
        {UL_VIS_BINDING_VERTICES, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
        {UL_VIS_BINDING_INDICES, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
        {UL_VIS_BINDING_TRIANGLE_MATERIALS, kBuf, 1, VK_SHADER_STAGE_COMPUTE_BIT},
        {UL_VIS_BINDING_VISIBILITY, kTex, 1, VK_SHADER_STAGE_COMPUTE_BIT},
        {UL_VIS_BINDING_TEXTURES, kTex, UL_VIS_MAX_TEXTURES, VK_SHADER_STAGE_COMPUTE_BIT},
    };
    shadeSet_ = gpu::DescriptorSet(device, bindings);
    shadeSet_.writeBuffer(UL_VIS_BINDING_VERTICES, kBuf, ctx.vertices->handle());
    shadeSet_.writeBuffer(UL_VIS_BINDING_INDICES, kBuf, ctx.indices->handle());
    shadeSet_.writeBuffer(UL_VIS_BINDING_TRIANGLE_MATERIALS, kBuf, triangleMaterials_.handle());
    shadeSet_.writeImage(UL_VIS_BINDING_VISIBILITY, kTex, visibility_.view(), pointSampler_.handle(),
                         VK_IMAGE_LAYOUT_GENERAL);
    for (uint32_t i = 0; i < UL_VIS_MAX_TEXTURES; ++i) {
      const gpu::Image& t = (*ctx.textures)[i < ctx.textures->size() ? i : 0];
      shadeSet_.writeImage(UL_VIS_BINDING_TEXTURES, kTex, t.view(), ctx.materialSampler,
                           VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, i);
    }

    // Its own set, read by the shading pass: the culler's lists, the HDR target and (compute
    // raster) the rasterizer's visibility buffer.
    std::vector<gpu::DescriptorBinding> own = TechniqueCuller::outputBindings(VK_SHADER_STAGE_COMPUTE_BIT);
    own.push_back({UL_BINDING_HDR_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, 1, VK_SHADER_STAGE_COMPUTE_BIT});
    // With BLEND draws, visibility-compute's depth resolve (a fragment shader) reads the buffer too.
    const bool blended = sceneHasAlphaBlend(scene);
    if (computeRaster_)
      own.push_back({UL_BINDING_VISIBILITY_BUFFER, kBuf, 1,
                     VK_SHADER_STAGE_COMPUTE_BIT | (blended ? VkShaderStageFlags(VK_SHADER_STAGE_FRAGMENT_BIT) : 0u)});
    set_ = gpu::DescriptorSet(device, own);
    set_.writeImage(UL_BINDING_HDR_OUT, VK_DESCRIPTOR_TYPE_STORAGE_IMAGE, ctx.hdr->view(), VK_NULL_HANDLE,
                    VK_IMAGE_LAYOUT_GENERAL);
    ctx.techniqueSet = &set_;

    if (computeRaster_) {
      rasterizer_.create(ctx);
      set_.writeBuffer(UL_BINDING_VISIBILITY_BUFFER, kBuf, rasterizer_.visibility().handle());
      if (blended) {
        // The compute raster's depth into the depth buffer, for the forward pass of BLEND draws.
        gpu::GraphicsPipelineDesc resolve;
        resolve.vertexShader = shaders::raster_depth_vert;
        resolve.fragmentShader = shaders::raster_depth_frag;
        resolve.depthFormat = ctx.depthFormat;
        resolve.depthCompare = VK_COMPARE_OP_ALWAYS;
        resolve.vertexInput = false;
        const auto sets = ctx.rasterSetLayouts();
        depthResolve_ = gpu::Pipeline(device, resolve, sets, sizeof(gs::DrawConstants));
        blended_ = makeLitBlendedPipeline(ctx, shaders::surface_vert, shaders::unified_frag, {});
      }
    } else {
      // With alphaMode MASK materials the raster needs the texture coordinates for the alpha test.
      const bool masked = sceneHasAlphaMask(*ctx.scene);
      raster_ = makeScenePipeline(ctx, masked ? shaders::surface_vert : shaders::visibility_position_vert,
                                  masked ? shaders::visibility_masked_frag : shaders::visibility_frag, {},
                                  {VK_FORMAT_R32_UINT}, true, VK_COMPARE_OP_GREATER);
      // BLEND surfaces loop over every light: the tile lists were culled against the raster's
      // depth, which a transparent surface in front of it lies outside of (README).
      blended_ = makeLitBlendedPipeline(ctx, shaders::surface_vert, shaders::unified_frag, {});
    }
    culler_.create(ctx, CullMode::TilesWithDepth, set_, computeRaster_ ? &rasterizer_.visibility() : nullptr);
    shade_ = KindsPipeline(TechniqueCuller::tileShadingSpecialization(ctx),
                           [&ctx, this](std::vector<gpu::SpecializationValue> spec) {
                             spec.push_back(sceneTexturesSpecialization(ctx));
                             spec.push_back(materialTexturesSpecialization(*ctx.scene));
                             return gpu::Pipeline(*ctx.device,
                                                  computeRaster_ ? shaders::visibility_shade_buffer_comp
                                                                 : shaders::visibility_shade_comp,
                                                  ctx.setLayouts(shadeSet_.layout()), 0, spec);
                           });
  }

  void prepare(RenderContext& ctx) override { culler_.prepare(ctx); }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    VkImageView target = visibility_.view();
    if (computeRaster_)
      rasterizer_.record(recorder.beginPass("raster"), ctx);  // (depth << 32 | triangle id) in compute
    else
      drawScenePass(recorder.beginPass("raster"), ctx, raster_, true, true, true, std::span<const VkImageView>(&target, 1),
                    {}, DrawSet::Opaque);  // triangle ids + depth of the opaque draws (BLEND ones come last)
    culler_.record(recorder.beginPass("cull"), ctx);
    VkCommandBuffer cmd = recorder.beginPass("lighting");
    gpu::dispatchCompute(cmd, shade_.get(ctx.lightKinds),
                         {{UL_FRAME_SET, ctx.frameSet->set()}, {UL_VIS_SET, shadeSet_.set()}, {UL_TECHNIQUE_SET, set_.set()}},
                         ctx.frame.cullGrid.x, ctx.frame.cullGrid.y, 1);  // one workgroup a tile
    if (!sceneHasAlphaBlend(*ctx.scene)) return;
    if (computeRaster_) {  // the compute raster's depth, for the blended draws to test against
      VkCommandBuffer resolve = recorder.beginPass("transparent depth");
      beginRendering(resolve, ctx, {}, false, false);
      vkCmdBindPipeline(resolve, VK_PIPELINE_BIND_POINT_GRAPHICS, depthResolve_.handle());
      ctx.bindFrameSets(resolve, VK_PIPELINE_BIND_POINT_GRAPHICS, depthResolve_.layout());
      vkCmdDraw(resolve, 3, 1, 0, 0);
      vkCmdEndRendering(resolve);
    }
    // Transparents: forward, back to front over the lit image.
    drawBlendedPass(recorder.beginPass("raster+lighting"), ctx, blended_.get(ctx.lightKinds));
  }

  bool finishFrame(RenderContext& ctx, FrameStats& stats) override {
    bool rasterGrew = computeRaster_ && rasterizer_.finishFrame(ctx);
    bool listsGrew = culler_.finishFrame(ctx, stats);
    return rasterGrew || listsGrew;
  }
  const gpu::Buffer* visibilityBuffer() const override { return computeRaster_ ? &rasterizer_.visibility() : nullptr; }
  const TechniqueCuller* culler() const override { return &culler_; }
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const override {
    auto m = culler_.memoryUsage();
    m.push_back({"visibility buffer + triangle materials", visibility_.bytes() + triangleMaterials_.size()});
    if (computeRaster_)
      for (auto& e : rasterizer_.memoryUsage()) m.push_back(e);
    return m;
  }

 private:
  bool computeRaster_ = false;
  TechniqueCuller culler_;
  ComputeRasterizer rasterizer_;
  gpu::Image visibility_;
  gpu::Buffer triangleMaterials_;
  gpu::Sampler pointSampler_;
  gpu::DescriptorSet shadeSet_, set_;
  gpu::Pipeline raster_;
  KindsPipeline shade_;
  KindsPipeline blended_;       // the forward pass of BLEND draws
  gpu::Pipeline depthResolve_;  // visibility-compute with BLEND draws: its depth for that pass
};

}  // namespace

std::unique_ptr<LightingTechnique> createVisibilityBufferTechnique(bool computeRaster) {
  return std::make_unique<VisibilityTechnique>(computeRaster);
}
TechniqueInfo describeVisibility() {
  return {.name = "visibility",
          .description = "visibility buffer (triangle ids only in raster), then tiled culling and all "
                         "attribute fetch, texturing and lighting in compute",
          .culled = true,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return createVisibilityBufferTechnique(false);
          }};
}

}  // namespace unilight::techniques
