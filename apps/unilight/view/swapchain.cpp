#include "swapchain.h"

#include <algorithm>

#include <fmt/format.h>

#include "vk_util.h"
#include "vulkan_context.h"

namespace unilight::view {
namespace {

// The display image holds sRGB-encoded bytes in a UNORM image: a blit into a UNORM swapchain image
// keeps them as they are. An _SRGB swapchain would encode them a second time.
VkSurfaceFormatKHR chooseFormat(VkPhysicalDevice physical, VkSurfaceKHR surface) {
  uint32_t n = 0;
  vkCheck(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &n, nullptr), "vkGetPhysicalDeviceSurfaceFormatsKHR");
  std::vector<VkSurfaceFormatKHR> formats(n);
  vkCheck(vkGetPhysicalDeviceSurfaceFormatsKHR(physical, surface, &n, formats.data()),
          "vkGetPhysicalDeviceSurfaceFormatsKHR");
  for (VkFormat wanted : {VK_FORMAT_B8G8R8A8_UNORM, VK_FORMAT_R8G8B8A8_UNORM})
    for (const VkSurfaceFormatKHR& f : formats)
      if (f.format == wanted && f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) return f;
  std::string offered;
  for (const VkSurfaceFormatKHR& f : formats) offered += fmt::format(" {}", int(f.format));
  throw Error(ErrorKind::Unsupported,
              fmt::format("the window offers no B8G8R8A8_UNORM or R8G8B8A8_UNORM swapchain format (VkFormat:{})",
                          offered));
}

VkPresentModeKHR choosePresentMode(VkPhysicalDevice physical, VkSurfaceKHR surface, bool vsync) {
  if (vsync) return VK_PRESENT_MODE_FIFO_KHR;  // always supported
  uint32_t n = 0;
  vkCheck(vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface, &n, nullptr),
          "vkGetPhysicalDeviceSurfacePresentModesKHR");
  std::vector<VkPresentModeKHR> modes(n);
  vkCheck(vkGetPhysicalDeviceSurfacePresentModesKHR(physical, surface, &n, modes.data()),
          "vkGetPhysicalDeviceSurfacePresentModesKHR");
  for (VkPresentModeKHR wanted : {VK_PRESENT_MODE_IMMEDIATE_KHR, VK_PRESENT_MODE_MAILBOX_KHR})
    if (std::find(modes.begin(), modes.end(), wanted) != modes.end()) return wanted;
  return VK_PRESENT_MODE_FIFO_KHR;
}

}  // namespace

Swapchain::Swapchain(const VulkanContext& context, uint32_t width, uint32_t height, bool vsync)
    : physical_(context.physicalDevice()), device_(context.device()), surface_(context.surface()) {
  VkSurfaceFormatKHR surfaceFormat = chooseFormat(physical_, surface_);
  format_ = surfaceFormat.format;
  colorSpace_ = surfaceFormat.colorSpace;

  // The scene blit and screenshot copies are outside the pass, with their own barriers; the pass
  // only loads the image, draws the UI and hands it to the presentation engine.
  VkAttachmentDescription color{};
  color.format = format_;
  color.samples = VK_SAMPLE_COUNT_1_BIT;
  color.loadOp = VK_ATTACHMENT_LOAD_OP_LOAD;
  color.storeOp = VK_ATTACHMENT_STORE_OP_STORE;
  color.stencilLoadOp = VK_ATTACHMENT_LOAD_OP_DONT_CARE;
  color.stencilStoreOp = VK_ATTACHMENT_STORE_OP_DONT_CARE;
  color.initialLayout = VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL;
  color.finalLayout = VK_IMAGE_LAYOUT_PRESENT_SRC_KHR;
  VkAttachmentReference ref{0, VK_IMAGE_LAYOUT_COLOR_ATTACHMENT_OPTIMAL};
  VkSubpassDescription subpass{};
  subpass.pipelineBindPoint = VK_PIPELINE_BIND_POINT_GRAPHICS;
  subpass.colorAttachmentCount = 1;
  subpass.pColorAttachments = &ref;
  VkSubpassDependency dependency{};
  dependency.srcSubpass = VK_SUBPASS_EXTERNAL;
  dependency.dstSubpass = 0;
  dependency.srcStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependency.dstStageMask = VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT;
  dependency.srcAccessMask = VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  dependency.dstAccessMask = VK_ACCESS_COLOR_ATTACHMENT_READ_BIT | VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT;
  VkRenderPassCreateInfo rpci{VK_STRUCTURE_TYPE_RENDER_PASS_CREATE_INFO};
  rpci.attachmentCount = 1;
  rpci.pAttachments = &color;
  rpci.subpassCount = 1;
  rpci.pSubpasses = &subpass;
  rpci.dependencyCount = 1;
  rpci.pDependencies = &dependency;
  vkCheck(vkCreateRenderPass(device_, &rpci, nullptr, &renderPass_), "vkCreateRenderPass (UI)");
  try {
    build(width, height, vsync);
  } catch (...) {
    destroyImages();
    vkDestroyRenderPass(device_, renderPass_, nullptr);
    throw;
  }
}

