// Small Vulkan helpers of the viewer: VkResult to unilight::Error, and a memory type search.
// The viewer uses only the public API, so it carries its own few lines instead of src/gpu's.
#pragma once

#include <cstdint>
#include <string>

#include <vulkan/vulkan.h>

#include <unilight/error.h>

namespace unilight::view {

const char* vkResultName(VkResult r);

// Throws Error(Vulkan) naming the call and the result (OutOfMemory for the two memory results).
void vkCheck(VkResult r, const char* what);

// The first memory type allowed by typeBits with all of `flags`; throws Error(Unsupported) if none.
uint32_t findMemoryType(VkPhysicalDevice physical, uint32_t typeBits, VkMemoryPropertyFlags flags);

// A host-visible, host-coherent buffer mapped for its whole life (screenshot readback).
class HostBuffer {
 public:
  HostBuffer() = default;
  HostBuffer(VkPhysicalDevice physical, VkDevice device, VkDeviceSize size, VkBufferUsageFlags usage);
  ~HostBuffer();
  HostBuffer(HostBuffer&& other) noexcept { *this = std::move(other); }
  HostBuffer& operator=(HostBuffer&& other) noexcept;
  HostBuffer(const HostBuffer&) = delete;
  HostBuffer& operator=(const HostBuffer&) = delete;

  VkBuffer buffer() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  const uint8_t* data() const { return static_cast<const uint8_t*>(mapped_); }

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
};

// One image memory barrier on the whole colour image (synchronization2).
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess);

}  // namespace unilight::view
