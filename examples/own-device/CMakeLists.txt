# unilight's culler inside "your" renderer: this project creates its own Vulkan instance and
# device, rasterizes its own scene into its own depth and G-buffer with its own shaders (compiled
# here by glslc), culls with unilight::LightCuller and shades through the installed
# unilight/glsl/lights.glsl. Built and run by unilight's `make test` against an installed package.
cmake_minimum_required(VERSION 3.25)
project(unilight_own_device LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
find_package(unilight 0.3 CONFIG REQUIRED)
find_program(GLSLC glslc REQUIRED)

set(spirv "")
foreach(shader gbuffer.vert gbuffer.frag shade.comp)
  set(out "${CMAKE_CURRENT_BINARY_DIR}/${shader}.spv")
  add_custom_command(OUTPUT "${out}"
    COMMAND ${GLSLC} --target-env=vulkan1.3 -O -Werror -I "${unilight_GLSL_INCLUDE_DIR}"
            -o "${out}" "${CMAKE_CURRENT_SOURCE_DIR}/${shader}"
    DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/${shader}" COMMENT "glslc ${shader}" VERBATIM)
  list(APPEND spirv "${out}")
endforeach()
add_custom_target(own_device_shaders DEPENDS ${spirv})

add_executable(own_device main.cpp)
add_dependencies(own_device own_device_shaders)
target_compile_definitions(own_device PRIVATE SHADER_DIR="${CMAKE_CURRENT_BINARY_DIR}")
target_include_directories(own_device PRIVATE "${unilight_GLSL_INCLUDE_DIR}/unilight/glsl")
target_link_libraries(own_device PRIVATE unilight::unilight)
