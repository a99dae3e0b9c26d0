#include "gpu/pipeline.h"

#include <cstddef>
#include <cstdio>
#include <map>
#include <optional>
#include <string>

#include <fmt/format.h>

#include "gpu/device.h"
#include "gpu/vk_check.h"
#include "embedded_shaders.h"
#include "unilight/scene.h"

namespace unilight::gpu {
namespace {

class ShaderModule {
 public:
  ShaderModule(VkDevice device, std::span<const uint32_t> code) : device_(device) {
    VkShaderModuleCreateInfo ci{VK_STRUCTURE_TYPE_SHADER_MODULE_CREATE_INFO};
    ci.codeSize = code.size_bytes();
    ci.pCode = code.data();
    vkCheck(vkCreateShaderModule(device, &ci, nullptr, &module_), "vkCreateShaderModule");
  }
  ~ShaderModule() { vkDestroyShaderModule(device_, module_, nullptr); }
  VkShaderModule handle() const { return module_; }

 private:
  VkDevice device_;
  VkShaderModule module_ = VK_NULL_HANDLE;
};

struct Specialization {
  explicit Specialization(const std::vector<SpecializationValue>& values) {
    for (size_t i = 0; i < values.size(); ++i) {
      entries.push_back({values[i].id, uint32_t(i * sizeof(uint32_t)), sizeof(uint32_t)});
      data.push_back(values[i].value);
    }
    info.mapEntryCount = uint32_t(entries.size());
    info.pMapEntries = entries.data();
    info.dataSize = data.size() * sizeof(uint32_t);
    info.pData = data.data();
  }
  std::vector<VkSpecializationMapEntry> entries;
  std::vector<uint32_t> data;
  VkSpecializationInfo info{};
};

// What the driver reports of a pipeline's compiled shaders (Device::pipelineStatistics), one line
// an executable: e.g. NVIDIA's register count, shared memory and spills of each stage.
void printStatistics(VkDevice device, VkPipeline pipeline, std::span<const std::span<const uint32_t>> shaders,
                     const std::vector<SpecializationValue>& specialization) {
  auto properties = reinterpret_cast<PFN_vkGetPipelineExecutablePropertiesKHR>(
      vkGetDeviceProcAddr(device, "vkGetPipelineExecutablePropertiesKHR"));
  auto statistics = reinterpret_cast<PFN_vkGetPipelineExecutableStatisticsKHR>(
      vkGetDeviceProcAddr(device, "vkGetPipelineExecutableStatisticsKHR"));
  if (!properties || !statistics) return;
  std::string name;
  for (std::span<const uint32_t> code : shaders) {
    const char* n = shaders::nameOf(code);
    name += (name.empty() ? "" : "+") + std::string(n ? n : "?");
  }
  std::string spec;
  for (const SpecializationValue& v : specialization) spec += fmt::format(" {}={}", v.id, v.value);
  VkPipelineInfoKHR info{VK_STRUCTURE_TYPE_PIPELINE_INFO_KHR};
  info.pipeline = pipeline;
  uint32_t n = 0;
  properties(device, &info, &n, nullptr);
  std::vector<VkPipelineExecutablePropertiesKHR> execs(n, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_PROPERTIES_KHR});
  properties(device, &info, &n, execs.data());
  for (uint32_t e = 0; e < n; ++e) {
    VkPipelineExecutableInfoKHR ei{VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_INFO_KHR};
    ei.pipeline = pipeline;
    ei.executableIndex = e;
    uint32_t m = 0;
    statistics(device, &ei, &m, nullptr);
    std::vector<VkPipelineExecutableStatisticKHR> stats(m, {VK_STRUCTURE_TYPE_PIPELINE_EXECUTABLE_STATISTIC_KHR});
    statistics(device, &ei, &m, stats.data());
    std::string line = fmt::format("pipeline statistics: {} [spec{}] {} (subgroup {}):", name, spec, execs[e].name,
                                   execs[e].subgroupSize);
    for (const VkPipelineExecutableStatisticKHR& st : stats) {
      line += fmt::format(" {}=", st.name);
      switch (st.format) {
        case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_BOOL32_KHR: line += st.value.b32 ? "true" : "false"; break;
        case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_INT64_KHR: line += std::to_string(st.value.i64); break;
        case VK_PIPELINE_EXECUTABLE_STATISTIC_FORMAT_UINT64_KHR: line += std::to_string(st.value.u64); break;
        default: line += fmt::format("{:g}", st.value.f64); break;
      }
      line += ";";
    }
    std::fprintf(stderr, "%s\n", line.c_str());
  }
}

}  // namespace

