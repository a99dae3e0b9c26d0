// Records a frame as a sequence of named passes, each in its own command buffer, and times them:
// with GPU timestamps where the driver's timestamps cover every pass, otherwise (Mesa lavapipe)
// by the wall clock around a fence per pass. Either way the frame's work is the same.
#pragma once

#include <chrono>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "unilight/renderer.h"

namespace unilight::gpu {

class Device;

class FrameRecorder {
 public:
  FrameRecorder(Device& device, bool gpuTimestamps, uint32_t maxPasses = 12);
  ~FrameRecorder();
  FrameRecorder(const FrameRecorder&) = delete;
  FrameRecorder& operator=(const FrameRecorder&) = delete;

  TimingClock clock() const { return gpuTimestamps_ ? TimingClock::GpuTimestamps : TimingClock::WallClock; }

  void beginFrame();
  // Opens a pass: returns the command buffer to record it into.
  VkCommandBuffer beginPass(const std::string& name);
  void endPass();
  // Within the open pass, outside any render pass (it resets its query in the command buffer):
  // the work recorded since the pass began (or since the last mark) is
  // timed under `name` (GPU timestamps only; a no-op on the wall clock). Marks are the detail
  // behind a pass: they are not added to the frame again.
  void mark(VkCommandBuffer cmd, const char* name);
  // Submits the frame's passes in order, waits, and returns each pass's time.
  std::vector<PassTiming> submitAndWait();
  // After submitAndWait: the marks' times, "pass.mark" each, in recording order.
  const std::vector<PassTiming>& details() const { return details_; }

 private:
  Device& device_;
  bool gpuTimestamps_;
  double timestampPeriodNs_ = 1.0;
  uint64_t timestampMask_ = ~0ull;
  VkQueryPool queries_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
  std::vector<VkCommandBuffer> commandBuffers_;
  std::vector<std::string> names_;
  struct Mark { uint32_t pass; uint32_t query; std::string name; };
  std::vector<Mark> marks_;
  std::vector<PassTiming> details_;
  uint32_t maxPasses_ = 0;
  static constexpr uint32_t kMaxMarks = 32;
  bool open_ = false;
};

}  // namespace unilight::gpu
