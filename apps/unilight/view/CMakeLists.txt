# unilight view: GLFW for the window, Dear ImGui from Debian's libimgui.a (its GLFW and Vulkan
# backends are compiled in), a Vulkan swapchain; only the public unilight API.
find_package(glfw3 3.3 REQUIRED)
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)

add_library(unilight_view STATIC
  view_command.cpp viewer.cpp script.cpp camera_controller.cpp window.cpp vulkan_context.cpp swapchain.cpp
  imgui_layer.cpp vk_util.cpp)
target_link_libraries(unilight_view
  PUBLIC unilight CLI11::CLI11
  PRIVATE glfw PkgConfig::IMGUI Vulkan::Vulkan nlohmann_json::nlohmann_json fmt::fmt)
