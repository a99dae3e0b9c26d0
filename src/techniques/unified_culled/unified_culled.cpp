// unified-culled — the classic optimization of the single-pass loop: per-object light lists on
// the CPU. Each draw chunk keeps only the lights whose range sphere touches its bounding box;
// the lists are uploaded every frame and the fragment shader loops over its draw's list.
#include <cstring>

#include "core/culling_reference.h"
#include "core/parallel.h"
#include "embedded_shaders.h"
#include "techniques/scene_pass.h"

namespace unilight::techniques {
namespace {

constexpr VkBufferUsageFlags kStorage = VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT;

class UnifiedCulledTechnique final : public LightingTechnique {
 public:
  void create(RenderContext& ctx) override {
    // Its own set: the per-chunk lists (written once the first frame has made them).
    const gpu::DescriptorBinding lists[] = {
        {UL_BINDING_LIGHT_INDICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, 1, VK_SHADER_STAGE_FRAGMENT_BIT}};
    set_ = gpu::DescriptorSet(*ctx.device, lists);
    ctx.techniqueSet = &set_;
    pipeline_ = makeLitScenePipeline(ctx, shaders::surface_vert, shaders::unified_culled_frag,
                                     {{UL_SPEC_COUNT_LIGHTS, ctx.countLights()}}, {ctx.hdrFormat}, true,
                                     VK_COMPARE_OP_GREATER);
    blended_ = makeLitBlendedPipeline(ctx, shaders::surface_vert, shaders::unified_culled_frag,
                                      {{UL_SPEC_COUNT_LIGHTS, ctx.countLights()}});
  }

  // Host work: test every light against every chunk's box, in light order.
  void prepare(RenderContext& ctx) override {
    const auto& draws = ctx.scene->draws;
    // The host's positions, the GPU's formula and float angles: only sin and cos differ between
    // the two (about 1e-7 of the motion's amplitude on lavapipe and NVIDIA; Vulkan allows 2^-11),
    // so spheres are grown by 1e-5 (relative and in metres) to keep every light the GPU's position
    // may need; a light kept beyond its range adds nothing (the shader's cut-off).
    const glm::vec4* positions = ctx.hostLightPositions();
    drawLights_.resize(draws.size());
    perDraw_.resize(draws.size());
    core::parallelFor(draws.size(), 1, [&](size_t begin, size_t end) {
      for (size_t d = begin; d < end; ++d) {
        perDraw_[d].clear();
        for (uint32_t i = 0; i < ctx.lightCount; ++i) {
          const glm::vec4& pr = positions[i];
          if (core::sphereTouchesBox(glm::vec3(pr), pr.w * (1.0f + 1e-5f) + 1e-5f, draws[d].bounds)) perDraw_[d].push_back(i);
        }
      }
    });
    lists_.clear();
    for (size_t d = 0; d < draws.size(); ++d) {
      drawLights_[d] = glm::uvec2(uint32_t(lists_.size()), uint32_t(perDraw_[d].size()));
      lists_.insert(lists_.end(), perDraw_[d].begin(), perDraw_[d].end());
    }
    if (lists_.empty()) lists_.push_back(0);
    size_t bytes = lists_.size() * sizeof(uint32_t);
    if (!staging_ || staging_.size() < bytes) {
      size_t capacity = std::max<size_t>(bytes * 3 / 2, 4096);
      gpu::growBuffer(*ctx.device, staging_, capacity, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, gpu::MemoryUse::Upload,
                      "per-chunk light lists staging");
      gpu::growBuffer(*ctx.device, lists_gpu_, capacity, kStorage, gpu::MemoryUse::DeviceLocal,
                      "per-chunk light lists");
      set_.writeBuffer(UL_BINDING_LIGHT_INDICES, VK_DESCRIPTOR_TYPE_STORAGE_BUFFER, lists_gpu_.handle());
    }
    std::memcpy(staging_.mapped(), lists_.data(), bytes);
    uploadBytes_ = bytes;
  }

  void record(RenderContext& ctx, gpu::FrameRecorder& recorder) override {
    VkCommandBuffer cmd = recorder.beginPass("cull");  // the CPU's lists, uploaded
    VkBufferCopy region{0, 0, uploadBytes_};
    vkCmdCopyBuffer(cmd, staging_.handle(), lists_gpu_.handle(), 1, &region);

    drawForwardPass(recorder.beginPass("raster+lighting"), ctx, pipeline_, blended_, true, drawLights_);
  }

  bool finishFrame(RenderContext&, FrameStats& stats) override {
    stats.listEntries = lists_.size();
    return false;
  }

  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const override {
    return {{"per-chunk light lists (device + staging)", lists_gpu_.size() + staging_.size()}};
  }

 private:
  gpu::DescriptorSet set_;
  KindsPipeline pipeline_, blended_;  // opaque and MASK draws; BLEND ones, back to front
  std::vector<uint32_t> lists_;
  std::vector<std::vector<uint32_t>> perDraw_;
  std::vector<glm::uvec2> drawLights_;
  gpu::Buffer staging_, lists_gpu_;
  size_t uploadBytes_ = 0;
};

}  // namespace

TechniqueInfo describeUnifiedCulled() {
  return {.name = "unified-culled",
          .description = "the unified loop over per-object light lists culled on the CPU against each "
                         "draw's bounds",
          .culled = true,
          .create = []() -> std::unique_ptr<LightingTechnique> {
            return std::make_unique<UnifiedCulledTechnique>();
          }};
}

}  // namespace unilight::techniques
