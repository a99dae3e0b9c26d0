// The library API for callers with their own renderer: typed technique IDs, capability checks and
// the auto policy, an Engine on the caller's own VkDevice, and the display image read by the
// caller's own commands. The caller's instance here runs the validation layer with
// synchronization validation; any message fails the test.
#include <cstring>
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "gpu_test_util.h"

namespace unilight::test {
namespace {

TEST(TechniqueIds, NamesRoundTripAndUnknownNamesAreRejected) {
  ASSERT_EQ(allTechniques().size(), 9u);
  for (Technique t : allTechniques()) {
    EXPECT_NE(t, Technique::Auto);
    EXPECT_EQ(parseTechnique(techniqueName(t)), t) << techniqueName(t);
    EXPECT_FALSE(techniqueDescription(t).empty()) << techniqueName(t);
  }
  EXPECT_EQ(techniqueName(Technique::VisibilityCompute), "visibility-compute");
  EXPECT_EQ(parseTechnique("auto"), Technique::Auto);
  EXPECT_EQ(parseTechnique("Deferred"), std::nullopt);
  EXPECT_EQ(parseTechnique(""), std::nullopt);
  EXPECT_TRUE(techniqueIsCulled(Technique::Tiled));
  EXPECT_FALSE(techniqueIsCulled(Technique::Unified));
}

class LibraryApiTest : public GpuTest {};

TEST_F(LibraryApiTest, AutoIsTheMeasuredPickOrDeferredWhereThePickCannotRun) {
  const Scene scene = makeCourtyardScene({.textureSize = 32});
  const bool cpu = engine().device().type == "CPU";
  EXPECT_EQ(engine().resolveAuto(1000, &scene), cpu ? Technique::Deferred : Technique::VisibilityCompute);
  EXPECT_EQ(engine().unsupportedReason(Technique::Auto, &scene), std::nullopt);
  EXPECT_EQ(engine().unsupportedReason(Technique::Deferred, &scene), std::nullopt);
  // Over the visibility shading pass's 24 textures: both visibility techniques refuse, auto falls back.
  Scene many = scene;
  while (many.textures.size() <= 24) many.textures.push_back(many.textures.front());
  for (Technique t : {Technique::Visibility, Technique::VisibilityCompute}) {
    const std::optional<std::string> reason = engine().unsupportedReason(t, &many);
    ASSERT_TRUE(reason.has_value()) << techniqueName(t);
    EXPECT_NE(reason->find("24 textures"), std::string::npos) << *reason;
    try {
      engine().createRenderer(many, {.technique = t, .width = 16, .height = 16});
      ADD_FAILURE() << techniqueName(t) << " took 25 textures";
    } catch (const Error& e) {
      EXPECT_EQ(e.kind(), ErrorKind::Unsupported) << e.what();
    }
  }
  EXPECT_EQ(engine().resolveAuto(1000, &many), Technique::Deferred);
  auto renderer = engine().createRenderer(many, {.width = 16, .height = 16});
  EXPECT_EQ(renderer->technique(), Technique::Deferred);
}

// The caller's side: an instance with validation (and synchronization validation) whose messages
// the test collects, and a device created through DeviceRequirements.
struct CallerDevice {
  VkInstance instance = VK_NULL_HANDLE;
  VkDebugUtilsMessengerEXT messenger = VK_NULL_HANDLE;
  VkPhysicalDevice physical = VK_NULL_HANDLE;
  VkDevice device = VK_NULL_HANDLE;
  VkQueue queue = VK_NULL_HANDLE;
  uint32_t family = 0;
  VkCommandPool pool = VK_NULL_HANDLE;
  std::mutex mutex;
  std::vector<std::string> messages;

  static VKAPI_ATTR VkBool32 VKAPI_CALL onMessage(VkDebugUtilsMessageSeverityFlagBitsEXT,
                                                  VkDebugUtilsMessageTypeFlagsEXT,
                                                  const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
    auto* self = static_cast<CallerDevice*>(user);
    std::lock_guard lock(self->mutex);
    self->messages.push_back(data->pMessage ? data->pMessage : "");
    return VK_FALSE;
  }

