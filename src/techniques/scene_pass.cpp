// The raster techniques' shared scene passes (scene_pass.h).
#include "techniques/scene_pass.h"

#include <algorithm>

namespace unilight::techniques {

void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent) {
  VkViewport vp{0.0f, 0.0f, float(extent.width), float(extent.height), 0.0f, 1.0f};
  VkRect2D scissor{{0, 0}, extent};
  vkCmdSetViewport(cmd, 0, 1, &vp);
  vkCmdSetScissor(cmd, 0, 1, &scissor);
}

bool sceneHasAlphaMask(const Scene& scene) {
  return std::any_of(scene.materials.begin(), scene.materials.end(),
                     [](const Material& m) { return m.alphaMode == AlphaMode::Mask; });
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
      // glTF: a single-sided material's back faces are not drawn; a double-sided one's are lit
      // with the normal reversed (surface_fragment.glsl).
      const bool doubleSided = ctx.scene->materials[d.material].doubleSided;
      vkCmdSetCullMode(cmd, doubleSided ? VK_CULL_MODE_NONE : VK_CULL_MODE_BACK_BIT);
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
