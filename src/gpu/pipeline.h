// Shader modules, descriptor sets and pipelines. A technique declares its bindings once as a
// list of DescriptorBinding; the same list creates the layout, the pool and the set.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <span>
#include <vector>

#include <vulkan/vulkan.h>

namespace unilight::gpu {

class Device;

struct DescriptorBinding {
  uint32_t binding;
  VkDescriptorType type;
  uint32_t count;
  VkShaderStageFlags stages;
};

// One descriptor set with its own layout and pool.
class DescriptorSet {
 public:
  DescriptorSet() = default;
  DescriptorSet(Device& device, std::span<const DescriptorBinding> bindings);
  ~DescriptorSet();
  DescriptorSet(DescriptorSet&& o) noexcept { *this = std::move(o); }
  DescriptorSet& operator=(DescriptorSet&& o) noexcept;

  VkDescriptorSetLayout layout() const { return layout_; }
  VkDescriptorSet set() const { return set_; }

  void writeBuffer(uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                   VkDeviceSize offset = 0, VkDeviceSize range = VK_WHOLE_SIZE);
  void writeImage(uint32_t binding, VkDescriptorType type, VkImageView view, VkSampler sampler,
                  VkImageLayout layout, uint32_t arrayElement = 0);

 private:
  void reset();
  VkDevice device_ = VK_NULL_HANDLE;
  VkDescriptorSetLayout layout_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  VkDescriptorSet set_ = VK_NULL_HANDLE;
};

struct SpecializationValue {
  uint32_t id;
  uint32_t value;
};

// How a graphics pipeline's fragments combine with its colour targets.
enum class Blend {
  None,        // the fragment replaces the target
  Add,         // target += fragment, alpha too (additive light passes)
  Over,        // Porter-Duff "over" of a straight-alpha fragment: rgb = a * rgb + (1 - a) * target
  AddCovered,  // rgb += a * rgb, target alpha kept: a later additive pass of an "over" surface
};

struct GraphicsPipelineDesc {
  std::span<const uint32_t> vertexShader;
  std::span<const uint32_t> fragmentShader;  // empty: depth-only
  std::vector<SpecializationValue> specialization;
  std::vector<VkFormat> colorFormats;
  VkFormat depthFormat = VK_FORMAT_UNDEFINED;
  bool depthWrite = true;
  VkCompareOp depthCompare = VK_COMPARE_OP_GREATER;  // reverse-Z
  Blend blend = Blend::None;
  bool vertexInput = true;  // the scene's Vertex layout at binding 0
};

class Pipeline {
 public:
  Pipeline() = default;
  // Graphics
  Pipeline(Device& device, const GraphicsPipelineDesc& desc,
           std::span<const VkDescriptorSetLayout> sets, uint32_t pushConstantBytes);
  // Compute
  Pipeline(Device& device, std::span<const uint32_t> computeShader,
           std::span<const VkDescriptorSetLayout> sets, uint32_t pushConstantBytes,
           const std::vector<SpecializationValue>& specialization = {});
  ~Pipeline();
  Pipeline(Pipeline&& o) noexcept { *this = std::move(o); }
  Pipeline& operator=(Pipeline&& o) noexcept;

  VkPipeline handle() const { return pipeline_; }
  VkPipelineLayout layout() const { return layout_; }
  VkPipelineBindPoint bindPoint() const { return bindPoint_; }

 private:
  void createLayout(std::span<const VkDescriptorSetLayout> sets, uint32_t pushConstantBytes,
                    VkShaderStageFlags pushStages);
  void reset();
  VkDevice device_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  VkPipeline pipeline_ = VK_NULL_HANDLE;
  VkPipelineBindPoint bindPoint_ = VK_PIPELINE_BIND_POINT_GRAPHICS;
};

// A descriptor set and the set index it is bound at.
struct BoundSet {
  uint32_t index;
  VkDescriptorSet set;
};
// Binds compute pipeline p and its sets, pushes pushBytes of push constants (if any) and
// dispatches groups (x, y, z) workgroups.
void dispatchCompute(VkCommandBuffer cmd, const Pipeline& p, std::initializer_list<BoundSet> sets, uint32_t x,
                     uint32_t y, uint32_t z, const void* push = nullptr, uint32_t pushBytes = 0);

}  // namespace unilight::gpu
