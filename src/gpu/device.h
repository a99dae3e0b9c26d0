// The Vulkan device: instance (optionally with the Khronos validation layer), the chosen physical
// device, one queue that does graphics and compute, and a command pool. Headless: no surface.
// Either owned (it creates and destroys instance and device) or the caller's (DeviceContext: it
// creates and destroys only its command pool, and waits only on its queue).
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

#include "unilight/device_context.h"

namespace unilight::gpu {

struct DeviceOptions {
  std::string device;        // index or a substring of the name; empty: prefer a discrete GPU
  bool validation = false;   // Khronos validation layer (+ synchronization validation)
};

class Device {
 public:
  explicit Device(const DeviceOptions& options);
  // Non-owning: the caller's instance, device and queue (created with DeviceRequirements).
  explicit Device(const DeviceContext& external);
  ~Device();
  Device(const Device&) = delete;
  Device& operator=(const Device&) = delete;

  static std::vector<DeviceInfo> enumerate();

  VkInstance instance() const { return instance_; }
  VkPhysicalDevice physical() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  VkCommandPool commandPool() const { return commandPool_; }
  const VkPhysicalDeviceProperties& properties() const { return properties_; }
  const VkPhysicalDeviceLimits& limits() const { return properties_.limits; }
  // A CPU implementation (Mesa lavapipe): the paths tuned for llvmpipe (one-subgroup workgroups,
  // uniform-buffer reads, the display words' copy) key on this.
  bool isCpu() const { return properties_.deviceType == VK_PHYSICAL_DEVICE_TYPE_CPU; }
  const DeviceInfo& info() const { return info_; }
  bool isLavapipe() const { return driverId_ == VK_DRIVER_ID_MESA_LLVMPIPE; }
  uint32_t subgroupSize() const { return subgroupSize_; }
  // shaderInt64 and shaderBufferInt64Atomics (enabled when present): the compute rasterizer.
  bool int64Atomics() const { return int64Atomics_; }
  // geometryShader (enabled when present): gl_PrimitiveID in fragment shaders (visibility).
  bool geometryShader() const { return geometryShader_; }
  // VK_KHR_pipeline_executable_properties, enabled on a device unilight creates when the
  // environment sets UNILIGHT_PIPELINE_STATISTICS=1: every pipeline then prints what the driver
  // reports of its compiled shaders (registers, shared memory, spills) to stderr as it is made.
  bool pipelineStatistics() const { return pipelineStatistics_; }
  // True when this Device created the instance and device (and collects validation messages).
  bool ownsDevice() const { return owned_; }

  // A memory type index with all 'required' flags among 'typeBits'; throws if none.
  uint32_t memoryType(uint32_t typeBits, VkMemoryPropertyFlags required,
                      VkMemoryPropertyFlags preferred = 0) const;
  uint64_t deviceLocalHeapBytes() const;

  // One-off command buffer: record, submit, wait.
  VkCommandBuffer beginOneShot();
  void submitOneShot(VkCommandBuffer cmd);

  void waitIdle();
  std::vector<std::string> validationMessages() const;
  void addValidationMessage(std::string message);

 private:
  void readProperties(const DeviceRequirements& requirements);
  void createCommandPool();
  void release();

  bool owned_ = true;
  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  VkCommandPool commandPool_ = VK_NULL_HANDLE;
  VkPhysicalDeviceProperties properties_{};
  VkPhysicalDeviceMemoryProperties memory_{};
  VkDriverId driverId_{};
  bool pipelineStatistics_ = false;
  uint32_t subgroupSize_ = 32;
  bool int64Atomics_ = false;
  bool geometryShader_ = false;
  DeviceInfo info_;
  mutable std::mutex messagesMutex_;
  std::vector<std::string> messages_;
};

}  // namespace unilight::gpu
