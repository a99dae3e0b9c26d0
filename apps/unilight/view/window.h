// The GLFW window: its lifetime, and the input it receives, queued as InputEvents so that the
// viewer treats a real key press and a scripted one the same way.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#define GLFW_INCLUDE_NONE
#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

namespace unilight::view {

struct InputEvent {
  enum class Kind { Key, MouseMove, MouseButton, Scroll };
  Kind kind = Kind::Key;
  int code = 0;          // Key: GLFW_KEY_*; MouseButton: GLFW_MOUSE_BUTTON_*
  bool pressed = false;  // Key, MouseButton: press (true) or release
  double x = 0, y = 0;   // MouseMove: cursor in window coordinates; Scroll: wheel offsets
};

// glfwInit/glfwTerminate and one window with no client API (Vulkan draws into it).
class Window {
 public:
  Window(uint32_t width, uint32_t height, const std::string& title);
  ~Window();
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  GLFWwindow* handle() const { return window_; }
  // What glfwCreateWindowSurface needs enabled on the instance.
  static std::vector<const char*> requiredInstanceExtensions();

  // Input since the last call, oldest first.
  std::vector<InputEvent> takeEvents();
  // Framebuffer size in pixels; 0x0 while minimized.
  void framebufferSize(uint32_t* width, uint32_t* height) const;
  bool minimized() const { return iconified_; }
  // Scripted minimize: GLFW iconifies through the window manager, which a bare X server (Xvfb)
  // lacks, so the script also sets the state the iconify callback would have set.
  void setMinimized(bool minimized);
  bool shouldClose() const;
  void requestClose();

 private:
  static void onKey(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void onCursor(GLFWwindow* w, double x, double y);
  static void onButton(GLFWwindow* w, int button, int action, int mods);
  static void onScroll(GLFWwindow* w, double dx, double dy);
  static void onIconify(GLFWwindow* w, int iconified);
  static Window& self(GLFWwindow* w) { return *static_cast<Window*>(glfwGetWindowUserPointer(w)); }

  GLFWwindow* window_ = nullptr;
  std::vector<InputEvent> events_;
  bool iconified_ = false;
};

}  // namespace unilight::view
