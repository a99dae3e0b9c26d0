// The one interface every lighting technique implements, and the context it records into.
// A technique reads top to bottom as the story of one frame: what it uploads, what it culls,
// what it draws. The renderer (renderer.cpp) owns what all techniques share: the scene on the
// GPU, the lights buffer and its per-frame upload, the HDR target, the depth buffer, the resolve
// pass and the timing.
#pragma once

#include <memory>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "gpu/device.h"
#include "gpu/frame_timer.h"
#include "gpu/pipeline.h"
#include "gpu/resources.h"
#include "shared_types.h"
#include "unilight/error.h"
#include "unilight/renderer.h"

namespace unilight::techniques {

namespace gs = unilight::gpu_shared;

// Shared GPU state, filled by the renderer before the technique records.
struct RenderContext {
  gpu::Device* device = nullptr;
  const Scene* scene = nullptr;
  RendererOptions options;
  uint64_t initialListCapacity = 0;  // tests (testing.h): light-list and compute-raster capacity; 0 = automatic

  // Scene
  gpu::Buffer* vertices = nullptr;
  gpu::Buffer* lightPositions = nullptr;  // vec4 per light: world position + range, this frame's
  gpu::Buffer* indices = nullptr;
  const std::vector<gpu::Image>* textures = nullptr;  // the scene's textures, in its order
  VkSampler materialSampler = VK_NULL_HANDLE;

  // Targets: lit result (RGBA16F, colour attachment + storage + sampled) and reverse-Z depth.
  gpu::Image* hdr = nullptr;
  gpu::Image* depth = nullptr;
  VkFormat hdrFormat = VK_FORMAT_R16G16B16A16_SFLOAT;
  VkFormat depthFormat = VK_FORMAT_D32_SFLOAT;

  // Set 0, the renderer's frame set: frame uniforms, lights, light params, materials, light counts.
  gpu::DescriptorSet* frameSet = nullptr;
  // Set 1, one per material: its base-colour and normal textures.
  const std::vector<gpu::DescriptorSet>* materialSets = nullptr;
  // Set 2, the technique's own set (UL_TECHNIQUE_SET): created and written by the technique, which
  // points this at it in create() before it makes pipelines; null for techniques without one.
  gpu::DescriptorSet* techniqueSet = nullptr;
  // The set layouts of a pipeline: {frame, set 1 (default: material), technique's if any}.
  std::vector<VkDescriptorSetLayout> setLayouts(VkDescriptorSetLayout set1 = VK_NULL_HANDLE) const {
    std::vector<VkDescriptorSetLayout> layouts = {frameSet->layout(),
                                                  set1 ? set1 : (*materialSets)[0].layout()};
    if (techniqueSet) layouts.push_back(techniqueSet->layout());
    return layouts;
  }
  std::vector<VkDescriptorSetLayout> rasterSetLayouts() const { return setLayouts(); }
  // Binds the frame set (0) and the technique's set (2) for a pipeline of setLayouts().
  void bindFrameSets(VkCommandBuffer cmd, VkPipelineBindPoint point, VkPipelineLayout layout) const {
    VkDescriptorSet frame = frameSet->set();
    vkCmdBindDescriptorSets(cmd, point, layout, UL_FRAME_SET, 1, &frame, 0, nullptr);
    if (techniqueSet) {
      VkDescriptorSet own = techniqueSet->set();
      vkCmdBindDescriptorSets(cmd, point, layout, UL_TECHNIQUE_SET, 1, &own, 0, nullptr);
    }
  }
  gpu::Buffer* lightCountBuffer = nullptr;  // uint per pixel, light-count view

  // This frame
  gs::FrameUniforms frame{};
  glm::mat4 clipFromView{1.0f};  // host only: the culler's projection (no shader reads it)
  const glm::vec4* framePositions = nullptr;  // animated light positions + ranges, as uploaded
  uint32_t lightCount = 0;
  uint32_t countLights() const { return options.view == ViewMode::LightCount ? 1u : 0u; }
  // Times the work recorded into cmd since its pass began or the last mark (FrameRecorder::mark).
  gpu::FrameRecorder* recorder = nullptr;
  void mark(VkCommandBuffer cmd, const char* name) const {
    if (recorder) recorder->mark(cmd, name);
  }
  VkExtent2D extent() const { return {options.width, options.height}; }
};

// What the renderer asks of a technique.
class LightingTechnique {
 public:
  virtual ~LightingTechnique() = default;

  // Creates pipelines and per-resolution resources; called once.
  virtual void create(RenderContext& ctx) = 0;
  // Host work before the GPU frame (per-object culling on the CPU, list uploads). Timed as CPU.
  virtual void prepare(RenderContext&) {}
  // Records the technique's passes (after the renderer's upload pass).
  virtual void record(RenderContext& ctx, gpu::FrameRecorder& recorder) = 0;
  // After the frame completed: returns true if the frame must run again (light lists grew).
  virtual bool finishFrame(RenderContext&, FrameStats&) { return false; }
  // Device memory this technique holds, by use.
  virtual std::vector<std::pair<std::string, uint64_t>> memoryUsage() const { return {}; }
  // Brute-force techniques evaluate every light at every pixel (or vertex): the renderer refuses
  // frames whose work would run for tens of seconds and risk a device loss.
  virtual bool evaluatesAllLights() const { return false; }
  // Techniques that cull on the GPU: their culler (tests read its lists back).
  virtual const class TechniqueCuller* culler() const { return nullptr; }
  // Techniques that rasterize in compute: their 64-bit visibility buffer (y: depth bits), which
  // holds the frame's depth instead of the depth image.
  virtual const gpu::Buffer* visibilityBuffer() const { return nullptr; }
};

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

struct TechniqueInfo {
  unilight::Technique id;
  std::string name;
  std::string description;
  bool culled;
  std::unique_ptr<LightingTechnique> (*create)();
};

// name -> factory, shared by the CLI, the bench and the tests.
const std::vector<TechniqueInfo>& registry();
const TechniqueInfo* findTechnique(unilight::Technique id);

// Helpers shared by the raster techniques.
void setViewportAndScissor(VkCommandBuffer cmd, VkExtent2D extent);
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

}  // namespace unilight::techniques
