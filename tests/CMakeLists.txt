# GoogleTest suite. GPU tests run on whatever Vulkan device is first (Mesa lavapipe in CI) with the
# Khronos validation layer on; any validation message fails the test. CLI tests run the built
# binary with --validation.
find_package(GTest REQUIRED)
include(GoogleTest)

# Lavapipe with validation is slow: keep each test well under this.
set(UNILIGHT_TEST_TIMEOUT 180 CACHE STRING "Per-test timeout in seconds")

# unilight_add_test(NAME source... [CLI]): one executable per file, each test case its own ctest test.
function(unilight_add_test name)
  cmake_parse_arguments(ARG "CLI" "" "" ${ARGN})
  add_executable(${name} ${ARG_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE unilight GTest::gtest_main)
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  if(ARG_CLI)
    target_compile_definitions(${name} PRIVATE UNILIGHT_CLI_PATH="$<TARGET_FILE:unilight_cli>")
    add_dependencies(${name} unilight_cli)
  endif()
  gtest_discover_tests(${name}
    WORKING_DIRECTORY "${CMAKE_CURRENT_BINARY_DIR}"
    DISCOVERY_MODE PRE_TEST
    PROPERTIES TIMEOUT ${UNILIGHT_TEST_TIMEOUT})
endfunction()

unilight_add_test(test_lights test_lights.cpp)
unilight_add_test(test_heap_retention test_heap_retention.cpp)
unilight_add_test(test_analytic test_analytic.cpp)
unilight_add_test(test_multipass test_multipass.cpp)
unilight_add_test(test_article_claim test_article_claim.cpp)
unilight_add_test(test_courtyard test_courtyard.cpp)
unilight_add_test(test_light_growth test_light_growth.cpp)
unilight_add_test(test_bad_input test_bad_input.cpp CLI)
unilight_add_test(test_png_output test_png_output.cpp CLI)
target_link_libraries(test_png_output PRIVATE PkgConfig::STB)
unilight_add_test(test_hostile_output test_hostile_output.cpp CLI)
unilight_add_test(test_determinism test_determinism.cpp CLI)
unilight_add_test(test_culled test_culled.cpp)
unilight_add_test(test_tile_light_loop test_tile_light_loop.cpp)
unilight_add_test(test_light_types test_light_types.cpp CLI)
unilight_add_test(test_reference_lighting test_reference_lighting.cpp)
unilight_add_test(test_pbr_reference test_pbr_reference.cpp)
unilight_add_test(test_materials test_materials.cpp)
unilight_add_test(test_blend test_blend.cpp)
unilight_add_test(test_light_count test_light_count.cpp)
target_compile_definitions(test_blend PRIVATE UNILIGHT_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
unilight_add_test(test_orientation test_orientation.cpp)
unilight_add_test(test_gpu_paths test_gpu_paths.cpp)
unilight_add_test(test_culling_lists test_culling_lists.cpp)
unilight_add_test(test_library_api test_library_api.cpp)
unilight_add_test(test_light_culler test_light_culler.cpp)
unilight_add_test(test_light_animation test_light_animation.cpp)
unilight_add_test(test_bench test_bench.cpp CLI)
target_link_libraries(test_bench PRIVATE nlohmann_json::nlohmann_json)
unilight_add_test(test_tonemap test_tonemap.cpp)
unilight_add_test(test_default_view test_default_view.cpp CLI)
target_link_libraries(test_default_view PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json)
target_compile_definitions(test_default_view PRIVATE UNILIGHT_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
unilight_add_test(test_deferred_lighting test_deferred_lighting.cpp)
unilight_add_test(test_lighting_variants test_lighting_variants.cpp)
unilight_add_test(test_scenes test_scenes.cpp)
target_compile_definitions(test_scenes PRIVATE UNILIGHT_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data")
# Golden images (tests/golden/README.md): UNILIGHT_UPDATE_GOLDENS=1 rewrites them (make update-goldens).
unilight_add_test(test_golden test_golden.cpp)
target_link_libraries(test_golden PRIVATE PkgConfig::STB)
target_compile_definitions(test_golden PRIVATE UNILIGHT_ASSETS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
                                               UNILIGHT_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden")

if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/loaders/CMakeLists.txt)
  add_subdirectory(loaders)
endif()

# The fuzz targets' LLVMFuzzerTestOneInput, built with the project's compiler and run without
# libFuzzer over every file in fuzz/regressions/<target>/ (inputs that once crashed or were found
# unsafe; each its own ctest case) and over the seed corpora.
foreach(target gltf lights)
  if(target STREQUAL "gltf")
    set(source "${PROJECT_SOURCE_DIR}/fuzz/fuzz_gltf_loader.cpp")
    set(corpus "${PROJECT_SOURCE_DIR}/fuzz/corpus")
  else()
    set(source "${PROJECT_SOURCE_DIR}/fuzz/fuzz_lights_file.cpp")
    set(corpus "${PROJECT_SOURCE_DIR}/fuzz/corpus-lights")
  endif()
  add_executable(replay_fuzz_${target} "${PROJECT_SOURCE_DIR}/fuzz/replay_main.cpp" "${source}")
  target_link_libraries(replay_fuzz_${target} PRIVATE unilight_loaders)
  file(GLOB regressions CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/fuzz/regressions/${target}/*")
  foreach(input ${regressions})
    get_filename_component(name "${input}" NAME)
    add_test(NAME FuzzRegression.${target}.${name} COMMAND replay_fuzz_${target} "${input}")
    set_tests_properties(FuzzRegression.${target}.${name} PROPERTIES TIMEOUT 60)
  endforeach()
  file(GLOB seeds CONFIGURE_DEPENDS "${corpus}/*")
  add_test(NAME FuzzCorpus.${target} COMMAND replay_fuzz_${target} ${seeds})
  set_tests_properties(FuzzCorpus.${target} PROPERTIES TIMEOUT 120)
endforeach()

# The viewer under Xvfb (tests/viewer: its scripts).
unilight_add_test(test_viewer test_viewer.cpp CLI)
target_link_libraries(test_viewer PRIVATE PkgConfig::STB nlohmann_json::nlohmann_json)
target_compile_definitions(test_viewer PRIVATE UNILIGHT_VIEWER_SCRIPTS="${CMAKE_CURRENT_SOURCE_DIR}/viewer")