  CallerDevice() {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.apiVersion = VK_API_VERSION_1_3;
    const char* layer = "VK_LAYER_KHRONOS_validation";
    const char* extension = VK_EXT_DEBUG_UTILS_EXTENSION_NAME;
    VkValidationFeatureEnableEXT sync = VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT;
    VkDebugUtilsMessengerCreateInfoEXT mi{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    mi.messageSeverity = VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    mi.messageType = VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    mi.pfnUserCallback = onMessage;
    mi.pUserData = this;
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT, &mi};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = &sync;
    VkInstanceCreateInfo ici{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO, &features};
    ici.pApplicationInfo = &app;
    ici.enabledLayerCount = 1;
    ici.ppEnabledLayerNames = &layer;
    ici.enabledExtensionCount = 1;
    ici.ppEnabledExtensionNames = &extension;
    if (vkCreateInstance(&ici, nullptr, &instance) != VK_SUCCESS) throw std::runtime_error("vkCreateInstance");
    auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkCreateDebugUtilsMessengerEXT"));
    create(instance, &mi, nullptr, &messenger);
    uint32_t n = 1;
    vkEnumeratePhysicalDevices(instance, &n, &physical);  // the first device, as the tests' Engine
    uint32_t families = 0;
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, nullptr);
    std::vector<VkQueueFamilyProperties> props(families);
    vkGetPhysicalDeviceQueueFamilyProperties(physical, &families, props.data());
    while (family < families && (props[family].queueFlags & (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT)) !=
                                    (VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT))
      ++family;
    DeviceRequirements requirements(physical);
    const float priority = 1.0f;
    VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
    qci.queueFamilyIndex = family;
    qci.queueCount = 1;
    qci.pQueuePriorities = &priority;
    VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO, requirements.chain()};
    dci.queueCreateInfoCount = 1;
    dci.pQueueCreateInfos = &qci;
    dci.enabledExtensionCount = uint32_t(requirements.extensions.size());
    dci.ppEnabledExtensionNames = requirements.extensions.data();
    if (vkCreateDevice(physical, &dci, nullptr, &device) != VK_SUCCESS) throw std::runtime_error("vkCreateDevice");
    vkGetDeviceQueue(device, family, 0, &queue);
    VkCommandPoolCreateInfo pci{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pci.queueFamilyIndex = family;
    vkCreateCommandPool(device, &pci, nullptr, &pool);
  }
  ~CallerDevice() {
    vkDestroyCommandPool(device, pool, nullptr);
    vkDestroyDevice(device, nullptr);
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance, messenger, nullptr);
    vkDestroyInstance(instance, nullptr);
  }
  DeviceContext context() const { return {instance, physical, device, queue, family}; }
  std::vector<std::string> takeMessages() {
    std::lock_guard lock(mutex);
    return std::move(messages);
  }

