#include "imgui_layer.h"

#include <cstdio>

#include <imgui.h>
#include <backends/imgui_impl_glfw.h>
#include <backends/imgui_impl_vulkan.h>

#include "swapchain.h"
#include "vk_util.h"
#include "vulkan_context.h"

namespace unilight::view {
namespace {

void checkImGuiVk(VkResult r) {
  if (r != VK_SUCCESS && r != VK_SUBOPTIMAL_KHR) std::fprintf(stderr, "unilight view: ImGui Vulkan backend: %s\n", vkResultName(r));
}

// The font atlas goes up once, through the viewer's command buffer, before the first frame.
void uploadFonts(const VulkanContext& context, VkCommandBuffer cmd) {
  VkCommandBufferBeginInfo bi{VK_STRUCTURE_TYPE_COMMAND_BUFFER_BEGIN_INFO};
  bi.flags = VK_COMMAND_BUFFER_USAGE_ONE_TIME_SUBMIT_BIT;
  vkCheck(vkBeginCommandBuffer(cmd, &bi), "vkBeginCommandBuffer (fonts)");
  ImGui_ImplVulkan_CreateFontsTexture(cmd);
  vkCheck(vkEndCommandBuffer(cmd), "vkEndCommandBuffer (fonts)");
  VkSubmitInfo si{VK_STRUCTURE_TYPE_SUBMIT_INFO};
  si.commandBufferCount = 1;
  si.pCommandBuffers = &cmd;
  vkCheck(vkQueueSubmit(context.queue(), 1, &si, VK_NULL_HANDLE), "vkQueueSubmit (fonts)");
  vkCheck(vkQueueWaitIdle(context.queue()), "vkQueueWaitIdle (fonts)");
  ImGui_ImplVulkan_DestroyFontUploadObjects();
}

}  // namespace

ImGuiLayer::ImGuiLayer(const VulkanContext& context, GLFWwindow* window, const Swapchain& swapchain,
                       VkCommandBuffer uploadCommands)
    : device_(context.device()) {
  IMGUI_CHECKVERSION();
  ImGui::CreateContext();
  ImGuiIO& io = ImGui::GetIO();
  io.IniFilename = nullptr;  // no imgui.ini left in the working directory
  ImGui::StyleColorsDark();
  try {
    glfwInitialized_ = ImGui_ImplGlfw_InitForVulkan(window, /*install_callbacks=*/true);
    if (!glfwInitialized_) throw Error(ErrorKind::Vulkan, "ImGui's GLFW backend failed to start");

    // The backend needs one combined image sampler (its font); a few spare sets cost nothing.
    VkDescriptorPoolSize size{VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, 8};
    VkDescriptorPoolCreateInfo dpci{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
    dpci.flags = VK_DESCRIPTOR_POOL_CREATE_FREE_DESCRIPTOR_SET_BIT;
    dpci.maxSets = 8;
    dpci.poolSizeCount = 1;
    dpci.pPoolSizes = &size;
    vkCheck(vkCreateDescriptorPool(device_, &dpci, nullptr, &pool_), "vkCreateDescriptorPool (ImGui)");

    ImGui_ImplVulkan_InitInfo info{};
    info.Instance = context.instance();
    info.PhysicalDevice = context.physicalDevice();
    info.Device = context.device();
    info.QueueFamily = context.queueFamily();
    info.Queue = context.queue();
    info.DescriptorPool = pool_;
    info.Subpass = 0;
    info.MinImageCount = swapchain.minImageCount();
    info.ImageCount = swapchain.imageCount();
    info.MSAASamples = VK_SAMPLE_COUNT_1_BIT;
    info.CheckVkResultFn = checkImGuiVk;
    vulkanInitialized_ = ImGui_ImplVulkan_Init(&info, swapchain.renderPass());
    if (!vulkanInitialized_) throw Error(ErrorKind::Vulkan, "ImGui's Vulkan backend failed to start");
    uploadFonts(context, uploadCommands);
  } catch (...) {
    release();
    throw;
  }
}

ImGuiLayer::~ImGuiLayer() { release(); }

void ImGuiLayer::release() {
  if (device_) vkDeviceWaitIdle(device_);
  if (vulkanInitialized_) ImGui_ImplVulkan_Shutdown();
  if (glfwInitialized_) ImGui_ImplGlfw_Shutdown();
  vulkanInitialized_ = glfwInitialized_ = false;
  if (pool_) vkDestroyDescriptorPool(device_, pool_, nullptr);
  pool_ = VK_NULL_HANDLE;
  if (ImGui::GetCurrentContext()) ImGui::DestroyContext();
}

void ImGuiLayer::beginFrame() {
  ImGui_ImplVulkan_NewFrame();
  ImGui_ImplGlfw_NewFrame();
  ImGui::NewFrame();
}

void ImGuiLayer::record(VkCommandBuffer cmd) {
  ImGui::Render();
  ImGui_ImplVulkan_RenderDrawData(ImGui::GetDrawData(), cmd);
}

void ImGuiLayer::discardFrame() { ImGui::EndFrame(); }

void ImGuiLayer::onSwapchainRecreated(const Swapchain& swapchain) {
  ImGui_ImplVulkan_SetMinImageCount(swapchain.minImageCount());
}

bool ImGuiLayer::wantsMouse() const { return ImGui::GetIO().WantCaptureMouse; }
bool ImGuiLayer::wantsKeyboard() const { return ImGui::GetIO().WantCaptureKeyboard; }

}  // namespace unilight::view
