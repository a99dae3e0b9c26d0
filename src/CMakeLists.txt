# Layering: core (no Vulkan) <- gpu (thin Vulkan layer) <- techniques <- apps.
add_library(unilight_core STATIC
  core/lights.cpp
  core/scene.cpp
  core/courtyard.cpp
  core/mesh_builder.cpp
  core/procedural_textures.cpp
  core/png.cpp
  core/output_file.cpp
  core/image_ops.cpp
  core/culling_reference.cpp
  core/gpu_light.cpp
  core/cpu_device_memory.cpp
)
# In the build tree every layer sees src/ and the shared GPU headers; an installed package sees only
# include/ (the public API), where its headers and GLSL includes go (cmake/Install.cmake).
target_include_directories(unilight_core PUBLIC
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>"
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src>"
  "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/shaders/common>"
  "$<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>")
target_link_libraries(unilight_core PUBLIC glm::glm fmt::fmt Threads::Threads PRIVATE PkgConfig::STB)
target_compile_definitions(unilight_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)

# Scene and light file loaders (glTF 2.0, lights JSON): untrusted input, kept apart from the rest.
add_subdirectory(core/loaders)

add_library(unilight_gpu STATIC
  gpu/device.cpp
  gpu/resources.cpp
  gpu/pipeline.cpp
  gpu/frame_timer.cpp
  gpu/shared_layout_check.cpp
  gpu/device_requirements.cpp)
target_link_libraries(unilight_gpu PUBLIC unilight_core Vulkan::Vulkan PRIVATE unilight_shaders)  # shaders::nameOf

file(GLOB UNILIGHT_TECHNIQUE_SOURCES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/techniques/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/techniques/*/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/culling/*.cpp"
  "${CMAKE_CURRENT_SOURCE_DIR}/lights/*.cpp")
add_library(unilight STATIC ${UNILIGHT_TECHNIQUE_SOURCES} engine.cpp)
target_compile_definitions(unilight PRIVATE UNILIGHT_VERSION="${PROJECT_VERSION}")
target_link_libraries(unilight PUBLIC unilight_gpu unilight_loaders PRIVATE unilight_shaders)
