// name -> factory for every technique; the CLI, the bench and the tests all read this list.
#include <algorithm>
#include <optional>
#include <span>
#include <string_view>

#include "techniques/technique.h"
#include "unilight/technique.h"

namespace unilight::techniques {

std::unique_ptr<LightingTechnique> createVertexTechnique();
std::unique_ptr<LightingTechnique> createNormalMapTechnique();
std::unique_ptr<LightingTechnique> createUnifiedTechnique();
std::unique_ptr<LightingTechnique> createUnifiedCulledTechnique();
std::unique_ptr<LightingTechnique> createTiledTechnique();
std::unique_ptr<LightingTechnique> createClusteredTechnique();
std::unique_ptr<LightingTechnique> createDeferredTechnique();
std::unique_ptr<LightingTechnique> createVisibilityTechnique();
std::unique_ptr<LightingTechnique> createVisibilityComputeTechnique();

const std::vector<TechniqueInfo>& registry() {
  using T = unilight::Technique;
  static const std::vector<TechniqueInfo> kTechniques = {
      {T::Vertex, "vertex", "per-vertex lighting: the vertex shader loops over all lights", false,
       createVertexTechnique},
      {T::Normalmap, "normalmap",
       "tangent-space normal mapping, K lights a pass in interpolators, ceil(N/K) additive passes", false,
       createNormalMapTechnique},
      {T::Unified, "unified", "the article's unified per-pixel loop over every light in one pass (brute force)",
       false, createUnifiedTechnique},
      {T::UnifiedCulled, "unified-culled",
       "the unified loop over per-object light lists culled on the CPU against each draw's bounds", true,
       createUnifiedCulledTechnique},
      {T::Tiled, "tiled",
       "Forward+: depth pre-pass, lights culled per 16x16 tile (depth bounds, 2.5D mask) in compute", true,
       createTiledTechnique},
      {T::Clustered, "clustered",
       "lights culled per 32x32 tile x 24 exponential depth slices in compute; no depth pre-pass", true,
       createClusteredTechnique},
      {T::Deferred, "deferred",
       "G-buffer raster, then tiled culling and all lighting in compute (the fast path where "
       "fragment units are scarce)",
       true, createDeferredTechnique},
      {T::Visibility, "visibility",
       "visibility buffer (triangle ids only in raster), then tiled culling and all attribute "
       "fetch, texturing and lighting in compute",
       true, createVisibilityTechnique},
      {T::VisibilityCompute, "visibility-compute",
       "visibility, with the raster in compute too (exact integer edge functions, 64-bit "
       "atomics): no pass on the graphics units",
       true, createVisibilityComputeTechnique},
  };
  return kTechniques;
}

const TechniqueInfo* findTechnique(unilight::Technique id) {
  const auto& r = registry();
  auto it = std::find_if(r.begin(), r.end(), [&](const TechniqueInfo& t) { return t.id == id; });
  return it == r.end() ? nullptr : &*it;
}

void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent) {
  VkViewport vp{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

void bindSceneGeometry(VkCommandBuffer cmd, const RenderContext& ctx) {
  VkBuffer vb = ctx.vertices->handle();
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
  vkCmdBindIndexBuffer(cmd, ctx.indices->handle(), 0, VK_INDEX_TYPE_UINT32);
}

void drawSceneChunks(VkCommandBuffer cmd, const RenderContext& ctx, VkPipelineLayout layout,
                     gs::DrawConstants base, std::span<const glm::uvec2> perDrawLights) {
  uint32_t boundMaterial = UINT32_MAX;
  for (size_t i = 0; i < ctx.scene->draws.size(); ++i) {
    const DrawChunk& d = ctx.scene->draws[i];
    if (d.material != boundMaterial) {
      VkDescriptorSet set = (*ctx.materialSets)[d.material].set();
      vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, layout, UL_MATERIAL_SET, 1, &set, 0, nullptr);
      boundMaterial = d.material;
    }
    gs::DrawConstants pc = base;
    pc.materialIndex = d.material;
    pc.firstTriangle = d.firstIndex / 3;
    if (!perDrawLights.empty()) {
      pc.firstLight = perDrawLights[i].x;
      pc.lightCount = perDrawLights[i].y;
    }
    vkCmdPushConstants(cmd, layout, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT, 0,
                       sizeof(pc), &pc);
    vkCmdDrawIndexed(cmd, d.indexCount, 1, d.firstIndex, 0, 0);
  }
}

void beginHdrRendering(VkCommandBuffer cmd, const RenderContext& ctx, bool clearColor,
                       bool clearDepth, bool withColor) {
  VkImageView hdr = ctx.hdr->view();
  beginRendering(cmd, ctx, withColor ? std::span<const VkImageView>(&hdr, 1) : std::span<const VkImageView>(),
                 clearColor, clearDepth);
}

void beginRendering(VkCommandBuffer cmd, const RenderContext& ctx, std::span<const VkImageView> colors,
                    bool clear, bool clearDepth) {
  std::vector<VkRenderingAttachmentInfo> colorInfos;
  for (VkImageView view : colors) {
    VkRenderingAttachmentInfo color{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
    color.imageView = view;
    color.imageLayout = VK_IMAGE_LAYOUT_GENERAL;
    color.loadOp = clear ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
    color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
    color.clearValue.color = {{0.0f, 0.0f, 0.0f, 1.0f}};
    colorInfos.push_back(color);
  }
  VkRenderingAttachmentInfo depth{VK_STRUCTURE_TYPE_RENDERING_ATTACHMENT_INFO};
  depth.imageView = ctx.depth->view();
  depth.imageLayout = VK_IMAGE_LAYOUT_GENERAL;
  depth.loadOp = clearDepth ? VK_ATTACHMENT_LOAD_OP_CLEAR : VK_ATTACHMENT_LOAD_OP_LOAD;
  depth.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  depth.clearValue.depthStencil = {0.0f, 0};  // reverse-Z: far is 0
  VkRenderingInfo ri{VK_STRUCTURE_TYPE_RENDERING_INFO};
  ri.renderArea = {{0, 0}, ctx.extent()};
  ri.layerCount = 1;
  ri.colorAttachmentCount = uint32_t(colorInfos.size());
  ri.pColorAttachments = colorInfos.data();
  ri.pDepthAttachment = &depth;
  vkCmdBeginRendering(cmd, &ri);
  setViewportAndScissor(cmd, ctx.extent());
}

void drawScenePass(VkCommandBuffer cmd, const RenderContext& ctx, const gpu::Pipeline& p, bool clear,
                   bool clearDepth, bool withColor, std::span<const VkImageView> targets,
                   std::span<const glm::uvec2> perDrawLights) {
  if (targets.empty()) beginHdrRendering(cmd, ctx, clear, clearDepth, withColor);
  else beginRendering(cmd, ctx, targets, clear, clearDepth);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.handle());
  ctx.bindFrameSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout());
  bindSceneGeometry(cmd, ctx);
  drawSceneChunks(cmd, ctx, p.layout(), {}, perDrawLights);
  vkCmdEndRendering(cmd);
}