DescriptorSet::DescriptorSet(Device& device, std::span<const DescriptorBinding> bindings)
    : device_(device.device()) {
  std::vector<VkDescriptorSetLayoutBinding> lb;
  std::map<VkDescriptorType, uint32_t> counts;
  for (const DescriptorBinding& b : bindings) {
    lb.push_back({b.binding, b.type, b.count, b.stages, nullptr});
    counts[b.type] += b.count;
  }
  VkDescriptorSetLayoutCreateInfo li{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_LAYOUT_CREATE_INFO};
  li.bindingCount = uint32_t(lb.size());
  li.pBindings = lb.data();
  vkCheck(vkCreateDescriptorSetLayout(device_, &li, nullptr, &layout_), "vkCreateDescriptorSetLayout");
  std::vector<VkDescriptorPoolSize> sizes;
  for (auto [type, n] : counts) sizes.push_back({type, n});
  VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pi.maxSets = 1;
  pi.poolSizeCount = uint32_t(sizes.size());
  pi.pPoolSizes = sizes.data();
  vkCheck(vkCreateDescriptorPool(device_, &pi, nullptr, &pool_), "vkCreateDescriptorPool");
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool_;
  ai.descriptorSetCount = 1;
  ai.pSetLayouts = &layout_;
  vkCheck(vkAllocateDescriptorSets(device_, &ai, &set_), "vkAllocateDescriptorSets");
}

DescriptorSet& DescriptorSet::operator=(DescriptorSet&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = o.device_; layout_ = o.layout_; pool_ = o.pool_; set_ = o.set_;
    o.layout_ = VK_NULL_HANDLE; o.pool_ = VK_NULL_HANDLE; o.set_ = VK_NULL_HANDLE;
  }
  return *this;
}

DescriptorSet::~DescriptorSet() { reset(); }

void DescriptorSet::reset() {
  if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);
  if (layout_) vkDestroyDescriptorSetLayout(device_, layout_, nullptr);
  pool_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
  set_ = VK_NULL_HANDLE;
}

void DescriptorSet::writeBuffer(uint32_t binding, VkDescriptorType type, VkBuffer buffer,
                                VkDeviceSize offset, VkDeviceSize range) {
  VkDescriptorBufferInfo bi{buffer, offset, range};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set_;
  w.dstBinding = binding;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pBufferInfo = &bi;
  vkUpdateDescriptorSets(device_, 1, &w, 0, nullptr);
}

