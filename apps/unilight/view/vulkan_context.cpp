#include "vulkan_context.h"

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <optional>

#include <fmt/format.h>

#include "vk_util.h"
#include "window.h"

namespace unilight::view {
namespace {

VKAPI_ATTR VkBool32 VKAPI_CALL onValidationMessage(VkDebugUtilsMessageSeverityFlagBitsEXT severity,
                                                   VkDebugUtilsMessageTypeFlagsEXT,
                                                   const VkDebugUtilsMessengerCallbackDataEXT* data, void* user) {
  const char* level = (severity & VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT) ? "error" : "warning";
  std::string message = fmt::format("[{}] {}", level, data->pMessage ? data->pMessage : "");
  std::fprintf(stderr, "validation: %s\n", message.c_str());
  static_cast<VulkanContext*>(user)->addValidationMessage(std::move(message));
  return VK_FALSE;
}

bool hasLayer(const char* name) {
  uint32_t n = 0;
  vkEnumerateInstanceLayerProperties(&n, nullptr);
  std::vector<VkLayerProperties> props(n);
  vkEnumerateInstanceLayerProperties(&n, props.data());
  return std::any_of(props.begin(), props.end(),
                     [&](const VkLayerProperties& p) { return std::strcmp(p.layerName, name) == 0; });
}

// A queue family that draws, computes, has timestamps (the engine's frame timer) and presents.
std::optional<uint32_t> usableQueueFamily(VkPhysicalDevice physical, VkSurfaceKHR surface) {
  uint32_t count = 0;
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, nullptr);
  std::vector<VkQueueFamilyProperties> families(count);
  vkGetPhysicalDeviceQueueFamilyProperties(physical, &count, families.data());
  const VkQueueFlags need = VK_QUEUE_GRAPHICS_BIT | VK_QUEUE_COMPUTE_BIT;
  for (uint32_t i = 0; i < count; ++i) {
    VkBool32 present = VK_FALSE;
    vkGetPhysicalDeviceSurfaceSupportKHR(physical, i, surface, &present);
    if ((families[i].queueFlags & need) == need && families[i].timestampValidBits > 0 && present) return i;
  }
  return std::nullopt;
}

}  // namespace

VulkanContext::VulkanContext(GLFWwindow* window, const std::string& selector, bool validation) {
  try {
    VkApplicationInfo app{VK_STRUCTURE_TYPE_APPLICATION_INFO};
    app.pApplicationName = "unilight view";
    app.pEngineName = "unilight";
    app.apiVersion = VK_API_VERSION_1_3;
    std::vector<const char*> extensions = Window::requiredInstanceExtensions(), layers;
    // Synchronization validation on top of the core checks, as the library's tests run.
    VkValidationFeatureEnableEXT enables[] = {VK_VALIDATION_FEATURE_ENABLE_SYNCHRONIZATION_VALIDATION_EXT};
    VkValidationFeaturesEXT features{VK_STRUCTURE_TYPE_VALIDATION_FEATURES_EXT};
    features.enabledValidationFeatureCount = 1;
    features.pEnabledValidationFeatures = enables;
    VkDebugUtilsMessengerCreateInfoEXT messengerInfo{VK_STRUCTURE_TYPE_DEBUG_UTILS_MESSENGER_CREATE_INFO_EXT};
    messengerInfo.messageSeverity =
        VK_DEBUG_UTILS_MESSAGE_SEVERITY_WARNING_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_SEVERITY_ERROR_BIT_EXT;
    messengerInfo.messageType =
        VK_DEBUG_UTILS_MESSAGE_TYPE_GENERAL_BIT_EXT | VK_DEBUG_UTILS_MESSAGE_TYPE_VALIDATION_BIT_EXT;
    messengerInfo.pfnUserCallback = onValidationMessage;
    messengerInfo.pUserData = this;
    features.pNext = &messengerInfo;
    if (validation) {
      if (!hasLayer("VK_LAYER_KHRONOS_validation"))
        throw Error(ErrorKind::Unsupported,
                    "--validation: VK_LAYER_KHRONOS_validation is not installed (Debian: vulkan-validationlayers)");
      layers.push_back("VK_LAYER_KHRONOS_validation");
      extensions.push_back(VK_EXT_DEBUG_UTILS_EXTENSION_NAME);
    }
    VkInstanceCreateInfo ci{VK_STRUCTURE_TYPE_INSTANCE_CREATE_INFO};
    ci.pNext = validation ? &features : nullptr;
    ci.pApplicationInfo = &app;
    ci.enabledLayerCount = uint32_t(layers.size());
    ci.ppEnabledLayerNames = layers.data();
    ci.enabledExtensionCount = uint32_t(extensions.size());
    ci.ppEnabledExtensionNames = extensions.data();
    vkCheck(vkCreateInstance(&ci, nullptr, &instance_), "vkCreateInstance");
    if (validation) {
      auto create = reinterpret_cast<PFN_vkCreateDebugUtilsMessengerEXT>(
          vkGetInstanceProcAddr(instance_, "vkCreateDebugUtilsMessengerEXT"));
      vkCheck(create(instance_, &messengerInfo, nullptr, &messenger_), "vkCreateDebugUtilsMessengerEXT");
    }
    vkCheck(glfwCreateWindowSurface(instance_, window, nullptr, &surface_), "glfwCreateWindowSurface");
    pickPhysicalDevice(selector);
  } catch (...) {
    release();
    throw;
  }
}

