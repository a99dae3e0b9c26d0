# Scene and light file loaders: glTF 2.0 through tinygltf (Debian's libtinygltf.so holds its
# implementation, so no TINYGLTF_IMPLEMENTATION here), images through stb_image (libstb holds
# its implementation), the lights JSON through nlohmann_json. Untrusted input; see
# docs/gltf-loader.md.
include(${CMAKE_CURRENT_LIST_DIR}/sources.cmake)
add_library(unilight_loaders STATIC ${UNILIGHT_LOADER_SOURCES})
target_link_libraries(unilight_loaders
  PUBLIC unilight_core
  PRIVATE TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB fmt::fmt glm::glm)
