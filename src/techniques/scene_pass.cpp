// The raster techniques' shared scene passes (scene_pass.h).
#include "techniques/scene_pass.h"

#include <algorithm>
#include <cassert>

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

namespace {

// Whether texture `index` is a 1x1 texture of the texel the shaders take for its slot's default
// (material.glsl's kDefaultTexel, or kDefaultNormalTexel for the normal map, a linear texture).
bool isDefaultTexel(const Scene& scene, uint32_t index, uint32_t binding) {
  if (index >= scene.textures.size()) return false;
  const Texture& t = scene.textures[index];
  if (t.width != 1 || t.height != 1 || t.mips.empty() || t.mips[0].size() < 4) return false;
  const std::vector<uint8_t>& texel = t.mips[0];
  if (binding == UL_MATERIAL_BINDING_NORMAL) return !t.srgb && texel[0] == 128 && texel[1] == 128 && texel[2] == 255;
  return texel[0] == 255 && texel[1] == 255 && texel[2] == 255 && texel[3] == 255;
}

}  // namespace

uint32_t sceneMaterialTextures(const Scene& scene) {
  uint32_t sampled = 0;
  for (const Material& m : scene.materials) {
    const std::pair<uint32_t, uint32_t> slots[] = {{m.baseColorTexture, UL_MATERIAL_BINDING_BASE_COLOR},
                                                   {m.normalTexture, UL_MATERIAL_BINDING_NORMAL},
                                                   {m.metallicRoughnessTexture, UL_MATERIAL_BINDING_METALLIC_ROUGHNESS},
                                                   {m.occlusionTexture, UL_MATERIAL_BINDING_OCCLUSION},
                                                   {m.emissiveTexture, UL_MATERIAL_BINDING_EMISSIVE}};
    for (auto [texture, binding] : slots)
      if (!isDefaultTexel(scene, texture, binding)) sampled |= 1u << binding;
  }
  return sampled;
}

gpu::SpecializationValue materialTexturesSpecialization(const Scene& scene) {
  return {UL_SPEC_MATERIAL_TEXTURES, sceneMaterialTextures(scene)};
}

gpu::SpecializationValue alphaMaskSpecialization(const Scene& scene) {
  return {UL_SPEC_ALPHA_MASK, sceneHasAlphaMask(scene) ? 1u : 0u};
}

namespace {

bool isBlended(const Scene& scene, const DrawChunk& d) {
  return scene.materials[d.material].alphaMode == AlphaMode::Blend;
}

// The renderer's scene holds its BLEND draws last (renderer.cpp's inDrawOrder): the first of them.
uint32_t firstBlendedDraw(const Scene& scene) {
  const auto firstBlended = std::find_if(scene.draws.begin(), scene.draws.end(),
                                         [&](const DrawChunk& d) { return isBlended(scene, d); });
  assert(std::all_of(firstBlended, scene.draws.end(), [&](const DrawChunk& d) { return isBlended(scene, d); }));
  return uint32_t(firstBlended - scene.draws.begin());
}

}  // namespace

bool sceneHasAlphaBlend(const Scene& scene) {
  return std::any_of(scene.draws.begin(), scene.draws.end(), [&](const DrawChunk& d) { return isBlended(scene, d); });
}

void bindSceneGeometry(VkCommandBuffer cmd, const RenderContext& ctx) {
  VkBuffer vb = ctx.vertices->handle();
  VkDeviceSize offset = 0;
  vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
  vkCmdBindIndexBuffer(cmd, ctx.indices->handle(), 0, VK_INDEX_TYPE_UINT32);
}

std::vector<uint32_t> blendedDrawsBackToFront(const RenderContext& ctx) {
  const Scene& scene = *ctx.scene;
  std::vector<uint32_t> order;
  std::vector<float> viewDepth(scene.draws.size());
  for (uint32_t i = firstBlendedDraw(scene); i < scene.draws.size(); ++i) {
    order.push_back(i);
    viewDepth[i] = -(ctx.frame.viewFromWorld * glm::vec4(scene.draws[i].bounds.center(), 1.0f)).z;
  }
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return viewDepth[a] > viewDepth[b]; });
  return order;
}

std::vector<uint32_t> drawsOf(const RenderContext& ctx, DrawSet set) {
  if (set == DrawSet::Blended) return blendedDrawsBackToFront(ctx);
  const uint32_t end = set == DrawSet::All ? uint32_t(ctx.scene->draws.size()) : firstBlendedDraw(*ctx.scene);
  std::vector<uint32_t> draws(end);
  for (uint32_t i = 0; i < end; ++i) draws[i] = i;
  return draws;
}

void drawSceneChunkList(VkCommandBuffer cmd, const RenderContext& ctx, VkPipelineLayout layout,
                        gs::DrawConstants base, std::span<const uint32_t> draws,
                        std::span<const glm::uvec2> perDrawLights) {
  uint32_t boundMaterial = UINT32_MAX;
  for (uint32_t i : draws) {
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
    pc.material = (*ctx.gpuMaterials)[d.material];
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

void drawSceneChunks(VkCommandBuffer cmd, const RenderContext& ctx, VkPipelineLayout layout,
                     gs::DrawConstants base, std::span<const glm::uvec2> perDrawLights, DrawSet set) {
  drawSceneChunkList(cmd, ctx, layout, base, drawsOf(ctx, set), perDrawLights);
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
                   std::span<const glm::uvec2> perDrawLights, DrawSet set) {
  if (targets.empty()) beginHdrRendering(cmd, ctx, clear, clearDepth, withColor);
  else beginRendering(cmd, ctx, targets, clear, clearDepth);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.handle());
  ctx.bindFrameSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, p.layout());
  bindSceneGeometry(cmd, ctx);
  drawSceneChunks(cmd, ctx, p.layout(), {}, perDrawLights, set);
  vkCmdEndRendering(cmd);
}