void DescriptorSet::writeImage(uint32_t binding, VkDescriptorType type, VkImageView view,
                               VkSampler sampler, VkImageLayout layout, uint32_t arrayElement) {
  VkDescriptorImageInfo ii{sampler, view, layout};
  VkWriteDescriptorSet w{VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
  w.dstSet = set_;
  w.dstBinding = binding;
  w.dstArrayElement = arrayElement;
  w.descriptorCount = 1;
  w.descriptorType = type;
  w.pImageInfo = &ii;
  vkUpdateDescriptorSets(device_, 1, &w, 0, nullptr);
}

void Pipeline::createLayout(std::span<const VkDescriptorSetLayout> sets, uint32_t pushBytes,
                            VkShaderStageFlags pushStages) {
  VkPushConstantRange range{pushStages, 0, pushBytes};
  VkPipelineLayoutCreateInfo ci{VK_STRUCTURE_TYPE_PIPELINE_LAYOUT_CREATE_INFO};
  ci.setLayoutCount = uint32_t(sets.size());
  ci.pSetLayouts = sets.data();
  ci.pushConstantRangeCount = pushBytes ? 1 : 0;
  ci.pPushConstantRanges = &range;
  vkCheck(vkCreatePipelineLayout(device_, &ci, nullptr, &layout_), "vkCreatePipelineLayout");
}

Pipeline::Pipeline(Device& device, const GraphicsPipelineDesc& desc,
                   std::span<const VkDescriptorSetLayout> sets, uint32_t pushConstantBytes)
    : device_(device.device()), bindPoint_(VK_PIPELINE_BIND_POINT_GRAPHICS) {
  createLayout(sets, pushConstantBytes, VK_SHADER_STAGE_VERTEX_BIT | VK_SHADER_STAGE_FRAGMENT_BIT);
  ShaderModule vs(device_, desc.vertexShader);
  std::optional<ShaderModule> fs;
  if (!desc.fragmentShader.empty()) fs.emplace(device_, desc.fragmentShader);
  Specialization spec(desc.specialization);
  VkPipelineShaderStageCreateInfo stages[2] = {};
  stages[0] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
               VK_SHADER_STAGE_VERTEX_BIT, vs.handle(), "main", &spec.info};
  if (fs)
    stages[1] = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
                 VK_SHADER_STAGE_FRAGMENT_BIT, fs->handle(), "main", &spec.info};

  VkVertexInputBindingDescription binding{0, sizeof(Vertex), VK_VERTEX_INPUT_RATE_VERTEX};
  VkVertexInputAttributeDescription attrs[] = {
      {0, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, position))},
      {1, 0, VK_FORMAT_R32G32B32_SFLOAT, uint32_t(offsetof(Vertex, normal))},
      {2, 0, VK_FORMAT_R32G32B32A32_SFLOAT, uint32_t(offsetof(Vertex, tangent))},
      {3, 0, VK_FORMAT_R32G32_SFLOAT, uint32_t(offsetof(Vertex, uv))},
  };
  VkPipelineVertexInputStateCreateInfo vi{VK_STRUCTURE_TYPE_PIPELINE_VERTEX_INPUT_STATE_CREATE_INFO};
  if (desc.vertexInput) {
    vi.vertexBindingDescriptionCount = 1;
    vi.pVertexBindingDescriptions = &binding;
    vi.vertexAttributeDescriptionCount = 4;
    vi.pVertexAttributeDescriptions = attrs;
  }
  VkPipelineInputAssemblyStateCreateInfo ia{VK_STRUCTURE_TYPE_PIPELINE_INPUT_ASSEMBLY_STATE_CREATE_INFO};
  ia.topology = VK_PRIMITIVE_TOPOLOGY_TRIANGLE_LIST;
  VkPipelineViewportStateCreateInfo vp{VK_STRUCTURE_TYPE_PIPELINE_VIEWPORT_STATE_CREATE_INFO};
  vp.viewportCount = 1;
  vp.scissorCount = 1;
  VkPipelineRasterizationStateCreateInfo rs{VK_STRUCTURE_TYPE_PIPELINE_RASTERIZATION_STATE_CREATE_INFO};
  rs.polygonMode = VK_POLYGON_MODE_FILL;
  rs.cullMode = VK_CULL_MODE_NONE;  // dynamic: each draw sets its material's (scene_pass.cpp)
  rs.frontFace = VK_FRONT_FACE_COUNTER_CLOCKWISE;
  rs.lineWidth = 1.0f;
  VkPipelineMultisampleStateCreateInfo ms{VK_STRUCTURE_TYPE_PIPELINE_MULTISAMPLE_STATE_CREATE_INFO};
  ms.rasterizationSamples = VK_SAMPLE_COUNT_1_BIT;
  VkPipelineDepthStencilStateCreateInfo ds{VK_STRUCTURE_TYPE_PIPELINE_DEPTH_STENCIL_STATE_CREATE_INFO};
  ds.depthTestEnable = desc.depthFormat != VK_FORMAT_UNDEFINED;
  ds.depthWriteEnable = desc.depthWrite;
  ds.depthCompareOp = desc.depthCompare;
  std::vector<VkPipelineColorBlendAttachmentState> blends(desc.colorFormats.size());
  for (auto& b : blends) {
    b.colorWriteMask = 0xF;
    if (desc.blend == Blend::None) continue;
    b.blendEnable = VK_TRUE;
    b.colorBlendOp = b.alphaBlendOp = VK_BLEND_OP_ADD;
    switch (desc.blend) {
      case Blend::Add:
        b.srcColorBlendFactor = b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
        b.srcAlphaBlendFactor = b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        break;
      case Blend::Over:
        b.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
        b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE_MINUS_SRC_ALPHA;
        break;
      case Blend::AddCovered:
        b.srcColorBlendFactor = VK_BLEND_FACTOR_SRC_ALPHA;
        b.dstColorBlendFactor = VK_BLEND_FACTOR_ONE;
        b.srcAlphaBlendFactor = VK_BLEND_FACTOR_ZERO;
        b.dstAlphaBlendFactor = VK_BLEND_FACTOR_ONE;
        break;
      case Blend::None: break;
    }
  }
  VkPipelineColorBlendStateCreateInfo cb{VK_STRUCTURE_TYPE_PIPELINE_COLOR_BLEND_STATE_CREATE_INFO};
  cb.attachmentCount = uint32_t(blends.size());
  cb.pAttachments = blends.data();
  // The cull mode is the material's (glTF doubleSided), set per draw (Vulkan 1.3 core).
  VkDynamicState dyn[] = {VK_DYNAMIC_STATE_VIEWPORT, VK_DYNAMIC_STATE_SCISSOR, VK_DYNAMIC_STATE_CULL_MODE};
  VkPipelineDynamicStateCreateInfo dy{VK_STRUCTURE_TYPE_PIPELINE_DYNAMIC_STATE_CREATE_INFO};
  dy.dynamicStateCount = 3;
  dy.pDynamicStates = dyn;
  VkPipelineRenderingCreateInfo ri{VK_STRUCTURE_TYPE_PIPELINE_RENDERING_CREATE_INFO};
  ri.colorAttachmentCount = uint32_t(desc.colorFormats.size());
  ri.pColorAttachmentFormats = desc.colorFormats.data();
  ri.depthAttachmentFormat = desc.depthFormat;
  VkGraphicsPipelineCreateInfo ci{VK_STRUCTURE_TYPE_GRAPHICS_PIPELINE_CREATE_INFO, &ri};
  ci.stageCount = fs ? 2 : 1;
  ci.pStages = stages;
  ci.pVertexInputState = &vi;
  ci.pInputAssemblyState = &ia;
  ci.pViewportState = &vp;
  ci.pRasterizationState = &rs;
  ci.pMultisampleState = &ms;
  ci.pDepthStencilState = &ds;
  ci.pColorBlendState = &cb;
  ci.pDynamicState = &dy;
  ci.layout = layout_;
  if (device.pipelineStatistics()) ci.flags |= VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR;
  vkCheck(vkCreateGraphicsPipelines(device_, VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline_),
          "vkCreateGraphicsPipelines");
  if (device.pipelineStatistics()) {
    const std::span<const uint32_t> shaders[] = {desc.vertexShader, desc.fragmentShader};
    printStatistics(device_, pipeline_, std::span(shaders, desc.fragmentShader.empty() ? 1 : 2), desc.specialization);
  }
}

