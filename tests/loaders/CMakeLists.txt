# Loader tests: malformed files made by the tests themselves, small valid scenes, the shared
# real scenes in tests/data, tangents, mips and the lights file.
find_package(GTest REQUIRED)
if(NOT DEFINED UNILIGHT_ASSETS_DIR)
  set(UNILIGHT_ASSETS_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../data")
endif()
add_executable(unilight_loader_tests
  gltf_assets_test.cpp
  gltf_loader_test.cpp
  gltf_malformed_test.cpp
  lights_file_test.cpp
  tangents_test.cpp
  textures_test.cpp
  test_files.cpp)
target_link_libraries(unilight_loader_tests PRIVATE
  unilight_loaders GTest::gtest_main nlohmann_json::nlohmann_json PkgConfig::STB glm::glm)
target_compile_definitions(unilight_loader_tests PRIVATE UNILIGHT_ASSETS_DIR="${UNILIGHT_ASSETS_DIR}")
include(GoogleTest)
gtest_discover_tests(unilight_loader_tests DISCOVERY_MODE PRE_TEST PROPERTIES TIMEOUT 120)