namespace {

// The Blended draws back to front with `blended`, inside a rendering scope with the geometry bound.
void drawBlendedDraws(VkCommandBuffer cmd, const RenderContext& ctx, const gpu::Pipeline& blended,
                      std::span<const glm::uvec2> perDrawLights) {
  const std::vector<uint32_t> backToFront = blendedDrawsBackToFront(ctx);
  if (backToFront.empty()) return;
  assert(blended.handle() != VK_NULL_HANDLE);  // made by makeBlendedPipeline for a scene with BLEND draws
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, blended.handle());
  ctx.bindFrameSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, blended.layout());
  drawSceneChunkList(cmd, ctx, blended.layout(), {}, backToFront, perDrawLights);
}

}  // namespace

void drawForwardPass(VkCommandBuffer cmd, const RenderContext& ctx, KindsPipeline& opaque, KindsPipeline& blended,
                     bool clearDepth, std::span<const glm::uvec2> perDrawLights) {
  drawForwardPass(cmd, ctx, opaque.get(ctx.lightKinds), blended.get(ctx.lightKinds), clearDepth, perDrawLights);
}

void drawForwardPass(VkCommandBuffer cmd, const RenderContext& ctx, const gpu::Pipeline& opaque,
                     const gpu::Pipeline& blended, bool clearDepth, std::span<const glm::uvec2> perDrawLights) {
  beginHdrRendering(cmd, ctx, true, clearDepth);
  bindSceneGeometry(cmd, ctx);
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, opaque.handle());
  ctx.bindFrameSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, opaque.layout());
  drawSceneChunks(cmd, ctx, opaque.layout(), {}, perDrawLights, DrawSet::Opaque);
  drawBlendedDraws(cmd, ctx, blended, perDrawLights);
  vkCmdEndRendering(cmd);
}

void drawBlendedPass(VkCommandBuffer cmd, const RenderContext& ctx, const gpu::Pipeline& blended) {
  if (!sceneHasAlphaBlend(*ctx.scene)) return;
  beginHdrRendering(cmd, ctx, false, false);
  bindSceneGeometry(cmd, ctx);
  drawBlendedDraws(cmd, ctx, blended, {});
  vkCmdEndRendering(cmd);
}

void SinglePassTechnique::create(RenderContext& ctx) {
  pipeline_ = makeLitScenePipeline(ctx, vertexShader_, fragmentShader_, {}, {ctx.hdrFormat}, true, VK_COMPARE_OP_GREATER);
  blended_ = makeLitBlendedPipeline(ctx, vertexShader_, fragmentShader_, {});
}

void SinglePassTechnique::record(RenderContext& ctx, gpu::FrameRecorder& recorder) {
  // One pass: raster and lighting are the same draw.
  drawForwardPass(recorder.beginPass("raster+lighting"), ctx, pipeline_, blended_, true);
}

gpu::Pipeline makeScenePipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                std::span<const uint32_t> fragmentShader,
                                std::vector<gpu::SpecializationValue> specialization,
                                std::vector<VkFormat> colorFormats, bool depthWrite,
                                VkCompareOp depthCompare, gpu::Blend blend) {
  gpu::GraphicsPipelineDesc desc;
  desc.vertexShader = vertexShader;
  desc.fragmentShader = fragmentShader;
  desc.specialization = std::move(specialization);
  desc.specialization.push_back(alphaMaskSpecialization(*ctx.scene));
  desc.specialization.push_back(materialTexturesSpecialization(*ctx.scene));
  desc.colorFormats = std::move(colorFormats);
  desc.depthFormat = ctx.depthFormat;
  desc.depthWrite = depthWrite;
  desc.depthCompare = depthCompare;
  desc.blend = blend;
  const auto sets = ctx.rasterSetLayouts();
  return gpu::Pipeline(*ctx.device, desc, sets, sizeof(gs::DrawConstants));
}

gpu::Pipeline makeBlendedPipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                  std::span<const uint32_t> fragmentShader,
                                  std::vector<gpu::SpecializationValue> specialization) {
  if (!sceneHasAlphaBlend(*ctx.scene)) return {};
  return makeScenePipeline(ctx, vertexShader, fragmentShader, std::move(specialization), {ctx.hdrFormat}, false,
                           VK_COMPARE_OP_GREATER, gpu::Blend::Over);
}

KindsPipeline makeLitScenePipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                   std::span<const uint32_t> fragmentShader,
                                   std::vector<gpu::SpecializationValue> specialization,
                                   std::vector<VkFormat> colorFormats, bool depthWrite, VkCompareOp depthCompare) {
  specialization.push_back({UL_SPEC_SPECULAR, ctx.shadingSpecialization()});
  return KindsPipeline(std::move(specialization), [&ctx, vertexShader, fragmentShader, colorFormats, depthWrite,
                                                   depthCompare](std::vector<gpu::SpecializationValue> spec) {
    return makeScenePipeline(ctx, vertexShader, fragmentShader, std::move(spec), colorFormats, depthWrite, depthCompare);
  });
}

KindsPipeline makeLitBlendedPipeline(const RenderContext& ctx, std::span<const uint32_t> vertexShader,
                                     std::span<const uint32_t> fragmentShader,
                                     std::vector<gpu::SpecializationValue> specialization) {
  specialization.push_back({UL_SPEC_SPECULAR, ctx.shadingSpecialization()});
  return KindsPipeline(std::move(specialization),
                       [&ctx, vertexShader, fragmentShader](std::vector<gpu::SpecializationValue> spec) {
                         return makeBlendedPipeline(ctx, vertexShader, fragmentShader, std::move(spec));
                       });
}

}  // namespace unilight::techniques
