// TEMPORARY, deleted when branch `lib` lands the API of /work/notes/api-contract.md: the contract's
// names in unilight::view (where they shadow the library's older ones), built on today's API so
// the viewer runs end to end before then. The shim Engine renders on its own headless device and
// copies each frame's readback() into an image on the viewer's device; the real one renders there.
#pragma once

#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <vulkan/vulkan.h>

#include <unilight/unilight.h>

namespace unilight::view {

enum class Technique : uint32_t { Auto, Vertex, Normalmap, Unified, UnifiedCulled, Tiled, Clustered,
                                  Deferred, Visibility, VisibilityCompute };
std::string_view techniqueName(Technique);
std::optional<Technique> parseTechnique(std::string_view);
std::span<const Technique> allTechniques();
std::string_view techniqueDescription(Technique);
bool techniqueIsCulled(Technique);

struct DeviceContext {
  VkInstance instance = VK_NULL_HANDLE;
  VkPhysicalDevice physicalDevice = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t queueFamily = 0;
  PFN_vkGetInstanceProcAddr getInstanceProcAddr = nullptr;
};

class DeviceRequirements {
 public:
  explicit DeviceRequirements(VkPhysicalDevice physicalDevice);
  const void* chain() const { return &f2_; }
  std::vector<const char*> extensions;

 private:
  VkPhysicalDeviceVulkan13Features f13_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_3_FEATURES};
  VkPhysicalDeviceVulkan12Features f12_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_2_FEATURES};
  VkPhysicalDeviceVulkan11Features f11_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_VULKAN_1_1_FEATURES};
  VkPhysicalDeviceFeatures2 f2_{VK_STRUCTURE_TYPE_PHYSICAL_DEVICE_FEATURES_2};
};

struct RenderTarget {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFormat format = VK_FORMAT_R8G8B8A8_UNORM;
  VkImageLayout layout = VK_IMAGE_LAYOUT_GENERAL;
  uint32_t width = 0, height = 0;
};

struct RendererOptions {
  Technique technique = Technique::Auto;
  uint32_t width = 1280;
  uint32_t height = 720;
  bool specular = false;
  float ambient = 0.0f;
  float exposure = 1.0f;
  float lightThreshold = kDefaultLightThreshold;
  uint32_t lightsPerPass = 4;
  ViewMode view = ViewMode::Lit;
  uint64_t initialListCapacity = 0;
  uint64_t maxLights = 0;
};

class Renderer {
 public:
  Renderer(std::unique_ptr<unilight::Renderer> inner, Technique technique, const DeviceContext& device,
           uint32_t width, uint32_t height);
  ~Renderer();
  FrameStats renderFrame(const Camera& camera, const LightSet& lights, double timeSeconds);
  Image readback() { return inner_->readback(); }
  LightCountStats lightCountStats() { return inner_->lightCountStats(); }
  std::vector<std::pair<std::string, uint64_t>> memoryUsage() const { return inner_->memoryUsage(); }
  Technique technique() const { return technique_; }
  RenderTarget displayImage() const { return target_; }

 private:
  std::unique_ptr<unilight::Renderer> inner_;
  Technique technique_;
  DeviceContext device_;
  RenderTarget target_;
  VkDeviceMemory imageMemory_ = VK_NULL_HANDLE, stagingMemory_ = VK_NULL_HANDLE;
  VkBuffer staging_ = VK_NULL_HANDLE;
  void* mapped_ = nullptr;
  VkCommandPool pool_ = VK_NULL_HANDLE;
  VkCommandBuffer cmd_ = VK_NULL_HANDLE;
  VkFence fence_ = VK_NULL_HANDLE;
};

class Engine {
 public:
  explicit Engine(const DeviceContext& external);
  const DeviceInfo& device() const { return inner_.device(); }
  std::optional<std::string> unsupportedReason(Technique t, const Scene* scene = nullptr) const;
  Technique resolveAuto(uint64_t lightCount, const Scene* scene = nullptr) const;
  std::unique_ptr<Renderer> createRenderer(const Scene& scene, const RendererOptions& options);
  std::vector<std::string> validationMessages() const { return inner_.validationMessages(); }

 private:
  DeviceContext external_;
  unilight::Engine inner_;
};

}  // namespace unilight::view
