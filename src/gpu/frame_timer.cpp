#include "gpu/frame_timer.h"

#include <fmt/format.h>

#include "gpu/device.h"
#include "gpu/resources.h"
#include "gpu/vk_check.h"

namespace unilight::gpu {

FrameRecorder::FrameRecorder(Device& device, bool gpuTimestamps, uint32_t maxPasses)
    : device_(device), gpuTimestamps_(gpuTimestamps), maxPasses_(maxPasses) {
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = device.commandPool();
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = maxPasses;
  commandBuffers_.resize(maxPasses);
  vkCheck(vkAllocateCommandBuffers(device.device(), &ai, commandBuffers_.data()),
          "vkAllocateCommandBuffers");
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  vkCheck(vkCreateFence(device.device(), &fci, nullptr, &fence_), "vkCreateFence");
  if (gpuTimestamps_) {
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qi.queryCount = maxPasses * 2 + kMaxMarks;
    vkCheck(vkCreateQueryPool(device.device(), &qi, nullptr, &queries_), "vkCreateQueryPool");
    timestampPeriodNs_ = device.limits().timestampPeriod;
    uint32_t familyCount = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(device.physical(), &familyCount, nullptr);
    std::vector<VkQueueFamilyProperties> families(familyCount);
    vkGetPhysicalDeviceQueueFamilyProperties(device.physical(), &familyCount, families.data());
    uint32_t bits = families[device.queueFamily()].timestampValidBits;
    timestampMask_ = bits >= 64 ? ~0ull : ((1ull << bits) - 1);
  }
}

FrameRecorder::~FrameRecorder() {
  VkDevice d = device_.device();
  if (queries_) vkDestroyQueryPool(d, queries_, nullptr);
  if (fence_) vkDestroyFence(d, fence_, nullptr);
  vkFreeCommandBuffers(d, device_.commandPool(), uint32_t(commandBuffers_.size()),
                       commandBuffers_.data());
}

void FrameRecorder::beginFrame() {
  names_.clear();
  marks_.clear();
  details_.clear();
  open_ = false;
}

VkCommandBuffer FrameRecorder::beginPass(const std::string& name) {
  if (open_) endPass();
  if (names_.size() >= commandBuffers_.size())
    throw Error(ErrorKind::Vulkan, fmt::format("frame has more than {} passes", commandBuffers_.size()));
  uint32_t index = uint32_t(names_.size());
  names_.push_back(name);
  VkCommandBuffer cmd = commandBuffers_[index];
  vkResetCommandBuffer(cmd, 0);
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkCheck(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer");
  // Passes run one after another: everything the last pass wrote is visible to this one.
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT,
                VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT,
                VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
  if (gpuTimestamps_) {
    vkCmdResetQueryPool(cmd, queries_, index * 2, 2);
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries_, index * 2);
  }
  open_ = true;
  return cmd;
}

void FrameRecorder::mark(VkCommandBuffer cmd, const char* name) {
  if (!gpuTimestamps_ || !open_ || marks_.size() >= kMaxMarks) return;
  uint32_t query = maxPasses_ * 2 + uint32_t(marks_.size());
  vkCmdResetQueryPool(cmd, queries_, query, 1);
  vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries_, query);
  marks_.push_back({uint32_t(names_.size() - 1), query, name});
}

void FrameRecorder::endPass() {
  if (!open_) return;
  uint32_t index = uint32_t(names_.size() - 1);
  VkCommandBuffer cmd = commandBuffers_[index];
  if (gpuTimestamps_)
    vkCmdWriteTimestamp2(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, queries_, index * 2 + 1);
  vkCheck(vkEndCommandBuffer(cmd), "vkEndCommandBuffer");
  open_ = false;
}

std::vector<PassTiming> FrameRecorder::submitAndWait() {
  endPass();
  VkDevice d = device_.device();
  std::vector<PassTiming> out;
  auto submit = [&](uint32_t first, uint32_t count) {
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = count;
    si.pCommandBuffers = &commandBuffers_[first];
    vkCheck(vkResetFences(d, 1, &fence_), "vkResetFences");
    vkCheck(vkQueueSubmit(device_.queue(), 1, &si, fence_), "vkQueueSubmit");
    // A bounded wait: a GPU hang becomes an error, not a hung process.
    VkResult r = vkWaitForFences(d, 1, &fence_, VK_TRUE, 60ull * 1000 * 1000 * 1000);
    if (r == VK_TIMEOUT)
      throw Error(ErrorKind::Vulkan, "the frame did not finish within 60 s (GPU hang?)");
    vkCheck(r, "vkWaitForFences");
  };
  if (gpuTimestamps_) {
    submit(0, uint32_t(names_.size()));
    std::vector<uint64_t> ts(names_.size() * 2);
    vkCheck(vkGetQueryPoolResults(d, queries_, 0, uint32_t(ts.size()), ts.size() * 8, ts.data(), 8,
                                  VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
            "vkGetQueryPoolResults");
    for (size_t i = 0; i < names_.size(); ++i) {
      uint64_t dt = (ts[2 * i + 1] - ts[2 * i]) & timestampMask_;
      out.push_back({names_[i], double(dt) * timestampPeriodNs_ * 1e-6});
    }
    if (!marks_.empty()) {
      std::vector<uint64_t> mt(marks_.size());
      vkCheck(vkGetQueryPoolResults(d, queries_, maxPasses_ * 2, uint32_t(mt.size()), mt.size() * 8, mt.data(), 8,
                                    VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
              "vkGetQueryPoolResults");
      for (size_t k = 0; k < marks_.size(); ++k) {
        const Mark& m = marks_[k];
        uint64_t since = k > 0 && marks_[k - 1].pass == m.pass ? mt[k - 1] : ts[2 * m.pass];
        uint64_t dt = (mt[k] - since) & timestampMask_;
        details_.push_back({names_[m.pass] + "." + m.name, double(dt) * timestampPeriodNs_ * 1e-6});
      }
    }
  } else {
    for (uint32_t i = 0; i < names_.size(); ++i) {
      auto t0 = std::chrono::steady_clock::now();
      submit(i, 1);
      auto t1 = std::chrono::steady_clock::now();
      out.push_back({names_[i], std::chrono::duration<double, std::milli>(t1 - t0).count()});
    }
  }
  return out;
}

}  // namespace unilight::gpu
