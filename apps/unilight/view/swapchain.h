// The window's swapchain and the one render pass the UI draws in over its images. The scene is
// blitted into a swapchain image first (transfer), then the render pass loads it and ImGui draws
// on top; so the images are colour attachments, transfer destinations (blit) and transfer sources
// (screenshots).
#pragma once

#include <cstdint>
#include <vector>

#include <vulkan/vulkan.h>

namespace unilight::view {

class VulkanContext;

struct SwapchainImage {
  VkImage image = VK_NULL_HANDLE;
  VkImageView view = VK_NULL_HANDLE;
  VkFramebuffer framebuffer = VK_NULL_HANDLE;
  VkSemaphore renderDone = VK_NULL_HANDLE;  // per image: a presented image's semaphore is free once it is re-acquired
};

class Swapchain {
 public:
  Swapchain(const VulkanContext& context, uint32_t width, uint32_t height, bool vsync);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // For a new window size or present mode; waits for the device to be idle first.
  void recreate(uint32_t width, uint32_t height, bool vsync);

  VkSwapchainKHR handle() const { return swapchain_; }
  VkFormat format() const { return format_; }
  // True for B8G8R8A8 images: a screenshot swaps red and blue back.
  bool bgra() const { return format_ == VK_FORMAT_B8G8R8A8_UNORM; }
  VkExtent2D extent() const { return extent_; }
  VkRenderPass renderPass() const { return renderPass_; }
  VkPresentModeKHR presentMode() const { return presentMode_; }
  uint32_t minImageCount() const { return minImageCount_; }
  uint32_t imageCount() const { return uint32_t(images_.size()); }
  const SwapchainImage& image(uint32_t index) const { return images_[index]; }

 private:
  void build(uint32_t width, uint32_t height, bool vsync);
  void destroyImages();

  VkPhysicalDevice physical_ = VK_NULL_HANDLE;
  VkDevice device_ = VK_NULL_HANDLE;
  VkSurfaceKHR surface_ = VK_NULL_HANDLE;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkColorSpaceKHR colorSpace_ = VK_COLOR_SPACE_SRGB_NONLINEAR_KHR;
  VkExtent2D extent_{};
  VkPresentModeKHR presentMode_ = VK_PRESENT_MODE_FIFO_KHR;
  uint32_t minImageCount_ = 2;
  VkRenderPass renderPass_ = VK_NULL_HANDLE;
  std::vector<SwapchainImage> images_;
};

}  // namespace unilight::view