Swapchain::~Swapchain() {
  vkDeviceWaitIdle(device_);
  destroyImages();
  if (swapchain_) vkDestroySwapchainKHR(device_, swapchain_, nullptr);
  vkDestroyRenderPass(device_, renderPass_, nullptr);
}

void Swapchain::recreate(uint32_t width, uint32_t height, bool vsync) {
  vkCheck(vkDeviceWaitIdle(device_), "vkDeviceWaitIdle");
  destroyImages();
  build(width, height, vsync);
}

void Swapchain::build(uint32_t width, uint32_t height, bool vsync) {
  VkSurfaceCapabilitiesKHR caps;
  vkCheck(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(physical_, surface_, &caps),
          "vkGetPhysicalDeviceSurfaceCapabilitiesKHR");
  if (caps.currentExtent.width != UINT32_MAX) {
    extent_ = caps.currentExtent;
  } else {
    extent_.width = std::clamp(width, caps.minImageExtent.width, caps.maxImageExtent.width);
    extent_.height = std::clamp(height, caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT) ||
      !(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_SRC_BIT))
    throw Error(ErrorKind::Unsupported, "the window's swapchain images cannot be blitted to and read back");
  presentMode_ = choosePresentMode(physical_, surface_, vsync);
  minImageCount_ = caps.minImageCount + 1;
  if (caps.maxImageCount) minImageCount_ = std::min(minImageCount_, caps.maxImageCount);

  VkSwapchainCreateInfoKHR sci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  sci.surface = surface_;
  sci.minImageCount = minImageCount_;
  sci.imageFormat = format_;
  sci.imageColorSpace = colorSpace_;
  sci.imageExtent = extent_;
  sci.imageArrayLayers = 1;
  sci.imageUsage =
      VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT | VK_IMAGE_USAGE_TRANSFER_SRC_BIT;
  sci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  sci.preTransform = (caps.supportedTransforms & VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR)
                         ? VK_SURFACE_TRANSFORM_IDENTITY_BIT_KHR
                         : caps.currentTransform;
  sci.compositeAlpha = (caps.supportedCompositeAlpha & VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR)
                           ? VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR
                           : VkCompositeAlphaFlagBitsKHR(caps.supportedCompositeAlpha & -caps.supportedCompositeAlpha);
  sci.presentMode = presentMode_;
  sci.clipped = VK_TRUE;
  VkSwapchainKHR old = swapchain_;
  sci.oldSwapchain = old;
  VkResult r = vkCreateSwapchainKHR(device_, &sci, nullptr, &swapchain_);
  if (old) vkDestroySwapchainKHR(device_, old, nullptr);
  if (r != VK_SUCCESS) swapchain_ = VK_NULL_HANDLE;
  vkCheck(r, "vkCreateSwapchainKHR");

  uint32_t n = 0;
  vkCheck(vkGetSwapchainImagesKHR(device_, swapchain_, &n, nullptr), "vkGetSwapchainImagesKHR");
  std::vector<VkImage> images(n);
  vkCheck(vkGetSwapchainImagesKHR(device_, swapchain_, &n, images.data()), "vkGetSwapchainImagesKHR");
  for (VkImage image : images) {
    SwapchainImage& s = images_.emplace_back();
    s.image = image;
    VkImageViewCreateInfo vci{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
    vci.image = image;
    vci.viewType = VK_IMAGE_VIEW_TYPE_2D;
    vci.format = format_;
    vci.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
    vkCheck(vkCreateImageView(device_, &vci, nullptr, &s.view), "vkCreateImageView (swapchain)");
    VkFramebufferCreateInfo fci{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
    fci.renderPass = renderPass_;
    fci.attachmentCount = 1;
    fci.pAttachments = &s.view;
    fci.width = extent_.width;
    fci.height = extent_.height;
    fci.layers = 1;
    vkCheck(vkCreateFramebuffer(device_, &fci, nullptr, &s.framebuffer), "vkCreateFramebuffer (swapchain)");
    VkSemaphoreCreateInfo semaphoreInfo{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
    vkCheck(vkCreateSemaphore(device_, &semaphoreInfo, nullptr, &s.renderDone), "vkCreateSemaphore");
  }
}

void Swapchain::destroyImages() {
  for (SwapchainImage& s : images_) {
    if (s.renderDone) vkDestroySemaphore(device_, s.renderDone, nullptr);
    if (s.framebuffer) vkDestroyFramebuffer(device_, s.framebuffer, nullptr);
    if (s.view) vkDestroyImageView(device_, s.view, nullptr);
  }
  images_.clear();
}

}  // namespace unilight::view
