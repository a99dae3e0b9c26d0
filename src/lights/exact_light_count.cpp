#include "lights/exact_light_count.h"

#include <algorithm>
#include <cstring>
#include <vector>

#include "embedded_shaders.h"
#include "gpu/pipeline.h"
#include "shared_types.h"

namespace unilight {

LightCountStats countLightsInRange(gpu::Device& device, const ExactCountInputs& in) {
  constexpr VkDescriptorType kBuf = VK_DESCRIPTOR_TYPE_STORAGE_BUFFER;
  constexpr VkShaderStageFlags kCompute = VK_SHADER_STAGE_COMPUTE_BIT;
  const gpu::DescriptorBinding bindings[] = {
      {UL_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, 1, kCompute},
      {UL_BINDING_LIGHTS, kBuf, 1, kCompute},
      {UL_BINDING_LIGHT_PARAMS, kBuf, 1, kCompute},
      {UL_BINDING_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 1, kCompute},
      {UL_BINDING_LIGHT_COUNT, kBuf, 1, kCompute},
  };
  gpu::DescriptorSet set(device, bindings);
  VkDescriptorSetLayout layouts[] = {set.layout()};
  gpu::Pipeline pipeline(device, shaders::exact_light_count_comp, layouts, sizeof(glm::uvec4));
  const uint64_t pixels = uint64_t(in.width) * in.height;
  gpu::Buffer counts(device, pixels * 4, VK_BUFFER_USAGE_STORAGE_BUFFER_BIT | VK_BUFFER_USAGE_TRANSFER_DST_BIT |
                                             VK_BUFFER_USAGE_TRANSFER_SRC_BIT,
                     gpu::MemoryUse::DeviceLocal, "exact light counts");
  set.writeBuffer(UL_BINDING_FRAME, VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, in.frameUniforms->handle());
  set.writeBuffer(UL_BINDING_LIGHTS, kBuf, in.positions->handle());
  set.writeBuffer(UL_BINDING_LIGHT_PARAMS, kBuf, in.params->handle());
  set.writeImage(UL_BINDING_DEPTH, VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, in.depth->view(), in.sampler,
                 VK_IMAGE_LAYOUT_GENERAL);
  set.writeBuffer(UL_BINDING_LIGHT_COUNT, kBuf, counts.handle());

  // About 2^32 light tests a submission: a fraction of a second on a GPU, never a watchdog's worth.
  const uint32_t chunk = uint32_t(std::clamp<uint64_t>((1ull << 32) / std::max<uint64_t>(pixels, 1), 64, 1u << 20));
  const uint32_t groupsX = (in.width + UL_EXACT_COUNT_WORKGROUP - 1) / UL_EXACT_COUNT_WORKGROUP;
  const uint32_t groupsY = (in.height + UL_EXACT_COUNT_WORKGROUP - 1) / UL_EXACT_COUNT_WORKGROUP;
  VkCommandBuffer cmd = device.beginOneShot();
  vkCmdFillBuffer(cmd, counts.handle(), 0, VK_WHOLE_SIZE, 0);
  device.submitOneShot(cmd);
  for (uint32_t first = 0; first < in.lightCount || first == 0; first += chunk) {
    const glm::uvec4 push(first, std::min(chunk, in.lightCount - first), in.width, in.height);
    cmd = device.beginOneShot();
    // The previous submission's fill or counts, then this chunk's reads and writes.
    gpu::memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                       VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                       VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
    gpu::dispatchCompute(cmd, pipeline, {{0, set.set()}}, groupsX, groupsY, 1, &push, sizeof(push));
    device.submitOneShot(cmd);
    if (in.lightCount == 0) break;
  }
  std::vector<uint8_t> bytes = gpu::readBuffer(device, counts, pixels * 4);
  LightCountStats s;
  for (uint64_t i = 0; i < pixels; ++i) {
    uint32_t n;
    std::memcpy(&n, bytes.data() + i * 4, 4);
    s.total += n;
    s.max = std::max(s.max, n);
  }
  s.mean = pixels ? double(s.total) / double(pixels) : 0.0;
  return s;
}

}  // namespace unilight
