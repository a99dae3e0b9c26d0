#include "vk_util.h"

#include <utility>

namespace unilight::view {

const char* vkResultName(VkResult r) {
  switch (r) {
#define UL_CASE(x) \
  case x: return #x;
    UL_CASE(VK_SUCCESS)
    UL_CASE(VK_NOT_READY)
    UL_CASE(VK_TIMEOUT)
    UL_CASE(VK_SUBOPTIMAL_KHR)
    UL_CASE(VK_ERROR_OUT_OF_HOST_MEMORY)
    UL_CASE(VK_ERROR_OUT_OF_DEVICE_MEMORY)
    UL_CASE(VK_ERROR_INITIALIZATION_FAILED)
    UL_CASE(VK_ERROR_DEVICE_LOST)
    UL_CASE(VK_ERROR_MEMORY_MAP_FAILED)
    UL_CASE(VK_ERROR_LAYER_NOT_PRESENT)
    UL_CASE(VK_ERROR_EXTENSION_NOT_PRESENT)
    UL_CASE(VK_ERROR_FEATURE_NOT_PRESENT)
    UL_CASE(VK_ERROR_INCOMPATIBLE_DRIVER)
    UL_CASE(VK_ERROR_TOO_MANY_OBJECTS)
    UL_CASE(VK_ERROR_FORMAT_NOT_SUPPORTED)
    UL_CASE(VK_ERROR_SURFACE_LOST_KHR)
    UL_CASE(VK_ERROR_NATIVE_WINDOW_IN_USE_KHR)
    UL_CASE(VK_ERROR_OUT_OF_DATE_KHR)
#undef UL_CASE
    default: return "VkResult error";
  }
}

void vkCheck(VkResult r, const char* what) {
  if (r == VK_SUCCESS) return;
  ErrorKind kind = (r == VK_ERROR_OUT_OF_DEVICE_MEMORY || r == VK_ERROR_OUT_OF_HOST_MEMORY) ? ErrorKind::OutOfMemory
                                                                                           : ErrorKind::Vulkan;
  throw Error(kind, std::string(what) + " failed: " + vkResultName(r));
}

uint32_t findMemoryType(VkPhysicalDevice physical, uint32_t typeBits, VkMemoryPropertyFlags flags) {
  VkPhysicalDeviceMemoryProperties props;
  vkGetPhysicalDeviceMemoryProperties(physical, &props);
  for (uint32_t i = 0; i < props.memoryTypeCount; ++i)
    if ((typeBits & (1u << i)) && (props.memoryTypes[i].propertyFlags & flags) == flags) return i;
  throw Error(ErrorKind::Unsupported, "no Vulkan memory type with the properties the viewer needs");
}

HostBuffer::HostBuffer(VkPhysicalDevice physical, VkDevice device, VkDeviceSize size, VkBufferUsageFlags usage)
    : device_(device), size_(size) {
  try {
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bci.size = size;
    bci.usage = usage;
    vkCheck(vkCreateBuffer(device, &bci, nullptr, &buffer_), "vkCreateBuffer (screenshot)");
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, buffer_, &req);
    VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    mai.allocationSize = req.size;
    mai.memoryTypeIndex = findMemoryType(physical, req.memoryTypeBits,
                                         VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
    vkCheck(vkAllocateMemory(device, &mai, nullptr, &memory_), "vkAllocateMemory (screenshot)");
    vkCheck(vkBindBufferMemory(device, buffer_, memory_, 0), "vkBindBufferMemory (screenshot)");
    vkCheck(vkMapMemory(device, memory_, 0, VK_WHOLE_SIZE, 0, &mapped_), "vkMapMemory (screenshot)");
  } catch (...) {
    release();
    throw;
  }
}

HostBuffer::~HostBuffer() { release(); }

HostBuffer& HostBuffer::operator=(HostBuffer&& other) noexcept {
  if (this != &other) {
    release();
    device_ = std::exchange(other.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(other.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(other.memory_, VK_NULL_HANDLE);
    size_ = std::exchange(other.size_, 0);
    mapped_ = std::exchange(other.mapped_, nullptr);
  }
  return *this;
}

void HostBuffer::release() {
  if (!device_) return;
  if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);  // unmaps implicitly
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
  device_ = VK_NULL_HANDLE;
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout oldLayout, VkImageLayout newLayout,
                  VkPipelineStageFlags2 srcStage, VkAccessFlags2 srcAccess, VkPipelineStageFlags2 dstStage,
                  VkAccessFlags2 dstAccess) {
  VkImageMemoryBarrier2 b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER_2};
  b.srcStageMask = srcStage;
  b.srcAccessMask = srcAccess;
  b.dstStageMask = dstStage;
  b.dstAccessMask = dstAccess;
  b.oldLayout = oldLayout;
  b.newLayout = newLayout;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
  dep.imageMemoryBarrierCount = 1;
  dep.pImageMemoryBarriers = &b;
  vkCmdPipelineBarrier2(cmd, &dep);
}

}  // namespace unilight::view
