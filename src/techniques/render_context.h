// The render context: the GPU state the renderer shares with the technique it runs, filled
// before the technique's create(), and this frame's uniforms and lights. The renderer
// (renderer.cpp) owns all of it but the technique's own set, which the technique points it at.
#pragma once

#include <functional>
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
  int32_t shadeLanes = -1;           // tests (testing.h): tile light loop path; -1 = the device's pick
  int32_t subgroupSkip = -1;         // tests (testing.h): the tile light loop's subgroup skip; -1 = the device's pick
  int32_t cullGroup = -1;            // tests (testing.h): culling workgroup size; -1 = the device's pick
  int32_t unrollLights = -1;         // tests (testing.h): unified's unrolled loop at small counts; -1 = the device's pick
  uint32_t cullScratchEntries = 0;   // tests (testing.h): fine culling's scratch a list; 0 = automatic
  int32_t cullBlock = -1;            // tests (testing.h): fine culling's block of lists; -1 = the device's pick
  int32_t cullCellTest = -1;         // tests (testing.h): fine culling's test of the cells' rectangle; -1 = the device's pick
  int32_t cullBitmask = -1;          // tests (testing.h): fine culling's lists from bitmasks; -1 = the device's pick
  int32_t cullCoarseBitmask = -1;    // tests (testing.h): coarse culling's lists from bitmasks; -1 = the device's pick

  // Scene
  gpu::Buffer* vertices = nullptr;
  // vec4 per light: world position + range at the frame's time, written on the GPU from
  // lightMotion: by the culler's sphere pass for culled techniques (TechniqueCuller), by GpuLights'
  // animation pass in the upload pass for the others. Read it only after that.
  gpu::Buffer* lightPositions = nullptr;
  gpu::Buffer* lightMotion = nullptr;  // GpuLightMotion per light, uploaded where the set changed
  gpu::Buffer* lightParams = nullptr;  // GpuLightParams per light (the frame set's LIGHT_PARAMS)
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
  // The materials buffer's entries (UL_BINDING_MATERIALS), which the raster passes' draws push
  // (DrawConstants.material).
  const std::vector<gs::GpuMaterial>* gpuMaterials = nullptr;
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
  uint32_t lightCount = 0;
  uint32_t lightKinds = UL_LIGHT_KINDS_ALL;  // UL_LIGHT_KINDS_* of this frame's lights (UL_SPEC_LIGHT_KINDS)
  gs::LightAnimationConstants lightAnimation{};  // the frame's time and light count, for the culler
  // The frame's light positions + ranges computed on the host with the GPU's formula, for a
  // technique that culls on the CPU (computed on the first call of a frame).
  std::function<const glm::vec4*()> hostLightPositions;
  uint32_t countLights() const { return options.view == ViewMode::LightCount ? 1u : 0u; }
  // The UL_SPEC_SPECULAR value of the renderer's shading (resolved, never Auto): fixed for every
  // lighting pipeline (lighting.glsl's shadingModel()).
  uint32_t shadingSpecialization() const {
    return options.shading == Shading::Pbr ? 3u : options.shading == Shading::BlinnPhong ? 1u : 0u;
  }
  // Times the work recorded into cmd since its pass began or the last mark (FrameRecorder::mark).
  gpu::FrameRecorder* recorder = nullptr;
  void mark(VkCommandBuffer cmd, const char* name) const {
    if (recorder) recorder->mark(cmd, name);
  }
  VkExtent2D extent() const { return {options.width, options.height}; }
};

}  // namespace unilight::techniques
