# The loader sources, shared by the library (CMakeLists.txt here) and the fuzz target
# (fuzz/CMakeLists.txt), which compiles them again with sanitizers.
set(UNILIGHT_LOADER_SOURCES
  ${CMAKE_CURRENT_LIST_DIR}/accessors.cpp
  ${CMAKE_CURRENT_LIST_DIR}/chunking.cpp
  ${CMAKE_CURRENT_LIST_DIR}/file_access.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gltf_loader.cpp
  ${CMAKE_CURRENT_LIST_DIR}/gltf_prevalidate.cpp
  ${CMAKE_CURRENT_LIST_DIR}/lights_file.cpp
  ${CMAKE_CURRENT_LIST_DIR}/loader_util.cpp
  ${CMAKE_CURRENT_LIST_DIR}/tangents.cpp
  ${CMAKE_CURRENT_LIST_DIR}/textures.cpp)
