// RAII owners of Vulkan buffers, images and samplers. Raw handles stay visible (handle(), view()),
// as in Granite: the wrappers own lifetimes, they do not hide Vulkan.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace unilight::gpu {

class Device;

enum class MemoryUse {
  DeviceLocal,  // GPU only
  Upload,       // host-visible, coherent: staging and per-frame data written by the CPU
  Readback,     // host-visible, cached when possible: results read by the CPU
};

class Buffer {
 public:
  Buffer() = default;
  Buffer(Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
         const std::string& name);
  ~Buffer();
  Buffer(Buffer&& o) noexcept { *this = std::move(o); }
  Buffer& operator=(Buffer&& o) noexcept;
  Buffer(const Buffer&) = delete;
  Buffer& operator=(const Buffer&) = delete;

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  void* mapped() const { return mapped_; }
  explicit operator bool() const { return buffer_ != VK_NULL_HANDLE; }
  // Host-visible buffers only: invalidate before reading what the GPU wrote.
  void invalidate() const;

 private:
  void reset();
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize size_ = 0;
  void* mapped_ = nullptr;
  bool coherent_ = true;
};

struct ImageDesc {
  uint32_t width = 1;
  uint32_t height = 1;
  uint32_t mipLevels = 1;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkImageUsageFlags usage = 0;
  VkImageAspectFlags aspect = VK_IMAGE_ASPECT_COLOR_BIT;
};

class Image {
 public:
  Image() = default;
  Image(Device& device, const ImageDesc& desc, const std::string& name);
  ~Image();
  Image(Image&& o) noexcept { *this = std::move(o); }
  Image& operator=(Image&& o) noexcept;
  Image(const Image&) = delete;
  Image& operator=(const Image&) = delete;

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  const ImageDesc& desc() const { return desc_; }
  VkDeviceSize bytes() const { return bytes_; }

 private:
  void reset();
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkDeviceSize bytes_ = 0;
  ImageDesc desc_;
};

class Sampler {
 public:
  Sampler() = default;
  Sampler(Device& device, VkFilter filter, VkSamplerAddressMode address, bool mipmaps);
  ~Sampler();
  Sampler(Sampler&& o) noexcept { *this = std::move(o); }
  Sampler& operator=(Sampler&& o) noexcept;
  Sampler(const Sampler&) = delete;
  Sampler& operator=(const Sampler&) = delete;
  VkSampler handle() const { return sampler_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkSampler sampler_ = VK_NULL_HANDLE;
};

// A device-local buffer holding bytes of data from the start: staged and copied in one
// submission, waited for. For data uploaded once (scene geometry, tables), never per frame.
Buffer createBufferWithData(Device& device, const void* data, VkDeviceSize bytes, VkBufferUsageFlags usage,
                            const std::string& name);
// An image already in layout (from UNDEFINED, contents undefined), one submission, waited for;
// every later command may use it in that layout.
Image createImageInLayout(Device& device, const ImageDesc& desc, VkImageLayout layout, const std::string& name);

// Capacity growth, written once for every buffer that grows to fit what a frame wanted (light
// lists, coarse lists, view spheres, lights, compute-raster pieces and blocks, per-chunk lists):
// the frame that wanted more is recorded again on the grown buffers.
// The capacity for `wanted` items: the next power of two, at least `minimum`, never below `current`.
uint64_t capacityToFit(uint64_t current, uint64_t wanted, uint64_t minimum = 1);
// Makes `buffer` a new buffer of `bytes`; when it replaces one that a submitted frame may still
// use, waits for the device first. The caller rewrites the descriptors that name it.
void growBuffer(Device& device, Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage, MemoryUse use,
                const std::string& name);

// Barrier helpers (synchronization2).
void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                  VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess,
                  uint32_t mipLevels = VK_REMAINING_MIP_LEVELS);
void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess);

// Records a copy of size bytes from src (written by compute) to the host-visible dst, with the
// barriers that make it readable on the host once the submission completes.
void recordCopyToHost(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize size);

// Reads back a device buffer's first size bytes, or an image's first mip level (in GENERAL
// layout, texelBytes a texel, rows top to bottom): one submission, waited for. For readback
// after a frame, tests and debugging, never per frame.
std::vector<uint8_t> readBuffer(Device& device, const Buffer& buffer, VkDeviceSize size);
std::vector<uint8_t> readImage(Device& device, VkImage image, VkImageAspectFlags aspect, uint32_t width,
                               uint32_t height, uint32_t texelBytes);

}  // namespace unilight::gpu