void VulkanContext::pickPhysicalDevice(const std::string& selector) {
  uint32_t count = 0;
  vkCheck(vkEnumeratePhysicalDevices(instance_, &count, nullptr), "vkEnumeratePhysicalDevices");
  std::vector<VkPhysicalDevice> devices(count);
  vkCheck(vkEnumeratePhysicalDevices(instance_, &count, devices.data()), "vkEnumeratePhysicalDevices");
  if (devices.empty()) throw Error(ErrorKind::Unsupported, "no Vulkan device found");

  const bool byIndex = !selector.empty() && std::all_of(selector.begin(), selector.end(), ::isdigit);
  int bestScore = -1;
  std::string rejected;
  for (uint32_t i = 0; i < count; ++i) {
    VkPhysicalDeviceProperties props;
    vkGetPhysicalDeviceProperties(devices[i], &props);
    if (byIndex ? std::to_string(i) != selector
                : !selector.empty() && std::string(props.deviceName).find(selector) == std::string::npos)
      continue;
    std::optional<uint32_t> family = usableQueueFamily(devices[i], surface_);
    if (props.apiVersion < VK_API_VERSION_1_3 || !family) {
      rejected += fmt::format(" {} ({})", props.deviceName,
                              !family ? "no queue that draws, computes and presents to this window" : "not Vulkan 1.3");
      continue;
    }
    int score = props.deviceType == VK_PHYSICAL_DEVICE_TYPE_DISCRETE_GPU     ? 3
                : props.deviceType == VK_PHYSICAL_DEVICE_TYPE_INTEGRATED_GPU ? 2
                                                                             : 1;
    if (score > bestScore) {
      bestScore = score;
      physical_ = devices[i];
      queueFamily_ = *family;
      deviceName_ = props.deviceName;
    }
  }
  if (!physical_) {
    if (!selector.empty() && rejected.empty())
      throw Error(ErrorKind::InvalidArgument,
                  fmt::format("--device {}: no such device (see 'unilight devices')", selector));
    throw Error(ErrorKind::Unsupported, fmt::format("no Vulkan device can show the viewer:{}", rejected));
  }
}

void VulkanContext::createDevice(const void* featureChain, std::vector<const char*> extensions) {
  extensions.push_back(VK_KHR_SWAPCHAIN_EXTENSION_NAME);
  float priority = 1.0f;
  VkDeviceQueueCreateInfo qci{VK_STRUCTURE_TYPE_DEVICE_QUEUE_CREATE_INFO};
  qci.queueFamilyIndex = queueFamily_;
  qci.queueCount = 1;
  qci.pQueuePriorities = &priority;
  VkDeviceCreateInfo dci{VK_STRUCTURE_TYPE_DEVICE_CREATE_INFO};
  dci.pNext = featureChain;
  dci.queueCreateInfoCount = 1;
  dci.pQueueCreateInfos = &qci;
  dci.enabledExtensionCount = uint32_t(extensions.size());
  dci.ppEnabledExtensionNames = extensions.data();
  vkCheck(vkCreateDevice(physical_, &dci, nullptr, &device_), "vkCreateDevice");
  vkGetDeviceQueue(device_, queueFamily_, 0, &queue_);
}

VulkanContext::~VulkanContext() { release(); }

void VulkanContext::release() {
  if (device_) {
    vkDeviceWaitIdle(device_);
    vkDestroyDevice(device_, nullptr);
    device_ = VK_NULL_HANDLE;
  }
  if (surface_) vkDestroySurfaceKHR(instance_, surface_, nullptr);
  surface_ = VK_NULL_HANDLE;
  if (messenger_) {
    auto destroy = reinterpret_cast<PFN_vkDestroyDebugUtilsMessengerEXT>(
        vkGetInstanceProcAddr(instance_, "vkDestroyDebugUtilsMessengerEXT"));
    destroy(instance_, messenger_, nullptr);
    messenger_ = VK_NULL_HANDLE;
  }
  if (instance_) vkDestroyInstance(instance_, nullptr);
  instance_ = VK_NULL_HANDLE;
}

std::vector<std::string> VulkanContext::validationMessages() const {
  std::lock_guard lock(messagesMutex_);
  return messages_;
}

void VulkanContext::addValidationMessage(std::string message) {
  std::lock_guard lock(messagesMutex_);
  messages_.push_back(std::move(message));
}

}  // namespace unilight::view