  // The caller's own copy of an image (in GENERAL, RGBA8) into a host-visible buffer: its command
  // buffer on the shared queue, right after renderFrame returned.
  std::vector<uint8_t> copyImage(const RenderTarget& target) {
    const VkDeviceSize bytes = VkDeviceSize(target.width) * target.height * 4;
    VkBufferCreateInfo bci{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
    bci.size = bytes;
    bci.usage = VK_BUFFER_USAGE_TRANSFER_DST_BIT;
    VkBuffer buffer;
    vkCreateBuffer(device, &bci, nullptr, &buffer);
    VkMemoryRequirements req;
    vkGetBufferMemoryRequirements(device, buffer, &req);
    VkPhysicalDeviceMemoryProperties mem;
    vkGetPhysicalDeviceMemoryProperties(physical, &mem);
    uint32_t type = 0;
    const VkMemoryPropertyFlags want = VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT;
    while (!((req.memoryTypeBits >> type) & 1u) || (mem.memoryTypes[type].propertyFlags & want) != want) ++type;
    VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
    ai.allocationSize = req.size;
    ai.memoryTypeIndex = type;
    VkDeviceMemory memory;
    vkAllocateMemory(device, &ai, nullptr, &memory);
    vkBindBufferMemory(device, buffer, memory, 0);

    VkCommandBufferAllocateInfo cai{VK_STRUCTURE_TYPE_COMMAND_BUFFER_ALLOCATE_INFO};
    cai.commandPool = pool;
    cai.commandBufferCount = 1;
    VkCommandBuffer cmd;
    vkAllocateCommandBuffers(device, &cai, &cmd);
    VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
    vkBeginCommandBuffer(cmd, &bi);
    // The contract (renderer.h): the resolve pass's compute store was the image's last write.
    VkMemoryBarrier2 fromResolve{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    fromResolve.srcStageMask = VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT;
    fromResolve.srcAccessMask = VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT;
    fromResolve.dstStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    fromResolve.dstAccessMask = VK_ACCESS_2_TRANSFER_READ_BIT;
    VkDependencyInfo before{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    before.memoryBarrierCount = 1;
    before.pMemoryBarriers = &fromResolve;
    vkCmdPipelineBarrier2(cmd, &before);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {target.width, target.height, 1};
    vkCmdCopyImageToBuffer(cmd, target.image, target.layout, buffer, 1, &region);
    VkMemoryBarrier2 toHost{VK_STRUCTURE_TYPE_MEMORY_BARRIER_2};
    toHost.srcStageMask = VK_PIPELINE_STAGE_2_COPY_BIT;
    toHost.srcAccessMask = VK_ACCESS_2_TRANSFER_WRITE_BIT;
    toHost.dstStageMask = VK_PIPELINE_STAGE_2_HOST_BIT;
    toHost.dstAccessMask = VK_ACCESS_2_HOST_READ_BIT;
    VkDependencyInfo dep{VK_STRUCTURE_TYPE_DEPENDENCY_INFO};
    dep.memoryBarrierCount = 1;
    dep.pMemoryBarriers = &toHost;
    vkCmdPipelineBarrier2(cmd, &dep);
    vkEndCommandBuffer(cmd);
    VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
    si.commandBufferCount = 1;
    si.pCommandBuffers = &cmd;
    vkQueueSubmit(queue, 1, &si, VK_NULL_HANDLE);
    vkQueueWaitIdle(queue);
    std::vector<uint8_t> pixels(bytes);
    void* mapped = nullptr;
    vkMapMemory(device, memory, 0, bytes, 0, &mapped);
    std::memcpy(pixels.data(), mapped, bytes);
    vkUnmapMemory(device, memory);
    vkFreeCommandBuffers(device, pool, 1, &cmd);
    vkDestroyBuffer(device, buffer, nullptr);
    vkFreeMemory(device, memory, nullptr);
    return pixels;
  }
};

TEST_F(LibraryApiTest, EngineOnTheCallersDeviceRendersTheSameImageAndLeavesTheDeviceAlone) {
  const Scene scene = makeCourtyardScene({.textureSize = 32});
  const LightSet lights = LightSet::procedural({.count = 64, .seed = 5, .radius = 4.0f}, scene.bounds.min,
                                               scene.bounds.max);
  const RendererOptions options{.technique = Technique::Tiled, .width = 64, .height = 48};
  const Image reference = render(scene, options, *scene.camera, lights, 2);

  CallerDevice caller;
  {
    Engine external(caller.context());
    EXPECT_TRUE(external.validationMessages().empty());
    auto renderer = external.createRenderer(scene, options);
    EXPECT_EQ(renderer->technique(), Technique::Tiled);
    for (int f = 0; f < 2; ++f) renderer->renderFrame(*scene.camera, lights, f / 60.0);
    const Image image = renderer->readback();
    EXPECT_EQ(maxChannelDifference(reference, image), 0) << "same device, same technique: the same pixels";

    // The caller copies the display image on its own queue, then unilight renders again over it.
    const RenderTarget target = renderer->displayImage();
    EXPECT_EQ(target.format, VK_FORMAT_R8G8B8A8_UNORM);
    EXPECT_EQ(target.layout, VK_IMAGE_LAYOUT_GENERAL);
    ASSERT_EQ(target.width, 64u);
    ASSERT_EQ(target.height, 48u);
    EXPECT_EQ(caller.copyImage(target), image.rgba) << "displayImage() holds readback()'s pixels";
    renderer->renderFrame(*scene.camera, lights, 2 / 60.0);
    EXPECT_EQ(caller.copyImage(target), renderer->readback().rgba);
  }
  // The engine is gone and the caller's device still works: its queue takes a submission.
  EXPECT_EQ(vkQueueWaitIdle(caller.queue), VK_SUCCESS);
  const std::vector<std::string> messages = caller.takeMessages();
  EXPECT_TRUE(messages.empty()) << messages.size() << " validation message(s), first: " << messages.front();
}

TEST(DeviceContextErrors, MissingHandlesAreNamed) {
  try {
    Engine engine(DeviceContext{});
    ADD_FAILURE() << "an empty DeviceContext was accepted";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::InvalidArgument);
    EXPECT_NE(std::string(e.what()).find("instance"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace unilight::test
