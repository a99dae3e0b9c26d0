// Dear ImGui on the viewer's window and device, through Debian's libimgui backends (GLFW for
// input, Vulkan for drawing inside the swapchain's render pass). One ImGui context per viewer.
#pragma once

#include <vulkan/vulkan.h>

struct GLFWwindow;

namespace unilight::view {

class Swapchain;
class VulkanContext;

class ImGuiLayer {
 public:
  // uploadCommands: an idle command buffer to upload the font atlas with (waited for).
  ImGuiLayer(const VulkanContext& context, GLFWwindow* window, const Swapchain& swapchain,
             VkCommandBuffer uploadCommands);
  ~ImGuiLayer();
  ImGuiLayer(const ImGuiLayer&) = delete;
  ImGuiLayer& operator=(const ImGuiLayer&) = delete;

  void beginFrame();
  // Ends the frame and records its draw commands; call inside the render pass.
  void record(VkCommandBuffer cmd);
  // Ends a frame that will not be drawn (the swapchain was out of date).
  void discardFrame();
  void onSwapchainRecreated(const Swapchain& swapchain);

  bool wantsMouse() const;
  bool wantsKeyboard() const;

 private:
  void release();
  VkDevice device_ = VK_NULL_HANDLE;
  VkDescriptorPool pool_ = VK_NULL_HANDLE;
  bool glfwInitialized_ = false, vulkanInitialized_ = false;
};

}  // namespace unilight::view
