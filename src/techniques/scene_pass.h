// The scene passes shared by the raster techniques: pipelines of the scene's vertex layout with
// the context's set layouts, dynamic rendering into the HDR target or a technique's own targets,
// and one draw per scene chunk with its material's set. And the brute-force technique that is
// nothing but one such pass (vertex, unified).
#pragma once

#include <span>
#include <vector>

#include "techniques/technique.h"

namespace unilight::techniques {

void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent);
// Whether any material is alphaMode MASK (passes that lay down depth only then alpha-test).
bool sceneHasAlphaMask(const Scene& scene);
void bindSceneGeometry(VkCommandBuffer cmd, const RenderContext& ctx);
// Draws every chunk of the scene: its material's set bound and its index in the push constants.
// perDrawLights, if given, holds each draw's (first light, light count) for the push constants.
void drawSceneChunks(VkCommandBuffer cmd, const RenderContext& ctx, VkPipelineLayout layout,
                     gs::DrawConstants base, std::span<const glm::uvec2> perDrawLights = {});
// Begins dynamic rendering into the given colour targets (GENERAL layout) and the depth buffer.
void beginRendering(VkCommandBuffer cmd, const RenderContext& ctx, std::span<const VkImageView> colors,
                    bool clear, bool clearDepth);
// One raster pass over the whole scene with pipeline p into the given targets (empty: the HDR
// target, or depth only when withColor is false): begin rendering, bind, draw every chunk, end.
void drawScenePass(VkCommandBuffer cmd, const RenderContext& ctx, const gpu::Pipeline& p, bool clear,
                   bool clearDepth, bool withColor = true, std::span<const VkImageView> targets = {},
                   std::span<const glm::uvec2> perDrawLights = {});
// A graphics pipeline of the scene's vertex layout with the raster set layouts.
gpu::Pipeline makeScenePipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                std::span<const uint32_t> fragmentShader,
                                std::vector<gpu::SpecializationValue> specialization,
                                std::vector<VkFormat> colorFormats, bool depthWrite,
                                VkCompareOp depthCompare, bool additiveBlend = false);
// Begins dynamic rendering into the HDR target (cleared or loaded) with the depth buffer.
void beginHdrRendering(VkCommandBuffer cmd, const RenderContext& ctx, bool clearColor,
                       bool clearDepth, bool withColor = true);


// A brute-force technique of one forward pass whose shaders do all the lighting (vertex, unified):
// the two differ only in their shaders.
class SinglePassTechnique final : public LightingTechnique {
 public:
  SinglePassTechnique(std::span<const uint32_t> vertexShader, std::span<const uint32_t> fragmentShader)
      : vertexShader_(vertexShader), fragmentShader_(fragmentShader) {}
  void create(RenderContext& ctx) override;
  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override;
  bool evaluatesAllLights() const override { return true; }

 private:
  std::span<const uint32_t> vertexShader_, fragmentShader_;
  gpu::Pipeline pipeline_;
};

}  // namespace unilight::techniques
