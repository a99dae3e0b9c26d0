# libFuzzer targets for the glTF loader (fuzz_gltf_loader) and the lights file
# (fuzz_lights_file), built with clang and -fsanitize=fuzzer,address,undefined. Two ways in:
#   - from the top level with -DUNILIGHT_BUILD_FUZZERS=ON (and CMAKE_CXX_COMPILER=clang++);
#   - as its own project, as fuzz/run.sh does, so it builds while the renderer does not:
#       cmake -S fuzz -B build-fuzz -DCMAKE_CXX_COMPILER=clang++
# The loader sources are compiled again with the sanitizers (instrumenting only the fuzz target
# would leave the code under test uninstrumented); so are src/core/lights.cpp and, by default,
# tinygltf itself (tinygltf_instrumented.cpp).
cmake_minimum_required(VERSION 3.25)
if(CMAKE_CURRENT_SOURCE_DIR STREQUAL CMAKE_SOURCE_DIR)
  project(unilight_fuzz LANGUAGES CXX)
  set(CMAKE_CXX_STANDARD 20)
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)
  if(NOT CMAKE_BUILD_TYPE)
    set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
  endif()
  add_compile_options(-Wall -Wextra -Wno-missing-field-initializers)
  find_package(glm REQUIRED)
  find_package(fmt REQUIRED)
  find_package(nlohmann_json REQUIRED)
  find_package(TinyGLTF REQUIRED)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
endif()

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "The fuzzers need clang (libFuzzer); configure with -DCMAKE_CXX_COMPILER=clang++")
endif()

option(UNILIGHT_FUZZ_INSTRUMENTED_TINYGLTF
       "Compile tinygltf from its header with the sanitizers instead of linking libtinygltf.so" ON)

set(UNILIGHT_ROOT "${CMAKE_CURRENT_LIST_DIR}/..")
include("${UNILIGHT_ROOT}/src/core/loaders/sources.cmake")

set(UNILIGHT_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
# The code under test, compiled once with the sanitizers for both targets (the object files carry
# the coverage instrumentation; -fsanitize=fuzzer-no-link, since they have no LLVMFuzzerTestOneInput).
add_library(fuzz_loader_objects OBJECT ${UNILIGHT_LOADER_SOURCES} "${UNILIGHT_ROOT}/src/core/lights.cpp")
target_include_directories(fuzz_loader_objects PUBLIC "${UNILIGHT_ROOT}/include" "${UNILIGHT_ROOT}/src"
                           "${UNILIGHT_ROOT}/shaders/common")  # light_motion_cpp.h includes shared_types.h
target_compile_definitions(fuzz_loader_objects PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
target_compile_options(fuzz_loader_objects PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer -g)
target_link_libraries(fuzz_loader_objects PUBLIC glm::glm fmt::fmt nlohmann_json::nlohmann_json PkgConfig::STB)
if(UNILIGHT_FUZZ_INSTRUMENTED_TINYGLTF)
  target_sources(fuzz_loader_objects PRIVATE tinygltf_instrumented.cpp)
  target_include_directories(fuzz_loader_objects SYSTEM PUBLIC $<TARGET_PROPERTY:TinyGLTF::TinyGLTF,INTERFACE_INCLUDE_DIRECTORIES>)
else()
  target_link_libraries(fuzz_loader_objects PUBLIC TinyGLTF::TinyGLTF)
endif()

foreach(target fuzz_gltf_loader fuzz_lights_file)
  add_executable(${target} ${target}.cpp)
  target_link_libraries(${target} PRIVATE fuzz_loader_objects)
  target_compile_options(${target} PRIVATE ${UNILIGHT_FUZZ_FLAGS} -g)
  target_link_options(${target} PRIVATE ${UNILIGHT_FUZZ_FLAGS})
endforeach()
