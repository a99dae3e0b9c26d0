# Every shader in the project: the shared passes here, the culler's beside it in src/culling/, the
# light animation's in src/lights/ and
# each technique's own beside its .cpp.
file(GLOB UNILIGHT_SHADER_FILES CONFIGURE_DEPENDS
  "${CMAKE_CURRENT_SOURCE_DIR}/passes/*.vert"
  "${CMAKE_CURRENT_SOURCE_DIR}/passes/*.frag"
  "${CMAKE_CURRENT_SOURCE_DIR}/passes/*.comp"
  "${PROJECT_SOURCE_DIR}/src/culling/*.comp"
  "${PROJECT_SOURCE_DIR}/src/lights/*.comp"
  "${PROJECT_SOURCE_DIR}/src/techniques/*/*.vert"
  "${PROJECT_SOURCE_DIR}/src/techniques/*/*.frag"
  "${PROJECT_SOURCE_DIR}/src/techniques/*/*.comp")
unilight_add_shaders(unilight_shaders "${CMAKE_CURRENT_SOURCE_DIR}/common" ${UNILIGHT_SHADER_FILES})
