// The scene passes shared by the raster techniques: pipelines of the scene's vertex layout with
// the context's set layouts, dynamic rendering into the HDR target or a technique's own targets,
// and one draw per scene chunk with its material's set, opaque draws first and BLEND ones back to
// front. And the brute-force technique that is nothing but one such pass (vertex, unified).
#pragma once

#include <span>
#include <vector>

#include "techniques/kinds_pipeline.h"
#include "techniques/technique.h"

namespace unilight::techniques {

void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent);
// Whether any material is alphaMode MASK (passes that lay down depth only then alpha-test).
bool sceneHasAlphaMask(const Scene& scene);
// The material texture slots (bit UL_MATERIAL_BINDING_k) that some material fills with a texture
// other than the slot's 1x1 default (scene.h): the raster passes sample only those
// (UL_SPEC_MATERIAL_TEXTURES, material.glsl).
uint32_t sceneMaterialTextures(const Scene& scene);
// The scene's UL_SPEC_MATERIAL_TEXTURES (sceneMaterialTextures) and UL_SPEC_ALPHA_MASK (1 where
// some material is alphaMode MASK) values, for every pipeline that samples materials.
gpu::SpecializationValue materialTexturesSpecialization(const Scene& scene);
gpu::SpecializationValue alphaMaskSpecialization(const Scene& scene);
// Whether any draw's material is alphaMode BLEND (the forward techniques then make a blended pipeline).
bool sceneHasAlphaBlend(const Scene& scene);
void bindSceneGeometry(VkCommandBuffer cmd, const RenderContext& ctx);

// Which of the scene's draws a pass draws, by glTF alphaMode. The renderer's scene holds its draws
// opaque, then MASK, then BLEND (renderer.cpp's inDrawOrder). Forward techniques draw Opaque (OPAQUE
// and MASK, in that order) and then Blended: the BLEND draws back to front, blended "over" what is
// drawn, depth tested but not written (glTF 2.0, 3.9.4). Deferred and the visibility techniques
// draw All as opaque surfaces (docs/gltf-loader.md says why).
enum class DrawSet { All, Opaque, Blended };
// The BLEND draws of the context's scene back to front for its frame: by the view depth of each
// draw's bounds centre, farthest first; equal depths keep the scene's order.
std::vector<uint32_t> blendedDrawsBackToFront(const RenderContext& ctx);
// The indices of the draws of one set for the context's frame, in drawing order.
std::vector<uint32_t> drawsOf(const RenderContext& ctx, DrawSet set);

// Draws the given draws of the scene in that order: each one's material set bound, its cull mode
// (doubleSided) set and its index in the push constants. perDrawLights, if given, holds each
// draw's (first light, light count) for the push constants, indexed by draw.
void drawSceneChunkList(VkCommandBuffer cmd, const RenderContext& ctx, VkPipelineLayout layout,
                        gs::DrawConstants base, std::span<const uint32_t> draws,
                        std::span<const glm::uvec2> perDrawLights = {});
// Draws one set of the scene's draws (drawsOf) with drawSceneChunkList.
void drawSceneChunks(VkCommandBuffer cmd, const RenderContext& ctx, VkPipelineLayout layout,
                     gs::DrawConstants base, std::span<const glm::uvec2> perDrawLights = {},
                     DrawSet set = DrawSet::All);
// Begins dynamic rendering into the given colour targets (GENERAL layout) and the depth buffer.
void beginRendering(VkCommandBuffer cmd, const RenderContext& ctx, std::span<const VkImageView> colors,
                    bool clear, bool clearDepth);
// One raster pass over one set of the scene's draws with pipeline p into the given targets
// (empty: the HDR target, or depth only when withColor is false): begin rendering, bind, draw, end.
void drawScenePass(VkCommandBuffer cmd, const RenderContext& ctx, const gpu::Pipeline& p, bool clear,
                   bool clearDepth, bool withColor = true, std::span<const VkImageView> targets = {},
                   std::span<const glm::uvec2> perDrawLights = {}, DrawSet set = DrawSet::All);
// A forward technique's lit pass into the HDR target: the Opaque draws with pipeline `opaque`, then
// the Blended ones back to front with `blended` (a makeBlendedPipeline twin of `opaque`; it may be
// empty when the scene has no BLEND draw), in one rendering scope.
void drawForwardPass(VkCommandBuffer cmd, const RenderContext& ctx, const gpu::Pipeline& opaque,
                     const gpu::Pipeline& blended, bool clearDepth, std::span<const glm::uvec2> perDrawLights = {});
// The same with the pipelines of the frame's light kinds (ctx.lightKinds; makeLit*Pipeline).
void drawForwardPass(VkCommandBuffer cmd, const RenderContext& ctx, KindsPipeline& opaque, KindsPipeline& blended,
                     bool clearDepth, std::span<const glm::uvec2> perDrawLights = {});
// The Blended draws alone, back to front with pipeline `blended`, over the lit HDR target and the
// depth of what is drawn (both loaded): the forward pass of transparents after a technique that
// lights its opaque surfaces in compute (deferred, visibility). Records nothing when the scene has
// no BLEND draw.
void drawBlendedPass(VkCommandBuffer cmd, const RenderContext& ctx, const gpu::Pipeline& blended);
// A graphics pipeline of the scene's vertex layout with the raster set layouts.
gpu::Pipeline makeScenePipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                std::span<const uint32_t> fragmentShader,
                                std::vector<gpu::SpecializationValue> specialization,
                                std::vector<VkFormat> colorFormats, bool depthWrite,
                                VkCompareOp depthCompare, gpu::Blend blend = gpu::Blend::None);
// The pipeline of a forward pass's BLEND draws into the HDR target: "over" blending, depth tested
// in front of (GREATER, reverse-Z) what the opaque draws laid down, never written. An empty
// pipeline when the scene has no BLEND draw.
gpu::Pipeline makeBlendedPipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                  std::span<const uint32_t> fragmentShader,
                                  std::vector<gpu::SpecializationValue> specialization);
// makeScenePipeline and makeBlendedPipeline for passes that evaluate lights: one pipeline per
// set of light kinds (kinds_pipeline.h), got with get(ctx.lightKinds) when recording, with the
// renderer's shading model fixed (UL_SPEC_SPECULAR).
KindsPipeline makeLitScenePipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                   std::span<const uint32_t> fragmentShader,
                                   std::vector<gpu::SpecializationValue> specialization,
                                   std::vector<VkFormat> colorFormats, bool depthWrite, VkCompareOp depthCompare);
KindsPipeline makeLitBlendedPipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                     std::span<const uint32_t> fragmentShader,
                                     std::vector<gpu::SpecializationValue> specialization);
// Begins dynamic rendering into the HDR target (cleared or loaded) with the depth buffer.
void beginHdrRendering(VkCommandBuffer cmd, const RenderContext& ctx, bool clearColor,
                       bool clearDepth, bool withColor = true);


// A brute-force technique of one forward pass whose shaders do all the lighting (vertex, unified):
// the two differ only in their shaders. BLEND draws come last, back to front (drawForwardPass).
class SinglePassTechnique final : public LightingTechnique {
 public:
  SinglePassTechnique(std::span<const uint32_t> vertexShader, std::span<const uint32_t> fragmentShader)
      : vertexShader_(vertexShader), fragmentShader_(fragmentShader) {}
  void create(RenderContext& ctx) override;
  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override;
  bool evaluatesAllLights() const override { return true; }

 private:
  std::span<const uint32_t> vertexShader_, fragmentShader_;
  KindsPipeline pipeline_, blended_;
};

}  // namespace unilight::techniques
