#include "window.h"

#include <algorithm>
#include <utility>

#include <fmt/format.h>

#include <unilight/error.h>

namespace unilight::view {
namespace {

std::string lastGlfwError() {
  const char* description = nullptr;
  int code = glfwGetError(&description);
  if (code == GLFW_NO_ERROR) return "no GLFW error reported";
  return description ? description : fmt::format("GLFW error {:#x}", code);
}

}  // namespace

Window::Window(uint32_t width, uint32_t height, const std::string& title) {
  if (!glfwInit())
    throw Error(ErrorKind::Vulkan, fmt::format("cannot open a window ({}); is DISPLAY set? Headless: xvfb-run -a "
                                               "unilight view ...",
                                               lastGlfwError()));
  if (!glfwVulkanSupported()) {
    glfwTerminate();
    throw Error(ErrorKind::Unsupported, "GLFW finds no Vulkan loader or no surface extension for this display");
  }
  glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(int(width), int(height), title.c_str(), nullptr, nullptr);
  if (!window_) {
    std::string why = lastGlfwError();
    glfwTerminate();
    throw Error(ErrorKind::Vulkan, fmt::format("cannot create a {}x{} window: {}", width, height, why));
  }
  glfwSetWindowUserPointer(window_, this);
  // Installed before ImGui's backend, which chains to them.
  glfwSetKeyCallback(window_, onKey);
  glfwSetCursorPosCallback(window_, onCursor);
  glfwSetMouseButtonCallback(window_, onButton);
  glfwSetScrollCallback(window_, onScroll);
  glfwSetWindowIconifyCallback(window_, onIconify);
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

std::vector<const char*> Window::requiredInstanceExtensions() {
  uint32_t count = 0;
  const char** names = glfwGetRequiredInstanceExtensions(&count);
  if (!names) throw Error(ErrorKind::Unsupported, "GLFW reports no Vulkan surface extensions for this display");
  return std::vector<const char*>(names, names + count);
}

std::vector<InputEvent> Window::takeEvents() { return std::exchange(events_, {}); }

void Window::framebufferSize(uint32_t* width, uint32_t* height) const {
  int w = 0, h = 0;
  if (!iconified_) glfwGetFramebufferSize(window_, &w, &h);
  *width = uint32_t(std::max(w, 0));
  *height = uint32_t(std::max(h, 0));
}

void Window::setMinimized(bool minimized) {
  if (minimized) glfwIconifyWindow(window_);
  else glfwRestoreWindow(window_);
  iconified_ = minimized;
}

bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }

void Window::onKey(GLFWwindow* w, int key, int, int action, int) {
  if (action == GLFW_REPEAT || key == GLFW_KEY_UNKNOWN) return;
  self(w).events_.push_back({InputEvent::Kind::Key, key, action == GLFW_PRESS});
}

void Window::onCursor(GLFWwindow* w, double x, double y) {
  self(w).events_.push_back({InputEvent::Kind::MouseMove, 0, false, x, y});
}

void Window::onButton(GLFWwindow* w, int button, int action, int) {
  self(w).events_.push_back({InputEvent::Kind::MouseButton, button, action == GLFW_PRESS});
}

void Window::onScroll(GLFWwindow* w, double dx, double dy) {
  self(w).events_.push_back({InputEvent::Kind::Scroll, 0, false, dx, dy});
}

void Window::onIconify(GLFWwindow* w, int iconified) { self(w).iconified_ = iconified == GLFW_TRUE; }

}  // namespace unilight::view