Pipeline::Pipeline(Device& device, std::span<const uint32_t> computeShader,
                   std::span<const VkDescriptorSetLayout> sets, uint32_t pushConstantBytes,
                   const std::vector<SpecializationValue>& specialization)
    : device_(device.device()), bindPoint_(VK_PIPELINE_BIND_POINT_COMPUTE) {
  createLayout(sets, pushConstantBytes, VK_SHADER_STAGE_COMPUTE_BIT);
  ShaderModule cs(device_, computeShader);
  Specialization spec(specialization);
  VkComputePipelineCreateInfo ci{VK_STRUCTURE_TYPE_COMPUTE_PIPELINE_CREATE_INFO};
  ci.stage = {VK_STRUCTURE_TYPE_PIPELINE_SHADER_STAGE_CREATE_INFO, nullptr, 0,
              VK_SHADER_STAGE_COMPUTE_BIT, cs.handle(), "main", &spec.info};
  ci.layout = layout_;
  if (device.pipelineStatistics()) ci.flags |= VK_PIPELINE_CREATE_CAPTURE_STATISTICS_BIT_KHR;
  vkCheck(vkCreateComputePipelines(device_, VK_NULL_HANDLE, 1, &ci, nullptr, &pipeline_),
          "vkCreateComputePipelines");
  if (device.pipelineStatistics()) printStatistics(device_, pipeline_, std::span(&computeShader, 1), specialization);
}

Pipeline& Pipeline::operator=(Pipeline&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = o.device_; layout_ = o.layout_; pipeline_ = o.pipeline_; bindPoint_ = o.bindPoint_;
    o.layout_ = VK_NULL_HANDLE; o.pipeline_ = VK_NULL_HANDLE;
  }
  return *this;
}

Pipeline::~Pipeline() { reset(); }

void Pipeline::reset() {
  if (pipeline_) vkDestroyPipeline(device_, pipeline_, nullptr);
  if (layout_) vkDestroyPipelineLayout(device_, layout_, nullptr);
  pipeline_ = VK_NULL_HANDLE;
  layout_ = VK_NULL_HANDLE;
}

void dispatchCompute(VkCommandBuffer cmd, const Pipeline& p, std::initializer_list<BoundSet> sets, uint32_t x,
                     uint32_t y, uint32_t z, const void* push, uint32_t pushBytes) {
  vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.handle());
  for (const BoundSet& s : sets)
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, p.layout(), s.index, 1, &s.set, 0, nullptr);
  if (pushBytes) vkCmdPushConstants(cmd, p.layout(), VK_SHADER_STAGE_COMPUTE_BIT, 0, pushBytes, push);
  vkCmdDispatch(cmd, x, y, z);
}

}  // namespace unilight::gpu