void SinglePassTechnique::create(RenderContext& ctx) {
  pipeline_ = makeScenePipeline(ctx, vertexShader_, fragmentShader_, {}, {ctx.hdrFormat}, true, VK_COMPARE_OP_GREATER);
}

void SinglePassTechnique::record(RenderContext& ctx, gpu::FrameRecorder& recorder) {
  // One pass: raster and lighting are the same draw.
  drawScenePass(recorder.beginPass("raster+lighting"), ctx, pipeline_, true, true);
}

gpu::Pipeline makeScenePipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                std::span<const uint32_t> fragmentShader,
                                std::vector<gpu::SpecializationValue> specialization,
                                std::vector<VkFormat> colorFormats, bool depthWrite,
                                VkCompareOp depthCompare, bool additiveBlend) {
  gpu::GraphicsPipelineDesc desc;
  desc.vertexShader = vertexShader;
  desc.fragmentShader = fragmentShader;
  desc.specialization = std::move(specialization);
  desc.colorFormats = std::move(colorFormats);
  desc.depthFormat = ctx.depthFormat;
  desc.depthWrite = depthWrite;
  desc.depthCompare = depthCompare;
  desc.additiveBlend = additiveBlend;
  const auto sets = ctx.rasterSetLayouts();
  return gpu::Pipeline(*ctx.device, desc, sets, sizeof(gs::DrawConstants));
}

}  // namespace unilight::techniques

namespace unilight {

std::string_view techniqueName(Technique technique) {
  if (technique == Technique::Auto) return "auto";
  const auto* t = techniques::findTechnique(technique);
  return t ? std::string_view(t->name) : std::string_view("unknown");
}

std::optional<Technique> parseTechnique(std::string_view name) {
  if (name == "auto") return Technique::Auto;
  for (const auto& t : techniques::registry())
    if (t.name == name) return t.id;
  return std::nullopt;
}

std::span<const Technique> allTechniques() {
  static const std::vector<Technique> kAll = [] {
    std::vector<Technique> all;
    for (const auto& t : techniques::registry()) all.push_back(t.id);
    return all;
  }();
  return kAll;
}

std::string_view techniqueDescription(Technique technique) {
  if (technique == Technique::Auto) return "the fastest technique measured on this kind of device";
  const auto* t = techniques::findTechnique(technique);
  return t ? std::string_view(t->description) : std::string_view();
}

bool techniqueIsCulled(Technique technique) {
  const auto* t = techniques::findTechnique(technique);
  return t && t->culled;
}

}  // namespace unilight
