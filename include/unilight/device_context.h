// The caller's Vulkan objects, and what unilight needs enabled on them.
//
//   unilight::DeviceRequirements req(physicalDevice);       // throws Unsupported if it cannot run
//   VkDeviceCreateInfo ci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
//   ci.pNext = req.chain();                                 // features 2 -> 1.1 -> 1.2 -> 1.3
//   std::vector<const char*> ext = req.extensions;          // plus yours (VK_KHR_swapchain, ...)
//   ...vkCreateDevice, vkGetDeviceQueue...
//   unilight::Engine engine(unilight::DeviceContext{instance, physicalDevice, device, queue, family});
//
// unilight never creates, destroys or waits on the whole of a device it was given: it makes its own
// command pool, submits only to `queue`, and waits only on its own fences (docs/library.md).
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <vulkan/vulkan.h>

namespace unilight {

struct DeviceContext {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;  // created with DeviceRequirements below (Vulkan 1.3)
  VkQueue queue = VK_NULL_HANDLE;    // graphics + compute; the caller does not use it concurrently
  uint32_t queueFamily = 0;
  // Optional, for volk-style loaders: checked to resolve vkGetDeviceProcAddr. unilight itself calls
  // Vulkan through the loader it links (libvulkan), whose handles volk's are.
  PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
};

// What unilight needs enabled on a device: Vulkan 1.3, its features and extensions (only those the
// physical device supports among the optional ones, e.g. 64-bit atomics). Chain `chain()` into
// VkDeviceCreateInfo::pNext and add `extensions` to yours (e.g. VK_KHR_swapchain).
class DeviceRequirements {
 public:
  // Throws Error (Unsupported) naming what the physical device lacks (Vulkan 1.3, dynamic
  // rendering, synchronization2, fragmentStoresAndAtomics, compute subgroup ballots).
  explicit DeviceRequirements(VkPhysicalDevice physicalDevice);
  DeviceRequirements(const DeviceRequirements& other);
  DeviceRequirements& operator=(const DeviceRequirements& other);
  ~DeviceRequirements();

  // VkPhysicalDeviceFeatures2 -> Vulkan11Features -> Vulkan12Features -> Vulkan13Features, owned by
  // this object (keep it alive until vkCreateDevice returns). The last pNext is null: to add your
  // own feature structs, put this chain at the end of yours, or merge the flags into yours.
  const void* chain() const;
  // Device extensions unilight needs (none beyond Vulkan 1.3 today).
  std::vector<const char*> extensions;

  // Optional features found and requested: the techniques that need them check these.
  bool int64Atomics() const;    // shaderInt64 + shaderBufferInt64Atomics: visibility-compute
  bool geometryShader() const;  // gl_PrimitiveID in fragment shaders: visibility

 private:
  struct Chain;
  std::unique_ptr<Chain> chain_;
};

// What the engine's device is.
struct DeviceInfo {
  uint32_t index = 0;
  std::string name;
  std::string type;        // "discrete GPU", "CPU", ...
  std::string driver;      // driver name and version
  std::string apiVersion;
  bool gpuTimestamps = false;  // true when timestamps cover every pass (not on Mesa lavapipe)
  uint64_t deviceLocalBytes = 0;
};

}  // namespace unilight
