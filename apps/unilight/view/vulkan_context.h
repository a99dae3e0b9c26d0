// The viewer's own Vulkan objects: instance (with GLFW's surface extensions and, on request, the
// Khronos validation layer), surface, physical device with present support, and the VkDevice
// created with the feature chain and extensions unilight::DeviceRequirements asks for. The engine
// borrows these through DeviceContext and owns none of them.
#pragma once

#include <mutex>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace unilight::view {

class VulkanContext {
 public:
  // device: index or part of a name (as `unilight devices` prints), empty: prefer a discrete GPU.
  VulkanContext(GLFWwindow* window, const std::string& device, bool validation);
  ~VulkanContext();
  VulkanContext(const VulkanContext&) = delete;
  VulkanContext& operator=(const VulkanContext&) = delete;

  // Creates the device: featureChain goes into VkDeviceCreateInfo::pNext, the extensions are
  // enabled together with VK_KHR_swapchain.
  void createDevice(const void* featureChain, std::vector<const char*> extensions);

  VkInstance instance() const { return instance_; }
  VkSurfaceKHR surface() const { return surface_; }
  VkPhysicalDevice physicalDevice() const { return physical_; }
  VkDevice device() const { return device_; }
  VkQueue queue() const { return queue_; }
  uint32_t queueFamily() const { return queueFamily_; }
  const std::string& deviceName() const { return deviceName_; }

  // Validation messages so far (printed to stderr as they come).
  std::vector<std::string> validationMessages() const;
  void addValidationMessage(std::string message);

 private:
  void release();
  void pickPhysicalDevice(const std::string& selector);

  VkInstance instance_ = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkQueue queue_ = VK_NULL_HANDLE;
  uint32_t queueFamily_ = 0;
  std::string deviceName_;
  mutable std::mutex messagesMutex_;
  std::vector<std::string> messages_;
};

}  // namespace unilight::view
