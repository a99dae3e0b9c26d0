// TEMPORARY: see api_shim.h.
#if !__has_include(<unilight/technique.h>)
#include "api_shim.h"

#include <cstring>

#include "vk_util.h"

namespace unilight::view {
namespace {
constexpr Technique kAll[] = {Technique::Vertex,     Technique::Normalmap, Technique::Unified,
                              Technique::UnifiedCulled, Technique::Tiled, Technique::Clustered,
                              Technique::Deferred,   Technique::Visibility, Technique::VisibilityCompute};
constexpr std::string_view kNames[] = {"auto",  "vertex",    "normalmap", "unified",    "unified-culled",
                                       "tiled", "clustered", "deferred",  "visibility", "visibility-compute"};
}  // namespace

std::string_view techniqueName(Technique t) { return kNames[uint32_t(t)]; }
std::optional<Technique> parseTechnique(std::string_view name) {
  for (uint32_t i = 0; i < 10; ++i)
    if (kNames[i] == name) return Technique(i);
  return std::nullopt;
}
std::span<const Technique> allTechniques() { return kAll; }
std::string_view techniqueDescription(Technique t) {
  static std::vector<std::string> descriptions;
  if (descriptions.empty())
    for (std::string_view n : kNames) descriptions.push_back(n == "auto" ? "auto" : unilight::techniqueDescription(std::string(n)));
  return descriptions[uint32_t(t)];
}

bool techniqueIsCulled(Technique t) { return t != Technique::Auto && unilight::techniqueIsCulled(std::string(techniqueName(t))); }

DeviceRequirements::DeviceRequirements(VkPhysicalDevice) {
  f13_.synchronization2 = VK_TRUE;
  f13_.dynamicRendering = VK_TRUE;
  f12_.pNext = &f13_;
  f11_.pNext = &f12_;
  f2_.pNext = &f11_;
}

Engine::Engine(const DeviceContext& external) : external_(external), inner_(EngineOptions{"", false}) {}

std::optional<std::string> Engine::unsupportedReason(Technique, const Scene*) const { return std::nullopt; }
Technique Engine::resolveAuto(uint64_t, const Scene*) const {
  return *parseTechnique(recommendedTechnique(inner_.device()));
}

std::unique_ptr<Renderer> Engine::createRenderer(const Scene& scene, const RendererOptions& o) {
  unilight::RendererOptions ro;
  Technique t = o.technique == Technique::Auto ? resolveAuto(0) : o.technique;
  ro.technique = std::string(techniqueName(t));
  ro.width = o.width;
  ro.height = o.height;
  ro.specular = o.specular;
  ro.ambient = o.ambient;
  ro.exposure = o.exposure;
  ro.lightThreshold = o.lightThreshold;
  ro.lightsPerPass = o.lightsPerPass;
  ro.view = o.view;
  return std::make_unique<Renderer>(inner_.createRenderer(scene, ro), t, external_, o.width, o.height);
}

Renderer::Renderer(std::unique_ptr<unilight::Renderer> inner, Technique technique, const DeviceContext& d,
                   uint32_t width, uint32_t height)
    : inner_(std::move(inner)), technique_(technique), device_(d) {
  VkDevice dev = d.device;
  target_.width = width;
  target_.height = height;
  VkImageCreateInfo ici{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ici.imageType = VK_IMAGE_TYPE_2D;
  ici.format = VK_FORMAT_R8G8B8A8_UNORM;
  ici.extent = {width, height, 1};
  ici.mipLevels = 1;
  ici.arrayLayers = 1;
  ici.samples = VK_SAMPLE_COUNT_1_BIT;
  ici.tiling = VK_IMAGE_TILING_OPTIMAL;
  ici.usage = VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  vkCheck(vkCreateImage(dev, &ici, nullptr, &target_.image), "shim vkCreateImage");
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(dev, target_.image, &req);
  VkMemoryAllocateInfo mai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = findMemoryType(d.physicalDevice, req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  vkCheck(vkAllocateMemory(dev, &mai, nullptr, &imageMemory_), "shim alloc");
  vkBindImageMemory(dev, target_.image, imageMemory_, 0);
  VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bci.size = VkDeviceSize(width) * height * 4;
  bci.usage = VK_BUFFER_USAGE_TRANSFER_SRC_BIT;
  vkCheck(vkCreateBuffer(dev, &bci, nullptr, &staging_), "shim buffer");
  vkGetBufferMemoryRequirements(dev, staging_, &req);
  mai.allocationSize = req.size;
  mai.memoryTypeIndex = findMemoryType(d.physicalDevice, req.memoryTypeBits,
                                       VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT);
  vkCheck(vkAllocateMemory(dev, &mai, nullptr, &stagingMemory_), "shim alloc");
  vkBindBufferMemory(dev, staging_, stagingMemory_, 0);
  vkMapMemory(dev, stagingMemory_, 0, VK_WHOLE_SIZE, 0, &mapped_);
  VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
  pci.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
  pci.queueFamilyIndex = d.queueFamily;
  vkCreateCommandPool(dev, &pci, nullptr, &pool_);
  VkCommandBufferAllocateInfo ai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
  ai.commandPool = pool_;
  ai.level = VK_COMMAND_BUFFER_LEVEL_PRIMARY;
  ai.commandBufferCount = 1;
  vkAllocateCommandBuffers(dev, &ai, &cmd_);
  VkFenceCreateInfo fci{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
  vkCreateFence(dev, &fci, nullptr, &fence_);
}

Renderer::~Renderer() {
  VkDevice dev = device_.device;
  vkDeviceWaitIdle(dev);
  vkDestroyFence(dev, fence_, nullptr);
  vkDestroyCommandPool(dev, pool_, nullptr);
  vkDestroyBuffer(dev, staging_, nullptr);
  vkFreeMemory(dev, stagingMemory_, nullptr);
  vkDestroyImage(dev, target_.image, nullptr);
  vkFreeMemory(dev, imageMemory_, nullptr);
}

FrameStats Renderer::renderFrame(const Camera& camera, const LightSet& lights, double t) {
  FrameStats stats = inner_->renderFrame(camera, lights, t);
  Image image = inner_->readback();
  std::memcpy(mapped_, image.rgba.data(), image.rgba.size());
  vkResetCommandBuffer(cmd_, 0);
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  vkBeginCommandBuffer(cmd_, &bi);
  imageBarrier(cmd_, target_.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_GENERAL,
               VK_PIPELINE_STAGE_2_ALL_COMMANDS_BIT, VK_ACCESS_2_NONE, VK_PIPELINE_STAGE_2_COPY_BIT,
               VK_ACCESS_2_TRANSFER_WRITE_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {target_.width, target_.height, 1};
  vkCmdCopyBufferToImage(cmd_, staging_, target_.image, VK_IMAGE_LAYOUT_GENERAL, 1, &region);
  vkEndCommandBuffer(cmd_);
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd_;
  vkCheck(vkQueueSubmit(device_.queue, 1, &si, fence_), "shim submit");
  vkWaitForFences(device_.device, 1, &fence_, VK_TRUE, UINT64_MAX);
  vkResetFences(device_.device, 1, &fence_);
  return stats;
}

}  // namespace unilight::view
#endif
