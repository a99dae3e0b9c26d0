#include "gpu/resources.h"

#include <algorithm>
#include <bit>
#include <cstring>

#include <fmt/format.h>

#include "gpu/device.h"
#include "gpu/vk_check.h"

namespace unilight::gpu {
namespace {

VkDeviceMemory allocate(Device& device, const VkMemoryRequirements& req, MemoryUse use,
                        bool* coherent, const std::string& name) {
  VkMemoryPropertyFlags required = 0, preferred = 0;
  switch (use) {
    case MemoryUse::DeviceLocal: required = VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT; break;
    case MemoryUse::Upload:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
      break;
    case MemoryUse::Readback:
      required = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT;
      preferred = VK_MEMORY_PROPERTY_HOST_CACHED_BIT;
      break;
  }
  if (req.size > device.deviceLocalHeapBytes())
    throw Error(ErrorKind::OutOfMemory,
                fmt::format("{}: {} MiB does not fit the device ({} MiB of device memory)", name,
                            req.size >> 20, device.deviceLocalHeapBytes() >> 20));
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = device.memoryType(req.memoryTypeBits, required, preferred);
  VkDeviceMemory memory;
  VkResult r = vkAllocateMemory(device.device(), &ai, nullptr, &memory);
  if (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY)
    throw Error(ErrorKind::OutOfMemory,
                fmt::format("{}: the device could not allocate {} MiB", name, req.size >> 20));
  vkCheck(r, "vkAllocateMemory");
  VkPhysicalDeviceMemoryProperties mp;
  vkGetPhysicalDeviceMemoryProperties(device.physical(), &mp);
  *coherent = mp.memoryTypes[ai.memoryTypeIndex].propertyFlags & VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
  return memory;
}

}  // namespace

Buffer::Buffer(Device& device, VkDeviceSize size, VkBufferUsageFlags usage, MemoryUse use,
               const std::string& name)
    : device_(device.device()), size_(size) {
  if (size == 0) size = 16;
  if (size > device.limits().maxStorageBufferRange &&
      (usage & VK_BUFFER_USAGE_STORAGE_BUFFER_BIT))
    throw Error(ErrorKind::OutOfMemory,
                fmt::format("{}: {} MiB exceeds the device's largest storage buffer ({} MiB)",
                            name, size >> 20, device.limits().maxStorageBufferRange >> 20));
  VkBufferCreateInfo ci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  ci.size = size;
  ci.usage = usage;
  ci.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  vkCheck(vkCreateBuffer(device_, &ci, nullptr, &buffer_), "vkCreateBuffer");
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(device_, buffer_, &req);
  try {
    memory_ = allocate(device, req, use, &coherent_, name);
  } catch (...) {
    reset();
    throw;
  }
  vkCheck(vkBindBufferMemory(device_, buffer_, memory_, 0), "vkBindBufferMemory");
  if (use != MemoryUse::DeviceLocal)
    vkCheck(vkMapMemory(device_, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory");
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = o.device_; buffer_ = o.buffer_; memory_ = o.memory_; size_ = o.size_;
    mapped_ = o.mapped_; coherent_ = o.coherent_;
    o.buffer_ = VK_NULL_HANDLE; o.memory_ = VK_NULL_HANDLE; o.mapped_ = nullptr; o.size_ = 0;
  }
  return *this;
}

Buffer::~Buffer() { reset(); }

void Buffer::reset() {
  if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
}

void Buffer::invalidate() const {
  if (coherent_ || !memory_) return;
  VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
  range.memory = memory_;
  range.size = VK_WHOLE_SIZE;
  vkInvalidateMappedMemoryRanges(device_, 1, &range);
}

Image::Image(Device& device, const ImageDesc& desc, const std::string& name)
    : device_(device.device()), desc_(desc) {
  uint32_t maxDim = device.limits().maxImageDimension2D;
  if (desc.width == 0 || desc.height == 0 || desc.width > maxDim || desc.height > maxDim)
    throw Error(ErrorKind::Unsupported,
                fmt::format("{}: {}x{} is outside the device's image limit of {}x{}", name,
                            desc.width, desc.height, maxDim, maxDim));
  VkImageCreateInfo ci{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ci.imageType = VK_IMAGE_TYPE_2D;
  ci.format = desc.format;
  ci.extent = {desc.width, desc.height, 1};
  ci.mipLevels = desc.mipLevels;
  ci.arrayLayers = 1;
  ci.samples = VK_SAMPLE_COUNT_1_BIT;
  ci.tiling = VK_IMAGE_TILING_OPTIMAL;
  ci.usage = desc.usage;
  ci.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  vkCheck(vkCreateImage(device_, &ci, nullptr, &image_), "vkCreateImage");
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(device_, image_, &req);
  bytes_ = req.size;
  bool coherent;
  try {
    memory_ = allocate(device, req, MemoryUse::DeviceLocal, &coherent, name);
  } catch (...) {
    reset();
    throw;
  }
  vkCheck(vkBindImageMemory(device_, image_, memory_, 0), "vkBindImageMemory");
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = image_;
  vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vi.format = desc.format;
  vi.subresourceRange = {desc.aspect, 0, desc.mipLevels, 0, 1};
  vkCheck(vkCreateImageView(device_, &vi, nullptr, &view_), "vkCreateImageView");
}

Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = o.device_; image_ = o.image_; view_ = o.view_; memory_ = o.memory_;
    bytes_ = o.bytes_; desc_ = o.desc_;
    o.image_ = VK_NULL_HANDLE; o.view_ = VK_NULL_HANDLE; o.memory_ = VK_NULL_HANDLE;
  }
  return *this;
}

Image::~Image() { reset(); }

void Image::reset() {
  if (view_) vkDestroyImageView(device_, view_, nullptr);
  if (image_) vkDestroyImage(device_, image_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
}

Sampler::Sampler(Device& device, VkFilter filter, VkSamplerAddressMode address, bool mipmaps)
    : device_(device.device()) {
  VkSamplerCreateInfo ci{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  ci.magFilter = filter;
  ci.minFilter = filter;
  ci.mipmapMode = mipmaps ? VK_SAMPLER_MIPMAP_MODE_LINEAR : VK_SAMPLER_MIPMAP_MODE_NEAREST;
  ci.addressModeU = ci.addressModeV = ci.addressModeW = address;
  ci.maxLod = mipmaps ? VK_LOD_CLAMP_NONE : 0.0f;
  vkCheck(vkCreateSampler(device_, &ci, nullptr, &sampler_), "vkCreateSampler");
}

Sampler& Sampler::operator=(Sampler&& o) noexcept {
  if (this != &o) {
    if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
    device_ = o.device_;
    sampler_ = o.sampler_;
    o.sampler_ = VK_NULL_HANDLE;
  }
  return *this;
}

Sampler::~Sampler() {
  if (sampler_) vkDestroySampler(device_, sampler_, nullptr);
}

uint64_t capacityToFit(uint64_t current, uint64_t wanted, uint64_t minimum) {
  return std::max({current, minimum, std::bit_ceil(wanted)});
}

void growBuffer(Device& device, Buffer& buffer, VkDeviceSize bytes, VkBufferUsageFlags usage, MemoryUse use,
                const std::string& name) {
  if (buffer) device.waitIdle();  // the old buffer may be in a frame still on the GPU
  buffer = Buffer(device, bytes, usage, use, name);
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect,
                  VkImageLayout oldLayout, VkImageLayout newLayout, VkPipelineStageFlags2 srcStage,
                  VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess, uint32_t mipLevels) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  b.oldLayout = oldLayout;
  b.newLayout = newLayout;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, mipLevels, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void memoryBarrier(VkCommandBuffer cmd, VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess,
                   VkPipelineStageFlags2 dstStage, VkAccessFlags2 dstAccess) {
  VkMemoryBarrier2 b{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.memoryBarrierCount = 1;
  dep.pMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

void recordCopyToHost(VkCommandBuffer cmd, const Buffer& src, const Buffer& dst, VkDeviceSize size) {
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT);
  if (size > 0) {
    VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, src.handle(), dst.handle(), 1, &region);
  }
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_HOST_READ_BIT);
}

namespace {
std::vector<uint8_t> finishRead(Device& device, VkCommandBuffer cmd, const Buffer& host, VkDeviceSize size) {
  device.submitOneShot(cmd);
  host.invalidate();
  const auto* p = static_cast<const uint8_t*>(host.mapped());
  return std::vector<uint8_t>(p, p + size);
}
}  // namespace

Buffer createBufferWithData(Device& device, const void* data, VkDeviceSize bytes, VkBufferUsageFlags usage,
                            const std::string& name) {
  Buffer dst(device, bytes, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::DeviceLocal, name);
  Buffer staging(device, bytes, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, MemoryUse::Upload, name + " staging");
  std::memcpy(staging.mapped(), data, bytes);
  VkCommandBuffer cmd = device.beginOneShot();
  VkBufferCopy region{0, 0, bytes};
  vkCmdCopyBuffer(cmd, staging.handle(), dst.handle(), 1, &region);
  device.submitOneShot(cmd);
  return dst;
}

Image createImageInLayout(Device& device, const ImageDesc& desc, VkImageLayout layout, const std::string& name) {
  Image image(device, desc, name);
  VkCommandBuffer cmd = device.beginOneShot();
  imageBarrier(cmd, image.handle(), desc.aspect, VK_IMAGE_LAYOUT_UNDEFINED, layout, VK_PIPELINE_STAGE_2_NONE, 0,
               VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_READ_BIT | VK_ACCESS_2_MEMORY_WRITE_BIT);
  device.submitOneShot(cmd);
  return image;
}

std::vector<uint8_t> readBuffer(Device& device, const Buffer& buffer, VkDeviceSize size) {
  Buffer host(device, std::max<VkDeviceSize>(size, 4), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback,
              "readback");
  VkCommandBuffer cmd = device.beginOneShot();
  recordCopyToHost(cmd, buffer, host, size);
  return finishRead(device, cmd, host, size);
}

std::vector<uint8_t> readImage(Device& device, VkImage image, VkImageAspectFlags aspect, uint32_t width,
                               uint32_t height, uint32_t texelBytes) {
  const VkDeviceSize size = VkDeviceSize(width) * height * texelBytes;
  Buffer host(device, std::max<VkDeviceSize>(size, 4), VK_BUFFER_USAGE_TRANSFER_DST_BIT, MemoryUse::Readback,
              "image readback");
  VkCommandBuffer cmd = device.beginOneShot();
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_MEMORY_WRITE_BIT, VK_PIPELINE_STAGE_2_COPY_BIT,
                VK_ACCESS_2_TRANSFER_READ_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {aspect, 0, 0, 1};
  region.imageExtent = {width, height, 1};
  vkCmdCopyImageToBuffer(cmd, image, VK_IMAGE_LAYOUT_GENERAL, host.handle(), 1, &region);
  memoryBarrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_2_HOST_BIT,
                VK_ACCESS_2_HOST_READ_BIT);
  return finishRead(device, cmd, host, size);
}

}  // namespace unilight::gpu
